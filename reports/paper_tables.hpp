// The paper's tables as shipped in assets/paper-tables/*.csv (see the README
// there): the numbers the report sets beside ours.
#pragma once

#include <string>
#include <vector>

namespace tensegrity::reports {

struct CsvTable {
  std::string file;
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;

  int column(const std::string& name) const;  // throws naming the file when absent
  const std::string& text(size_t row, const std::string& name) const;
  double number(size_t row, const std::string& name) const;  // NaN for an empty cell
};
CsvTable read_csv(const std::string& path);  // throws std::runtime_error naming file and line

std::vector<int> parse_node_list(const std::string& text);  // "4 11 18" -> {4, 11, 18}; "none" -> {}
std::string format_node_list(const std::vector<int>& nodes);  // the inverse
// Actuator labels: "n4" for {4}; nodal-force labels of node ids and back
// (empty when a label is not a nodal force); "4 11 12 18" when every actuator
// is a nodal force, else the labels ("n4 m23 c2").
std::vector<std::string> node_labels(const std::vector<int>& nodes);
std::vector<int> label_nodes(const std::vector<std::string>& labels);
std::string format_actuators(const std::vector<std::string>& labels);

// The paper itself (assets/paper-tables/paper.json): what the report cites.
// Authors, venue and year stay empty until the file gives them.
struct PaperCitation {
  std::string title, kind;
  std::vector<std::string> authors;
  std::string venue;
  int year = 0;
  // "“Title” (Research Article; A, B and C; Venue, 2021)", with what is known.
  std::string text() const;
};

struct PaperTables {
  PaperCitation citation;
  CsvTable table4;   // beam max displacement per node
  CsvTable table5;   // node 33 under actuator policies
  CsvTable table8;   // tower layers
  CsvTable table10;  // AFSA runs
  CsvTable table11;  // tower actuator count
  CsvTable figure8;  // tower AFSA stages: best placement per generation, plotted node
};
// `dir` is assets/paper-tables of the source tree; throws naming a file that
// is missing or malformed.
PaperTables load_paper_tables(const std::string& dir);

}  // namespace tensegrity::reports
