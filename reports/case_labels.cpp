#include "reports/case_labels.hpp"

#include "reports/paper_tables.hpp"

#include <cctype>

namespace tensegrity::reports {

std::string nodes_in_words(const std::vector<int>& nodes) {
  if (nodes.empty()) return "no nodes";
  std::string s = nodes.size() == 1 ? "node " : "nodes ";
  for (size_t i = 0; i < nodes.size(); ++i) s += (i ? ", " : "") + std::to_string(nodes[i]);
  return s;
}

std::string actuators_in_words(const std::vector<std::string>& labels) {
  const std::vector<int> nodes = label_nodes(labels);
  if (nodes.size() == labels.size()) return nodes_in_words(nodes);
  std::vector<std::string> words;
  for (const auto& l : labels) {
    const std::string number = l.substr(1);
    words.push_back(l[0] == 'n' ? "node " + number : l[0] == 'm' ? "member " + number : "clustered cable " + number);
  }
  return list_in_words(words);
}

std::string case_title(const CaseResult& c) {
  if (!c.controlled()) return "Uncontrolled";
  std::string name = controller_name(c.result.controller);
  for (char& ch : name) ch = static_cast<char>(std::toupper(static_cast<unsigned char>(ch)));
  const std::vector<std::string> actuators = c.actuators();
  if (actuators.empty()) return name;
  return name + ", actuator" + (actuators.size() == 1 ? "" : "s") + " at " + actuators_in_words(actuators);
}

std::string search_title(const OptimizeResult& o) {
  const SearchMethod m = o.method();
  std::string method = m == SearchMethod::Afsa         ? "AFSA"
                       : m == SearchMethod::Exhaustive ? "exhaustive search"
                                                       : search_method_name(m);
  std::string s = method + ", " + std::to_string(o.actuator_count) + " actuator" + (o.actuator_count == 1 ? "" : "s");
  if (o.fish() > 0) s += ", " + std::to_string(o.fish()) + " fish";
  if (o.generations() > 0) s += (o.fish() > 0 ? " \u00d7 " : ", ") + std::to_string(o.generations()) + " generations";
  if (o.settings.seed) s += ", seed " + std::to_string(*o.settings.seed);
  return s;
}

std::string side_by_side_title(const std::vector<std::string>& titles) {
  if (titles.size() == 1) return titles.front();
  std::string s;
  for (size_t i = 0; i < titles.size(); ++i) {
    std::string place = titles.size() == 2   ? (i == 0 ? "left" : "right")
                        : titles.size() == 3 ? (i == 0 ? "left" : i == 1 ? "middle" : "right")
                                             : "panel " + std::to_string(i + 1);
    if (i) s += i + 1 == titles.size() ? " and " : ", ";
    s += titles[i] + " (" + place + ")";
  }
  return s;
}

std::string list_in_words(const std::vector<std::string>& items) {
  std::string s;
  for (size_t i = 0; i < items.size(); ++i) {
    if (i) s += i + 1 == items.size() ? " and " : ", ";
    s += items[i];
  }
  return s;
}

std::string lower_first(std::string text) {
  if (text.size() >= 2 && std::isupper(static_cast<unsigned char>(text[0])) &&
      std::islower(static_cast<unsigned char>(text[1])))
    text[0] = static_cast<char>(std::tolower(static_cast<unsigned char>(text[0])));
  return text;
}

}  // namespace tensegrity::reports
