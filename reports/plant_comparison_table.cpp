#include "reports/plant_comparison_table.hpp"

#include "reports/case_labels.hpp"
#include "reports/control_rates.hpp"
#include "reports/headline.hpp"
#include "reports/html.hpp"
#include "reports/validity_summary.hpp"

#include <cmath>

namespace tensegrity::reports {

namespace {

std::string role_text(const std::string& role) {
  if (role == "paper") return "the paper's FMPC case";
  if (role == "afsa") return "AFSA-best placement";
  return role;
}

Cell verdict_cell(const CaseResult& c, ValidityCheck check) {
  const auto v = validity_verdict(c, check);
  if (!v) return td("-");
  return td(std::string(verdict_name(*v)) + ": " + validity_figure(c, check), *v == Verdict::Warn ? "warn" : "pass");
}

}  // namespace

bool outside_linear_range(const PlantRun& run, const CaseResult& c) {
  return run.plant == PlantKind::Linear && c.result.validity &&
         c.result.validity->displacement_verdict == Verdict::Warn;
}

HtmlTable plant_comparison_table(const StructureReport& s, const PaperTables& paper, const std::string& id) {
  HtmlTable t;
  t.id = id;
  const int node = headline_node(s, paper);
  t.caption = "The same FMPC gains (designed on the linear model) on the structure (geometrically nonlinear) and on "
              "the linear model, both from the settled prestress; rates of node " +
              std::to_string(node) + " (%), displacements in m";
  std::vector<Cell> head{th("Case"), th("Plant"), th("Actuators"), th("Max |u| (m)"), th("Rate, peak (%)"),
                         th("Rate, steady (%)"), th("Rate, RMS (%)"), th("Objective eq. 40 (m)"),
                         th("Uncontrolled objective, same plant (m)"), th("Same controller on the linear model (m)"),
                         th("Newton iterations / step")};
  t.head.push_back(head);
  if (!s.plant_comparison) return t;
  const PlantComparison& pc = *s.plant_comparison;
  // The structure's rows lead; the linear model's follow.
  std::vector<size_t> order;
  for (PlantKind plant : {PlantKind::Nonlinear, PlantKind::Linear})
    for (size_t k = 0; k < pc.file.runs.size(); ++k)
      if (pc.file.runs[k].plant == plant) order.push_back(k);
  for (size_t k : order) {
    const PlantRun& run = pc.file.runs[k];
    std::vector<Cell> row{td(run.role == "uncontrolled" ? "uncontrolled" : role_text(run.role)), td(plant_kind_name(run.plant)),
                          td(run.actuators.empty() ? "none" : actuators_in_words(run.actuators))};
    if (!run.ok || pc.cases[k].dir.empty()) {
      row.push_back(td("failed: " + run.reason, "warn"));
      t.body.push_back(std::move(row));
      continue;
    }
    const CaseResult& c = pc.cases[k];
    const CaseResult* unc = pc.find(run.plant, "uncontrolled");
    const ControlRates r = c.controlled() && unc ? case_rates(*unc, c, node, s.model.load_hz) : ControlRates{};
    row.push_back(td(significant(c.max_abs(node), 3), "num"));
    if (outside_linear_range(run, c)) {
      Cell out = td("outside the linear model's range (peak " +
                        significant(100.0 * c.result.validity->displacement_ratio, 3) + " % of the size, valid below " +
                        significant(100.0 * c.result.validity->thresholds.displacement_ratio, 3) + " %): not rated",
                    "warn outside-range");
      out.colspan = 3;
      row.push_back(out);
    } else {
      row.push_back(td(significant(r.peak_pct, 3), "num"));
      row.push_back(td(significant(r.steady_pct, 3), "num"));
      row.push_back(td(significant(r.rms_pct, 3), "num"));
    }
    const SimulationResult& res = c.result;
    row.push_back(td(significant(res.objective, 4), "num"));
    row.push_back(td(significant(res.uncontrolled_objective.value_or(kNaN), 4), "num"));
    row.push_back(td(significant(res.nonlinear ? res.nonlinear->linear_model_objective : kNaN, 4), "num"));
    row.push_back(td(significant(res.nonlinear ? res.nonlinear->newton_iterations_per_step : kNaN, 3), "num"));
    t.body.push_back(std::move(row));
  }
  t.notes.push_back("Rates: (uncontrolled - controlled) / uncontrolled on the same plant; peak = max |u| over the run "
                    "(the paper's), steady = max |u| over the last " + std::to_string(kSteadyLoadPeriods) +
                    " load periods, RMS over the run. The AFSA placement was searched on the linear model with the "
                    "model's prestress (as the study's other searches).");
  return t;
}

HtmlTable plant_validity_table(const StructureReport& s, const std::string& id) {
  HtmlTable t;
  t.id = id;
  t.caption = "Validity checks of these runs (the structure's first, then the linear model's)";
  std::vector<Cell> head{th("Case"), th("Plant"), th("Actuators")};
  for (const auto& c : validity_checks()) head.push_back(th(validity_check_title(c)));
  t.head.push_back(head);
  if (!s.plant_comparison) return t;
  const PlantComparison& pc = *s.plant_comparison;
  for (PlantKind plant : {PlantKind::Nonlinear, PlantKind::Linear})
    for (size_t k = 0; k < pc.file.runs.size(); ++k) {
      const PlantRun& run = pc.file.runs[k];
      if (run.plant != plant || !run.ok || pc.cases[k].dir.empty()) continue;
      std::vector<Cell> row{td(run.role == "uncontrolled" ? "uncontrolled" : role_text(run.role)),
                            td(plant_kind_name(run.plant)),
                            td(run.actuators.empty() ? "none" : actuators_in_words(run.actuators))};
      for (const auto& check : validity_checks()) row.push_back(verdict_cell(pc.cases[k], check));
      t.body.push_back(std::move(row));
    }
  return t;
}

namespace {

std::string state_name(PrestressMode m) {
  switch (m) {
    case PrestressMode::AsGiven: return "model's prestress as given (the tables)";
    case PrestressMode::SelfEquilibrated: return "nearest self-equilibrated prestress";
    case PrestressMode::Settled: return "settled prestress (the structure's runs)";
  }
  return prestress_mode_name(m);
}

// Index of the listed mode nearest the load (by frequency ratio), -1 for none.
int nearest_mode(const StateModes& m, double load_hz) {
  int best = -1;
  for (size_t i = 0; i < m.frequencies_hz.size(); ++i)
    if (m.frequencies_hz[i] > 0.0 &&
        (best < 0 || std::abs(std::log(load_hz / m.frequencies_hz[i])) <
                         std::abs(std::log(load_hz / m.frequencies_hz[best]))))
      best = static_cast<int>(i);
  return best;
}

}  // namespace

HtmlTable state_modes_table(const std::vector<StateModes>& states, double load_hz, const std::string& id) {
  HtmlTable t;
  t.id = id;
  t.caption = "Lowest natural frequencies about each prestress state, beside the load's";
  t.head.push_back({th("Prestress state"), th("Lowest natural frequencies (Hz)"), th("Load (Hz)"),
                    th("Nearest mode / load"), th("Damping ratio at the first mode (%)"),
                    th("Damping ratio at the load (%)")});
  for (const auto& m : states) {
    if (!m.error.empty()) {
      t.body.push_back({td(state_name(m.mode)), td("not computed: " + m.error, "warn")});
      continue;
    }
    std::string f;
    for (double v : m.frequencies_hz) append_item(f, ", ", significant(v, 3));
    const int k = nearest_mode(m, load_hz);
    t.body.push_back({td(state_name(m.mode)), td(f.empty() ? "-" : f, "num"), td(significant(load_hz, 3), "num"),
                      td(k >= 0 ? significant(m.frequencies_hz[k] / load_hz, 3) : "-", "num"),
                      td(significant(100.0 * m.damping_ratio(m.first_hz()), 3), "num"),
                      td(significant(100.0 * m.damping_ratio(load_hz), 3), "num")});
  }
  t.notes.push_back("Frequencies of the linear model (eq. 4) about each state: K from that state's geometry and member "
                    "forces, the lumped mass; damping ratio of the model's Rayleigh damping C = a0 M + a1 K, "
                    "zeta = a0 / (2 w) + a1 w / 2.");
  return t;
}

std::string state_modes_sentence(const std::vector<StateModes>& states, double load_hz) {
  std::string s;
  for (const auto& m : states) {
    const int k = nearest_mode(m, load_hz);
    if (!m.error.empty() || k < 0 || !(load_hz > 0.0)) continue;
    const double f = m.frequencies_hz[k], zeta = m.damping_ratio(f), r = load_hz / f;
    const bool resonant = std::abs(1.0 - r) <= 2.0 * zeta;
    std::string line = "About the " + state_name(m.mode) + " the mode nearest the load is mode " +
                       std::to_string(k + 1) + " at " + significant(f, 3) + " Hz, " + significant(f / load_hz, 3) +
                       " times the load's " + significant(load_hz, 3) + " Hz, with " +
                       significant(100.0 * zeta, 3) + " % damping: ";
    line += resonant ? "the load sits in its half-power band, so the linear response there is resonant."
                     : "outside its half-power band (" + significant(200.0 * zeta, 3) + " %), not resonant.";
    append_item(s, " ", line);
  }
  return s;
}

std::string start_state_text(const StructureReport& s) {
  if (!s.plant_comparison) return "";
  const PlantComparisonFile& f = s.plant_comparison->file;
  std::string t;
  if (!f.ok) return "The structure's runs could not start: " + f.reason + ".";
  if (f.settle && f.settle->settled) {
    const SettledState& st = *f.settle->settled;
    t = "These runs start from the settled prestress: the members built with the rest lengths of the model's forces "
        "and released to their static equilibrium, which moved node " + std::to_string(st.max_movement_node) + " by " +
        significant(st.max_node_movement_m, 3) + " m and changed a member force by up to " +
        significant(f.settle->max_force_change_N / 1e3, 3) + " kN.";
  } else {
    t = std::string("These runs start from the ") + prestress_mode_name(f.prestress) + " prestress.";
  }
  if (s.check) {
    const double r = s.check->equilibrium.residual_relative;
    t += r > s.check->tolerance
             ? " The runs above and the paper's tables use the model's prestress as given, which is not in equilibrium "
               "(residual " + significant(100.0 * r, 3) + " % of the largest member force): a different state, so "
               "different numbers."
             : " The model's prestress is in equilibrium (residual " + significant(100.0 * r, 3) +
                   " % of the largest member force), so both start from nearly the same state.";
  }
  return t;
}

std::string settle_summary(const PlantComparison& c) {
  if (!c.file.ok) return "The comparison could not run: " + c.file.reason;
  if (!c.file.settle) return std::string("Prestress: ") + prestress_mode_name(c.file.prestress) + ".";
  const PrestressRecord& st = *c.file.settle;
  return std::string("Prestress ") + prestress_mode_name(st.mode) + ": " + st.summary +
         "; largest member force change from the model's prestress " + fixed(st.max_force_change_N, 0) + " N.";
}

}  // namespace tensegrity::reports
