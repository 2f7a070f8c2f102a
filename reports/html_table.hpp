// A table as rows of cells, written as escaped HTML: the paper-comparison
// tables and the per-structure tables share it.
#pragma once

#include <string>
#include <vector>

namespace tensegrity::reports {

struct Cell {
  std::string text;       // plain text, escaped on output
  std::string cls;        // CSS class: "paper", "ours", "diff", "num", ...
  int colspan = 1;
  int rowspan = 1;
  bool header = false;
};

struct HtmlTable {
  std::string id;        // element id (safe characters only)
  std::string caption;   // plain text
  std::vector<std::vector<Cell>> head;
  std::vector<std::vector<Cell>> body;
  std::vector<std::string> notes;  // plain text, shown under the table
  std::string to_html() const;
};

inline Cell th(std::string text, int colspan = 1, int rowspan = 1) {
  return Cell{std::move(text), "", colspan, rowspan, true};
}
inline Cell td(std::string text, std::string cls = "") {
  return Cell{std::move(text), std::move(cls), 1, 1, false};
}

}  // namespace tensegrity::reports
