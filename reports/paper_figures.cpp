#include "reports/paper_figures.hpp"

#include "reports/case_labels.hpp"
#include "reports/html.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <numeric>

namespace tensegrity::reports {

const OptimizeResult* figure7_search(const StructureReport& tower) {
  const OptimizeResult* longest = nullptr;
  for (const auto& o : tower.optimizations) {
    if (!o.afsa() || o.actuator_count != 4) continue;
    if (std::filesystem::path(o.dir).filename() == "afsa_4_figure7") return &o;
    if (!longest || o.history.size() > longest->history.size()) longest = &o;
  }
  return longest;
}

std::vector<std::string> bulletin_at(const OptimizeResult& search, long generation) {
  std::vector<std::string> at;
  for (const auto& p : search.history)
    if (p.step <= generation && !p.best.empty()) at = p.best;
  return at;
}

namespace {

std::vector<std::string> sorted(std::vector<std::string> labels) {
  std::sort(labels.begin(), labels.end());
  return labels;
}

// Appends `generation` to the curve of `labels`, or starts a new curve.
void add_stage(std::vector<StageCurve>& curves, const StructureReport& tower, long generation,
               const std::vector<std::string>& labels) {
  if (labels.empty()) return;
  for (auto& c : curves)
    if (sorted(c.actuators) == sorted(labels)) {
      c.generations.push_back(generation);
      return;
    }
  curves.push_back({{generation}, labels, tower.fmpc_case(labels)});
}

std::string generations_text(const std::vector<long>& g) {
  std::vector<std::string> items;
  for (long v : g) items.push_back(std::to_string(v));
  return (g.size() == 1 ? "generation " : "generations ") + list_in_words(items);
}

}  // namespace

Figure8Stages figure8_stages(const StructureReport& tower, const PaperTables& paper) {
  Figure8Stages f;
  f.search = figure7_search(tower);
  for (size_t r = 0; r < paper.figure8.rows.size(); ++r) {
    const long generation = static_cast<long>(paper.figure8.number(r, "generation"));
    f.node = static_cast<int>(paper.figure8.number(r, "plotted_node"));
    add_stage(f.paper, tower, generation, node_labels(parse_node_list(paper.figure8.text(r, "actuator_nodes"))));
    if (f.search) add_stage(f.ours, tower, generation, bulletin_at(*f.search, generation));
  }
  return f;
}

ChartSpec figure8_chart(const std::string& id, const StructureReport& tower, const std::vector<StageCurve>& curves,
                        int node, const std::string& title) {
  std::vector<const CaseResult*> cases;
  std::vector<std::string> labels;
  for (const auto& c : curves) {
    if (c.case_index < 0) continue;
    cases.push_back(&tower.cases[c.case_index]);
    labels.push_back(generations_text(c.generations) + ": " + actuators_in_words(c.actuators));
  }
  const int unc = tower.uncontrolled_case();
  if (unc >= 0 && !cases.empty()) {  // the reference beside the stages, never alone
    cases.push_back(&tower.cases[unc]);
    labels.push_back("uncontrolled");
  }
  ChartSpec chart = displacement_chart(id, node, cases, labels, "time-" + tower.key);
  if (unc >= 0 && !chart.series.empty() && chart.series.back().label == "uncontrolled") {
    chart.series.back().style = "dashed";
    chart.series.back().color = "#888";
  }
  chart.title = title;
  if (!cases.empty()) chart.y_label = "displacement of node " + std::to_string(node) + " in " +
                                      direction_name(cases.front()->observed_direction()) + " (m)";
  return chart;
}

std::vector<int> figure9_nodes(const PaperTables& paper) {
  std::vector<int> nodes;
  for (size_t r = 0; r < paper.table11.rows.size(); ++r) {
    const int node = static_cast<int>(paper.table11.number(r, "node"));
    if (std::find(nodes.begin(), nodes.end(), node) == nodes.end()) nodes.push_back(node);
  }
  return nodes;
}

ChartSpec displacement_force_chart(const std::string& id, const CaseResult& c, int node) {
  ChartSpec chart;
  chart.id = id;
  const std::string axis = direction_name(c.observed_direction());
  chart.title = "Node " + std::to_string(node) + ": displacement in " + axis + " against the actuator forces, " +
                lower_first(case_title(c));
  chart.x_label = "displacement of node " + std::to_string(node) + " in " + axis + " (m)";
  chart.y_label = "actuator force (N)";
  if (!c.history) return chart;
  const std::vector<double> u = c.node_displacement(node);
  if (u.empty()) return chart;
  std::vector<size_t> order(u.size());
  std::iota(order.begin(), order.end(), size_t{0});
  std::stable_sort(order.begin(), order.end(), [&u](size_t a, size_t b) { return u[a] < u[b]; });
  for (size_t i : order) chart.x.push_back(u[i]);
  for (const ActuatorRecord& a : c.result.actuators) {
    if (!a.force()) continue;
    const std::vector<double> f = c.input(a.label);
    Series s{"actuator at node " + a.label.substr(1), {}, "scatter", ""};
    for (size_t i : order) s.values.push_back(i < f.size() ? f[i] : kNaN);
    chart.series.push_back(std::move(s));
  }
  if (std::isfinite(c.saturation_N()) && !chart.x.empty()) {
    chart.series.push_back({"+saturation", std::vector<double>(chart.x.size(), c.saturation_N()), "dashed", "#b00"});
    chart.series.push_back({"-saturation", std::vector<double>(chart.x.size(), -c.saturation_N()), "dashed", "#b00"});
  }
  return chart;
}

std::string figure8_note(const StructureReport& tower, const std::vector<StageCurve>& curves, int node,
                         const std::string& whose) {
  std::vector<const StageCurve*> run;
  for (const auto& c : curves)
    if (c.case_index >= 0) run.push_back(&c);
  if (run.empty()) return whose + ": no run of these placements in the study.";
  const double last = tower.cases[run.back()->case_index].max_abs(node);
  std::string s = whose + ": peak |u| of node " + std::to_string(node) + " ";
  std::vector<std::string> items;
  double worst = 0.0;
  for (const StageCurve* c : run) {
    const double peak = tower.cases[c->case_index].max_abs(node);
    items.push_back(fixed(peak, 3) + " m (" + generations_text(c->generations) + ", " + actuators_in_words(c->actuators) +
                    ")");
    if (std::isfinite(peak) && std::isfinite(last) && last > 0.0) worst = std::max(worst, std::abs(peak / last - 1.0));
  }
  s += list_in_words(items);
  if (run.size() > 1 && std::isfinite(last) && last > 0.0)
    s += "; the earlier stages differ from the last one by at most " + fixed(100.0 * worst, 1) + " %";
  else if (run.size() == 1)
    s += "; one placement held at every generation shown";
  return s + ".";
}

std::string figure9_caption(const CaseResult& c, int node) {
  double lo = INFINITY, hi = 0.0;
  int count = 0;
  for (const ActuatorRecord& a : c.result.actuators) {
    if (!a.force()) continue;
    lo = std::min(lo, a.peak);
    hi = std::max(hi, a.peak);
    ++count;
  }
  std::string s = "Counterpart of the paper's Figure 9: displacement of node " + std::to_string(node) +
                  " against each actuator's force at the same instants (every time step, sorted by displacement). ";
  if (count == 0) return s + "The case has no nodal-force actuator.";
  s += "Peak actuator forces " + fixed(lo, 0) + " to " + fixed(hi, 0) + " N";
  if (count > 1 && lo > 0.0) s += " (largest / smallest " + fixed(hi / lo, 2) + ")";
  const double limit = c.saturation_N();
  if (std::isfinite(limit))
    s += hi <= limit * (1.0 + 1e-12) ? "; all within the saturation limit of " + fixed(limit, 0) + " N"
                                     : "; above the saturation limit of " + fixed(limit, 0) + " N";
  else
    s += "; no saturation limit set";
  return s + ".";
}

std::string direction_name(const Eigen::Vector3d& d) {
  const char* names[] = {"X", "Y", "Z"};
  for (int k = 0; k < 3; ++k)
    if (std::abs(std::abs(d[k]) - 1.0) < 1e-12 && std::abs(d.norm() - 1.0) < 1e-12) return names[k];
  return "the observed direction";
}

}  // namespace tensegrity::reports
