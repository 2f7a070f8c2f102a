#include "reports/paper_tables.hpp"

#include "reports/case_labels.hpp"
#include "reports/html.hpp"

#include <nlohmann/json.hpp>

#include <charconv>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>

namespace tensegrity::reports {

namespace {
std::vector<std::string> split(const std::string& line, char sep) {
  std::vector<std::string> out;
  std::string cell;
  std::istringstream ss(line);
  while (std::getline(ss, cell, sep)) out.push_back(cell);
  if (!line.empty() && line.back() == sep) out.emplace_back();
  return out;
}
}  // namespace

CsvTable read_csv(const std::string& path) {
  CsvTable t;
  t.file = path;
  std::istringstream in(read_text_file(path));
  std::string line;
  size_t line_no = 0;
  while (std::getline(in, line)) {
    ++line_no;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty()) continue;
    auto cells = split(line, ',');
    if (t.header.empty()) {
      t.header = cells;
    } else if (cells.size() != t.header.size()) {
      throw std::runtime_error(path + ": line " + std::to_string(line_no) + ": has " +
                               std::to_string(cells.size()) + " cells, header has " +
                               std::to_string(t.header.size()));
    } else {
      t.rows.push_back(cells);
    }
  }
  if (t.header.empty()) throw std::runtime_error(path + ": empty table");
  return t;
}

int CsvTable::column(const std::string& name) const {
  for (size_t i = 0; i < header.size(); ++i)
    if (header[i] == name) return static_cast<int>(i);
  throw std::runtime_error(file + ": no column '" + name + "'");
}

const std::string& CsvTable::text(size_t row, const std::string& name) const {
  return rows.at(row).at(column(name));
}

double CsvTable::number(size_t row, const std::string& name) const {
  const std::string& s = text(row, name);
  if (s.empty()) return std::numeric_limits<double>::quiet_NaN();
  double v = 0.0;
  auto [ptr, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (ec != std::errc() || ptr != s.data() + s.size())
    throw std::runtime_error(file + ": row " + std::to_string(row + 2) + ", column " + name +
                             ": not a number: '" + s + "'");
  return v;
}

std::vector<int> parse_node_list(const std::string& text) {
  std::vector<int> out;
  if (text == "none") return out;
  std::istringstream ss(text);
  int v = 0;
  while (ss >> v) out.push_back(v);
  if (!ss.eof()) throw std::runtime_error("bad node list '" + text + "'");
  return out;
}

std::string format_node_list(const std::vector<int>& nodes) {
  if (nodes.empty()) return "none";
  std::string s;
  for (int n : nodes) append_item(s, " ", std::to_string(n));
  return s;
}

std::vector<std::string> node_labels(const std::vector<int>& nodes) {
  std::vector<std::string> out;
  for (int n : nodes) out.push_back("n" + std::to_string(n));
  return out;
}

std::vector<int> label_nodes(const std::vector<std::string>& labels) {
  std::vector<int> out;
  for (const auto& l : labels) {
    if (l.size() < 2 || l[0] != 'n') return {};
    out.push_back(std::stoi(l.substr(1)));
  }
  return out;
}

std::string format_actuators(const std::vector<std::string>& labels) {
  if (labels.empty()) return "none";
  const std::vector<int> nodes = label_nodes(labels);
  if (nodes.size() == labels.size()) return format_node_list(nodes);
  std::string s;
  for (const auto& l : labels) append_item(s, " ", l);
  return s;
}

std::string PaperCitation::text() const {
  std::string s = "\u201c" + title + "\u201d";
  std::string details;
  if (!kind.empty()) append_item(details, "; ", kind);
  if (!authors.empty()) append_item(details, "; ", list_in_words(authors));
  std::string where = venue;
  if (year > 0) append_item(where, ", ", std::to_string(year));
  if (!where.empty()) append_item(details, "; ", where);
  return details.empty() ? s : s + " (" + details + ")";
}

namespace {
PaperCitation read_citation(const std::string& path) {
  PaperCitation c;
  try {
    const nlohmann::json j = nlohmann::json::parse(read_text_file(path));
    c.title = j.at("title").get<std::string>();
    c.kind = j.value("kind", std::string());
    c.authors = j.value("authors", std::vector<std::string>());
    c.venue = j.value("venue", std::string());
    if (j.contains("year") && j["year"].is_number_integer()) c.year = j["year"].get<int>();
  } catch (const nlohmann::json::exception& e) {
    throw std::runtime_error(path + ": " + e.what());
  }
  if (c.title.empty()) throw std::runtime_error(path + ": title: empty");
  return c;
}
}  // namespace

PaperTables load_paper_tables(const std::string& dir) {
  PaperTables p;
  p.citation = read_citation(dir + "/paper.json");
  p.table4 = read_csv(dir + "/table4_beam_max_displacement.csv");
  p.table5 = read_csv(dir + "/table5_beam_node33_policies.csv");
  p.table8 = read_csv(dir + "/table8_tower_layers.csv");
  p.table10 = read_csv(dir + "/table10_afsa_runs.csv");
  p.table11 = read_csv(dir + "/table11_tower_actuator_count.csv");
  p.figure8 = read_csv(dir + "/figure8_afsa_stages.csv");
  return p;
}

}  // namespace tensegrity::reports
