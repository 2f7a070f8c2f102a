#include "reports/headline.hpp"

#include "reports/html.hpp"
#include "reports/paper_comparison.hpp"

#include <algorithm>
#include <cmath>

namespace tensegrity::reports {

namespace {

std::string beam_prefix(const std::string& role) { return role == kRoleStandardBeam ? "standard_" : "clustered_"; }
bool is_beam(const std::string& role) { return role == kRoleStandardBeam || role == kRoleClusteredBeam; }

// Row of `csv` with the largest value in `column`.
size_t argmax_row(const CsvTable& csv, const std::string& column) {
  size_t best = 0;
  for (size_t r = 1; r < csv.rows.size(); ++r)
    if (csv.number(r, column) > csv.number(best, column)) best = r;
  return best;
}

int peak_node(const CaseResult& c) {
  double best = -1.0;
  int node = 0;
  for (int id : c.observed_nodes())
    if (c.max_abs(id) > best) {
      best = c.max_abs(id);
      node = id;
    }
  return node;
}

}  // namespace

std::vector<int> paper_actuators(const std::string& role, const PaperTables& paper) {
  if (is_beam(role)) return table4_actuators();
  if (role == kRoleTower)
    for (size_t r = 0; r < paper.table11.rows.size(); ++r)
      if (static_cast<int>(paper.table11.number(r, "actuator_count")) == 4)
        return parse_node_list(paper.table11.text(r, "actuator_nodes"));
  return {};
}

int headline_node(const StructureReport& s, const PaperTables& paper) {
  if (is_beam(s.paper_role) && !paper.table4.rows.empty())
    return static_cast<int>(paper.table4.number(argmax_row(paper.table4, beam_prefix(s.paper_role) + "uncontrolled_m"), "node"));
  if (s.paper_role == kRoleTower && !paper.table8.rows.empty())
    return static_cast<int>(paper.table8.number(argmax_row(paper.table8, "height_m"), "node"));
  const int u = s.uncontrolled_case();
  return u >= 0 ? peak_node(s.cases[u]) : (s.primary_case >= 0 ? peak_node(s.cases[s.primary_case]) : 0);
}

Headline headline(const StructureReport& s, const PaperTables& paper) {
  Headline h;
  h.node = headline_node(s, paper);
  h.paper_actuators = paper_actuators(s.paper_role, paper);
  h.controlled_case = h.paper_actuators.empty() ? s.primary_case : s.fmpc_case(h.paper_actuators);
  const int u = s.uncontrolled_case();
  const CaseResult* unc = u >= 0 ? &s.cases[u] : nullptr;
  const CaseResult* ctl = h.controlled_case >= 0 ? &s.cases[h.controlled_case] : nullptr;
  const double umax = unc ? unc->max_abs(h.node) : kNaN, cmax = ctl ? ctl->max_abs(h.node) : kNaN;
  if (unc && ctl) h.rates = case_rates(*unc, *ctl, h.node, s.model.load_hz);

  double pu = kNaN, pc = kNaN, pr = kNaN;
  if (is_beam(s.paper_role)) {
    const std::string p = beam_prefix(s.paper_role);
    for (size_t r = 0; r < paper.table4.rows.size(); ++r)
      if (static_cast<int>(paper.table4.number(r, "node")) == h.node) {
        pu = paper.table4.number(r, p + "uncontrolled_m");
        pc = paper.table4.number(r, p + "fmpc_m");
        pr = paper.table4.number(r, p + "control_rate_pct");
      }
  } else if (s.paper_role == kRoleTower) {
    for (size_t r = 0; r < paper.table8.rows.size(); ++r)
      if (static_cast<int>(paper.table8.number(r, "node")) == h.node) {
        pu = paper.table8.number(r, "uncontrolled_m");
        pc = paper.table8.number(r, "fmpc_m");
        pr = paper.table8.number(r, "control_rate_pct");
      }
  }
  const std::string n = "node " + std::to_string(h.node);
  h.rows.push_back({"uncontrolled max |u| (m), " + n, pu, umax, 3});
  h.rows.push_back({"FMPC max |u| (m), " + n, pc, cmax, 3});
  h.rows.push_back({"control rate, peak (%; the paper's definition)", pr, control_rate_pct(umax, cmax), 2});
  h.rows.push_back({"control rate, steady state (%; t \u2265 " + fixed(h.rates.steady_from_s, 1) + " s)", kNaN,
                    h.rates.steady_pct, 2});
  h.rows.push_back({"control rate, RMS (%)", kNaN, h.rates.rms_pct, 2});
  if (s.paper_role == kRoleTower && !paper.table10.rows.empty()) {
    double best = kNaN;
    for (size_t r = 0; r < paper.table10.rows.size(); ++r) {
      const double v = paper.table10.number(r, "objective");
      if (std::isnan(best) || v < best) best = v;
    }
    const int k = s.best_optimization(4);
    h.rows.push_back({"AFSA optimum, eq. 40 objective (m), 4 actuators", best,
                      k >= 0 ? s.optimizations[k].best_objective() : kNaN, 4});
  }
  return h;
}

}  // namespace tensegrity::reports
