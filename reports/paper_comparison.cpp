#include "reports/paper_comparison.hpp"

#include "reports/html.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <set>

namespace tensegrity::reports {

double control_rate_pct(double uncontrolled, double controlled) {
  if (!std::isfinite(uncontrolled) || !std::isfinite(controlled) || uncontrolled <= 0.0) return kNaN;
  return 100.0 * (uncontrolled - controlled) / uncontrolled;
}

std::vector<int> table4_actuators() { return {28, 31, 32, 33}; }

namespace {

std::string nodes_text(const std::vector<int>& nodes) { return format_node_list(nodes); }
std::string nodes_text(const std::vector<std::string>& labels) { return format_actuators(labels); }

std::string signed_fixed(double v, int decimals) {
  std::string s = fixed(v, decimals);
  if (std::isfinite(v) && s != "-" && s[0] != '-' && s.find_first_not_of("0.") != std::string::npos) s = "+" + s;
  return s;
}

// paper | ours | ours - paper
void triple(std::vector<Cell>& row, double paper, double ours, int decimals) {
  row.push_back(td(fixed(paper, decimals), "num paper"));
  row.push_back(td(fixed(ours, decimals), "num ours"));
  row.push_back(td(signed_fixed(std::isfinite(paper) ? ours - paper : kNaN, decimals), "num diff"));
}

void triple_head(std::vector<Cell>& row, int times) {
  for (int i = 0; i < times; ++i) {
    row.push_back(th("paper"));
    row.push_back(th("ours"));
    row.push_back(th("\u0394"));
  }
}

// Max displacement of `node` in case `k` of `s` (NaN when absent).
double max_of(const StructureReport* s, int k, int node) {
  if (!s || k < 0) return kNaN;
  return s->cases[k].max_abs(node);
}

const char* kMissingBeam =
    "No run of this structure with a paper role was given; ours shows \"-\".";

}  // namespace

HtmlTable table4(const ReportInput& in, const PaperTables& paper) {
  HtmlTable t;
  t.id = "table-4-data";
  t.caption = "Table 4: maximum displacement (m) and control rate (%) per node, "
              "FMPC with actuators at nodes " + nodes_text(table4_actuators());
  t.head.push_back({th("Node", 1, 3), th("Standard tensegrity beam", 9), th("Clustered tensegrity beam", 9)});
  t.head.push_back({});
  for (int b = 0; b < 2; ++b)
    for (const char* q : {"Uncontrolled (m)", "With FMPC (m)", "Control rate (%)"}) t.head[1].push_back(th(q, 3));
  t.head.push_back({});
  triple_head(t.head[2], 6);

  const StructureReport* beams[2] = {in.by_role(kRoleStandardBeam), in.by_role(kRoleClusteredBeam)};
  const char* prefix[2] = {"standard_", "clustered_"};
  int unc[2], ctl[2];
  for (int b = 0; b < 2; ++b) {
    unc[b] = beams[b] ? beams[b]->uncontrolled_case() : -1;
    ctl[b] = beams[b] ? beams[b]->fmpc_case(table4_actuators()) : -1;
  }
  const auto& csv = paper.table4;
  for (size_t r = 0; r < csv.rows.size(); ++r) {
    int node = static_cast<int>(csv.number(r, "node"));
    std::vector<Cell> row{td(std::to_string(node), "num")};
    for (int b = 0; b < 2; ++b) {
      std::string p = prefix[b];
      double u = max_of(beams[b], unc[b], node), c = max_of(beams[b], ctl[b], node);
      triple(row, csv.number(r, p + "uncontrolled_m"), u, 2);
      triple(row, csv.number(r, p + "fmpc_m"), c, 2);
      triple(row, csv.number(r, p + "control_rate_pct"), control_rate_pct(u, c), 2);
    }
    t.body.push_back(std::move(row));
  }
  for (int b = 0; b < 2; ++b) {
    const char* name = b == 0 ? "standard" : "clustered";
    if (!beams[b]) t.notes.push_back(std::string(name) + " beam: " + kMissingBeam);
    else if (unc[b] < 0 || ctl[b] < 0)
      t.notes.push_back(std::string(name) + " beam: no " + (unc[b] < 0 ? "uncontrolled" : "FMPC " + nodes_text(table4_actuators())) + " run.");
  }
  t.notes.push_back("\u0394 = ours - paper. Control rate = (uncontrolled - controlled) / uncontrolled "
                    "of the maximum displacement (paper section 5.1). The paper prints node 32 "
                    "uncontrolled 2.13 m here and node 33 = 2.13 m in Table 5.");
  return t;
}

HtmlTable table5(const ReportInput& in, const PaperTables& paper) {
  HtmlTable t;
  t.id = "table-5-data";
  t.caption = "Table 5: maximum displacement of node 33 (m) and control rate (%) under each actuator policy";
  t.head.push_back({th("Actuators", 1, 3), th("Standard tensegrity beam", 6), th("Clustered tensegrity beam", 6)});
  t.head.push_back({th("Max. displacement (m)", 3), th("Control rate (%)", 3),
                    th("Max. displacement (m)", 3), th("Control rate (%)", 3)});
  t.head.push_back({});
  triple_head(t.head[2], 4);

  const auto& csv = paper.table5;
  std::vector<std::string> order;  // actuator sets in the paper's order
  std::map<std::pair<std::string, std::string>, size_t> row_of;
  for (size_t r = 0; r < csv.rows.size(); ++r) {
    std::string set = csv.text(r, "actuator_nodes");
    if (std::find(order.begin(), order.end(), set) == order.end()) order.push_back(set);
    row_of[{csv.text(r, "structure"), set}] = r;
  }
  const int node = 33;
  const StructureReport* beams[2] = {in.by_role(kRoleStandardBeam), in.by_role(kRoleClusteredBeam)};
  const char* names[2] = {"standard", "clustered"};
  int missing = 0;
  for (const auto& set : order) {
    std::vector<Cell> row{td(set == "none" ? "uncontrolled" : set)};
    std::vector<int> nodes = parse_node_list(set);
    for (int b = 0; b < 2; ++b) {
      auto it = row_of.find({names[b], set});
      double pmax = it == row_of.end() ? kNaN : csv.number(it->second, "max_displacement_m");
      double prate = it == row_of.end() ? kNaN : csv.number(it->second, "control_rate_pct");
      int unc = beams[b] ? beams[b]->uncontrolled_case() : -1;
      int k = nodes.empty() ? unc : (beams[b] ? beams[b]->fmpc_case(nodes) : -1);
      double u = max_of(beams[b], unc, node), c = max_of(beams[b], k, node);
      if (k < 0) ++missing;
      triple(row, pmax, c, 2);
      triple(row, prate, nodes.empty() ? kNaN : control_rate_pct(u, c), 2);
    }
    t.body.push_back(std::move(row));
  }
  if (missing > 0) t.notes.push_back(std::to_string(missing) + " policy cells have no run and show \"-\".");
  t.notes.push_back("\u0394 = ours - paper. The paper leaves the control rate of the uncontrolled rows empty.");
  return t;
}

std::vector<std::string> table8_actuators(const StructureReport& tower, bool* ours) {
  int k = tower.best_optimization(4);
  if (ours) *ours = k >= 0;
  if (k >= 0) return tower.optimizations[k].best();
  return node_labels({4, 11, 12, 18});
}

HtmlTable table8(const ReportInput& in, const PaperTables& paper) {
  HtmlTable t;
  t.id = "table-8-data";
  const StructureReport* tower = in.by_role(kRoleTower);
  bool ours_set = false;
  std::vector<std::string> set = tower ? table8_actuators(*tower, &ours_set) : node_labels({4, 11, 12, 18});
  t.caption = "Table 8: maximum displacement (m) and control rate (%) per tower layer, FMPC with "
              "the AFSA-optimal 4 actuators (paper: 4 11 12 18; ours: " +
              (ours_set ? nodes_text(set) : std::string("not optimized, the paper's set used")) + ")";
  t.head.push_back({th("Height (m)", 1, 2), th("Node", 1, 2), th("Uncontrolled (m)", 3),
                    th("With FMPC (m)", 3), th("Control rate (%)", 3)});
  t.head.push_back({});
  triple_head(t.head[1], 3);
  int unc = tower ? tower->uncontrolled_case() : -1;
  int ctl = tower ? tower->fmpc_case(set) : -1;
  const auto& csv = paper.table8;
  for (size_t r = 0; r < csv.rows.size(); ++r) {
    int node = static_cast<int>(csv.number(r, "node"));
    double u = max_of(tower, unc, node), c = max_of(tower, ctl, node);
    std::vector<Cell> row{td(fixed(csv.number(r, "height_m"), 0), "num"), td(std::to_string(node), "num")};
    triple(row, csv.number(r, "uncontrolled_m"), u, 2);
    triple(row, csv.number(r, "fmpc_m"), c, 2);
    triple(row, csv.number(r, "control_rate_pct"), control_rate_pct(u, c), 2);
    t.body.push_back(std::move(row));
  }
  if (!tower) t.notes.push_back("No tower run was given; ours shows \"-\".");
  else if (ctl < 0) t.notes.push_back("No FMPC run of the tower with actuators " + nodes_text(set) + ".");
  t.notes.push_back("\u0394 = ours - paper.");
  return t;
}

namespace {

// Distinct evaluations of a search up to its convergence generation.
long evaluations_to_convergence(const OptimizeResult& o) {
  for (const auto& p : o.history)
    if (p.step == o.result.convergence_step) return p.evaluations;
  return o.evaluations();
}

double median_of(std::vector<double> v) {
  if (v.empty()) return kNaN;
  std::sort(v.begin(), v.end());
  const size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

// "16" for one value, "16 (12-20)" as median (range) for several.
std::string median_range(std::vector<double> v, int decimals) {
  if (v.empty()) return "-";
  std::sort(v.begin(), v.end());
  const size_t n = v.size();
  const double median = n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
  if (n == 1) return fixed(median, decimals);
  return fixed(median, decimals) + " (" + fixed(v.front(), decimals) + "-" + fixed(v.back(), decimals) + ")";
}

}  // namespace

double certified_optimum(const StructureReport& s, int count) {
  for (const auto& o : s.optimizations) {
    if (o.actuator_count != count || o.robust) continue;
    if (std::isfinite(o.exhaustive_optimum())) return o.exhaustive_optimum();
    if (o.method() == SearchMethod::Exhaustive) return o.best_objective();
  }
  return kNaN;
}

bool reaches(double objective, double optimum) {
  return std::isfinite(objective) && std::isfinite(optimum) &&
         objective <= optimum + kTieRelativeTolerance * std::abs(optimum);
}

HtmlTable table10(const ReportInput& in, const PaperTables& paper) {
  HtmlTable t;
  t.id = "table-10-data";
  t.caption = "Table 10: AFSA runs for 4 actuators on the tower: convergence, evaluations and objective (eq. 40), "
              "over every seed run";
  const StructureReport* tower = in.by_role(kRoleTower);
  const double optimum = tower ? certified_optimum(*tower, 4) : kNaN;
  const auto& csv = paper.table10;
  // The searches of each of the paper's cases, one per seed.
  std::vector<std::vector<const OptimizeResult*>> cases(csv.rows.size());
  bool any_timed = false;  // a wall time that measures closed-loop runs (not a store's lookups)
  for (size_t r = 0; r < csv.rows.size(); ++r) {
    const int fish = static_cast<int>(csv.number(r, "fish"));
    const int gens = static_cast<int>(csv.number(r, "total_iterations"));
    if (tower)
      for (const auto& run : tower->optimizations)
        if (run.afsa() && run.actuator_count == 4 && run.fish() == fish && run.generations() == gens) {
          cases[r].push_back(&run);
          any_timed = any_timed || run.store_before() == 0;
        }
  }
  std::vector<Cell> head{th("Fish N", 1, 2), th("Iterations", 1, 2), th("Convergence iteration", 2),
                         th("Evaluations to convergence", 1, 2)};
  head.push_back(any_timed ? th("Total time", 2) : th("Total time, paper (min)", 1, 2));
  for (Cell c : {th("Objective (m)", 3), th("Our best over the seeds (m)", 1, 2),
                 th("Seeds reaching the certified optimum", 1, 2), th("Our best placement(s)", 1, 2)})
    head.push_back(std::move(c));
  t.head.push_back(std::move(head));
  t.head.push_back({th("paper"), th("ours")});
  if (any_timed) {
    t.head[1].push_back(th("paper (min)"));
    t.head[1].push_back(th("ours (s)"));
  }
  for (Cell c : {th("paper"), th("ours, median"), th("\u0394")}) t.head[1].push_back(std::move(c));
  int missing = 0, cached = 0, seeds = 0;
  for (size_t r = 0; r < csv.rows.size(); ++r) {
    const auto& runs = cases[r];
    if (runs.empty()) ++missing;
    seeds = std::max(seeds, static_cast<int>(runs.size()));
    std::vector<double> conv, evals, times, objectives;
    int reached = 0;
    bool any_cached = false;
    std::set<std::string> placements;
    for (const OptimizeResult* o : runs) {
      conv.push_back(static_cast<double>(o->result.convergence_step));
      evals.push_back(static_cast<double>(evaluations_to_convergence(*o)));
      times.push_back(o->result.wall_time_s);
      objectives.push_back(o->best_objective());
      any_cached = any_cached || o->store_before() > 0;
      if (reaches(o->best_objective(), optimum)) ++reached;
      placements.insert(nodes_text(o->best()));
    }
    if (any_cached) ++cached;
    std::string sets;
    for (const auto& p : placements) append_item(sets, "; ", p);
    std::vector<Cell> row{td(std::to_string(static_cast<int>(csv.number(r, "fish"))), "num"),
                          td(std::to_string(static_cast<int>(csv.number(r, "total_iterations"))), "num"),
                          td(fixed(csv.number(r, "convergence_iteration"), 0), "num paper"),
                          td(median_range(conv, 0), "num ours"), td(median_range(evals, 0), "num ours"),
                          td(fixed(csv.number(r, "total_time_min"), 0), "num paper")};
    if (any_timed) row.push_back(td(runs.empty() ? "-" : (any_cached ? "from a store" : median_range(times, 2)), "num ours"));
    triple(row, csv.number(r, "objective"), median_of(objectives), 4);
    row.push_back(td(objectives.empty() ? "-" : fixed(*std::min_element(objectives.begin(), objectives.end()), 4), "num ours"));
    std::string rate = "-";
    if (!runs.empty() && std::isfinite(optimum))
      rate = std::to_string(reached) + " of " + std::to_string(runs.size()) + " (" +
             fixed(100.0 * reached / static_cast<double>(runs.size()), 0) + " %)";
    row.push_back(td(rate, "num"));
    row.push_back(td(runs.empty() ? "-" : sets));
    t.body.push_back(std::move(row));
  }
  if (missing > 0) t.notes.push_back(std::to_string(missing) + " of the paper's " + std::to_string(csv.rows.size()) +
                                     " runs were not repeated here and show \"-\".");
  t.notes.push_back("Ours: median (range) over the seeds run for each case (up to " + std::to_string(seeds) +
                    "); evaluations = distinct placements the search asked for, the hardware-independent cost. The "
                    "paper's minutes are from other hardware and another model, so no speed-up is given.");
  if (!any_timed && cached > 0)
    t.notes.push_back("Every case ran on a store of objectives computed by earlier searches (the certification of "
                      "Figure 7 computes every placement), so our wall times measure only the search's bookkeeping "
                      "and are not shown.");
  else if (cached > 0)
    t.notes.push_back(std::to_string(cached) + " case(s) ran on a store of objectives computed by earlier searches "
                      "(the certification of Figure 7 computes every placement): their wall times measure only the "
                      "search's bookkeeping, not closed-loop runs, and are shown as \"from a store\".");
  if (std::isfinite(optimum))
    t.notes.push_back("Certified optimum (every placement enumerated): " + fixed(optimum, 4) +
                      "; a seed reaches it when its best objective is within " + fixed(kTieRelativeTolerance * 1e9, 0) +
                      "e-9 relative.");
  const std::vector<TiedOptimum> ties = tied_optima(in.metadata, "tower", 4);
  if (ties.size() > 1) {
    std::string list;
    for (const auto& x : ties) append_item(list, ", ", x.actuators + " (" + fixed(x.objective, 6) + ")");
    t.notes.push_back("Optima tied by symmetry (equal objective to 1e-9 relative): " + list +
                      "; a search may report any of them.");
  }
  t.notes.push_back("Our objective is that of the reconstructed tower (node coordinates are not in the paper), so it "
                    "need not equal 22.3675.");
  return t;
}

std::vector<TiedOptimum> tied_optima(const nlohmann::json& metadata, const std::string& structure, int count) {
  std::vector<TiedOptimum> out;
  if (!metadata.is_object() || !metadata.contains("tied_optima")) return out;
  const auto& t = metadata["tied_optima"];
  const std::string key = std::to_string(count);
  if (!t.is_object() || !t.contains(structure) || !t[structure].is_object() || !t[structure].contains(key)) return out;
  for (const auto& e : t[structure][key])
    if (e.is_object() && e.contains("actuators") && e["actuators"].is_array() && e.contains("objective") &&
        e["objective"].is_number()) {
      std::vector<std::string> labels;
      for (const auto& l : e["actuators"])
        if (l.is_string()) labels.push_back(l.get<std::string>());
      out.push_back({format_actuators(labels), e["objective"].get<double>()});
    }
  return out;
}

HtmlTable table11(const ReportInput& in, const PaperTables& paper) {
  HtmlTable t;
  t.id = "table-11-data";
  t.caption = "Table 11: optimal placement for 3 to 7 actuators on the tower; displacement (m) and control rate (%) of nodes 15, 13, 18";
  t.head.push_back({th("Actuators", 1, 2), th("Optimal placement", 2), th("Node", 1, 2),
                    th("Displacement (m)", 3), th("Control rate (%)", 3)});
  t.head.push_back({th("paper"), th("ours")});
  triple_head(t.head[1], 2);
  const StructureReport* tower = in.by_role(kRoleTower);
  int unc = tower ? tower->uncontrolled_case() : -1;
  const auto& csv = paper.table11;
  std::set<int> missing;
  for (size_t r = 0; r < csv.rows.size(); ++r) {
    int count = static_cast<int>(csv.number(r, "actuator_count"));
    int node = static_cast<int>(csv.number(r, "node"));
    std::string ours_set = "-";
    int k = -1;
    if (count == 0) {
      k = unc;
      ours_set = "none";
    } else if (tower) {
      int o = tower->best_optimization(count);
      if (o >= 0) {
        ours_set = nodes_text(tower->optimizations[o].best());
        k = tower->fmpc_case(tower->optimizations[o].best());
      }
    }
    if (k < 0) missing.insert(count);
    double u = max_of(tower, unc, node), c = max_of(tower, k, node);
    std::vector<Cell> row{td(std::to_string(count), "num"), td(csv.text(r, "actuator_nodes"), "paper"),
                          td(ours_set, "ours"), td(std::to_string(node), "num")};
    triple(row, csv.number(r, "displacement_m"), c, 2);
    triple(row, csv.number(r, "control_rate_pct"), count == 0 ? kNaN : control_rate_pct(u, c), 2);
    t.body.push_back(std::move(row));
  }
  if (!missing.empty()) {
    std::string m;
    for (int c : missing) append_item(m, ", ", std::to_string(c));
    t.notes.push_back("No optimized FMPC run for actuator count(s) " + m + ".");
  }
  t.notes.push_back("\u0394 = ours - paper. The paper ran AFSA with 50 fish and 100 generations for this table.");
  return t;
}

ChartSpec control_rate_chart(const std::string& id, const ReportInput& in, const PaperTables& paper) {
  ChartSpec c;
  c.id = id;
  c.title = "Control rate against actuator count (Table 11)";
  c.x_label = "number of actuators";
  c.y_label = "control rate (%)";
  c.x_integer = true;
  const auto& csv = paper.table11;
  std::vector<int> counts, nodes;
  for (size_t r = 0; r < csv.rows.size(); ++r) {
    int count = static_cast<int>(csv.number(r, "actuator_count"));
    int node = static_cast<int>(csv.number(r, "node"));
    if (count > 0 && std::find(counts.begin(), counts.end(), count) == counts.end()) counts.push_back(count);
    if (std::find(nodes.begin(), nodes.end(), node) == nodes.end()) nodes.push_back(node);
  }
  for (int n : counts) c.x.push_back(n);
  const StructureReport* tower = in.by_role(kRoleTower);
  int unc = tower ? tower->uncontrolled_case() : -1;
  for (int node : nodes) {
    const std::string group = "node " + std::to_string(node);  // ours and the paper's in one colour
    Series ours{"ours, node " + std::to_string(node), {}, "line", "", group};
    Series theirs{"paper, node " + std::to_string(node), {}, "dashed", "", group};
    for (int count : counts) {
      double p = kNaN;
      for (size_t r = 0; r < csv.rows.size(); ++r)
        if (static_cast<int>(csv.number(r, "actuator_count")) == count &&
            static_cast<int>(csv.number(r, "node")) == node)
          p = csv.number(r, "control_rate_pct");
      theirs.values.push_back(p);
      double o = kNaN;
      if (tower) {
        int k = tower->best_optimization(count);
        int run = k >= 0 ? tower->fmpc_case(tower->optimizations[k].best()) : -1;
        o = control_rate_pct(max_of(tower, unc, node), max_of(tower, run, node));
      }
      ours.values.push_back(o);
    }
    c.series.push_back(std::move(ours));
    c.series.push_back(std::move(theirs));
  }
  return c;
}

}  // namespace tensegrity::reports
