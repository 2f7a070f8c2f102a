#include "reports/html_table.hpp"

#include "reports/html.hpp"

namespace tensegrity::reports {

namespace {
// Header cells say what they head: columns in the head, their row in the body.
void write_row(std::string& out, const std::vector<Cell>& row, bool head) {
  out += "<tr>";
  for (const auto& c : row) {
    const char* tag = c.header ? "th" : "td";
    out += "<";
    out += tag;
    if (c.header) out += head ? (c.colspan > 1 ? " scope=\"colgroup\"" : " scope=\"col\"") : " scope=\"row\"";
    if (!c.cls.empty()) out += " class=\"" + escape_html(c.cls) + "\"";
    if (c.colspan > 1) out += " colspan=\"" + std::to_string(c.colspan) + "\"";
    if (c.rowspan > 1) out += " rowspan=\"" + std::to_string(c.rowspan) + "\"";
    out += ">" + escape_html(c.text) + "</" + tag + ">";
  }
  out += "</tr>\n";
}
}  // namespace

std::string HtmlTable::to_html() const {
  std::string out = "<div class=\"table-wrap\"><table";
  if (!id.empty()) out += " id=\"" + escape_html(id) + "\"";
  out += ">\n";
  if (!caption.empty()) out += "<caption>" + escape_html(caption) + "</caption>\n";
  if (!head.empty()) {
    out += "<thead>\n";
    for (const auto& r : head) write_row(out, r, true);
    out += "</thead>\n";
  }
  out += "<tbody>\n";
  for (const auto& r : body) write_row(out, r, false);
  out += "</tbody></table>";
  out += "<div class=\"table-actions\"><button type=\"button\" class=\"export-table-csv\">Save CSV</button></div>";
  for (const auto& n : notes) out += "<p class=\"note\">" + escape_html(n) + "</p>";
  out += "</div>\n";
  return out;
}

}  // namespace tensegrity::reports
