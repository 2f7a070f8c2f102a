#include "reports/paper_verdict.hpp"

#include "reports/case_labels.hpp"
#include "reports/headline.hpp"
#include "reports/html.hpp"
#include "reports/paper_comparison.hpp"
#include "reports/paper_findings.hpp"

#include <algorithm>
#include <cmath>

namespace tensegrity::reports {

const char* outcome_text(Outcome o) {
  switch (o) {
    case Outcome::Reproduces: return "reproduces";
    case Outcome::DoesNotReproduce: return "does not reproduce";
    case Outcome::Note: return "note";
    case Outcome::NotRun: return "not run";
  }
  return "";
}

double rayleigh_ratio(double a0, double a1, double f_hz) {
  const double w = 2.0 * M_PI * f_hz;
  return w > 0.0 ? a0 / (2.0 * w) + a1 * w / 2.0 : kNaN;
}

namespace {

std::string verdict_pct(double v) { return significant(v, 3) + " %"; }
std::string verdict_m(double v) { return significant(v, 3) + " m"; }

const ReconstructionGap* verdict_gap(const std::vector<ReconstructionGap>& gaps, const std::string& role) {
  for (const auto& g : gaps)
    if (g.role == role && g.error.empty()) return &g;
  return nullptr;
}

// The uncontrolled peak of the headline node against the paper's, and why.
VerdictLine peak_line(const Headline& h, const ReconstructionGap* g) {
  VerdictLine l{"uncontrolled peak", Outcome::NotRun, ""};
  const double ours = h.rows[0].ours, paper = h.rows[0].paper;
  if (!std::isfinite(ours) || !std::isfinite(paper)) {
    l.sentence = "No uncontrolled run of node " + std::to_string(h.node) + " to set beside the paper's.";
    return l;
  }
  const double ratio = ours / paper;
  const bool ok = std::abs(ratio - 1.0) <= kPeakAgreementRelative;
  l.outcome = ok ? Outcome::Reproduces : Outcome::DoesNotReproduce;
  l.sentence = "Uncontrolled, node " + std::to_string(h.node) + " peaks at " + verdict_m(ours) + " against the paper's " +
               verdict_m(paper) + " (" + significant(ratio, 3) + " times): " +
               (ok ? "within " + fixed(100.0 * kPeakAgreementRelative, 0) + " %."
                   : "outside " + fixed(100.0 * kPeakAgreementRelative, 0) + " %.");
  if (!ok && g)
    l.sentence += " The load (" + significant(g->load_hz, 3) + " Hz) sits at " + significant(g->load_hz / g->first_mode_hz, 3) +
                  " times our first natural frequency (" + significant(g->first_mode_hz, 3) +
                  " Hz), which amplifies the static " + verdict_m(g->static_m) + " " + significant(g->amplification(), 3) +
                  " times in steady state, and the start-up adds " + significant(g->start_up(), 3) +
                  " times; the paper gives neither its node coordinates nor its damping.";
  return l;
}

// The choices the paper leaves open that decide a controlled rate, as our run made them.
std::string open_choices(const CaseResult& c, double load_hz) {
  std::string s;
  if (c.result.fmpc)
    append_item(s, ", ", "prediction horizon " + std::to_string(c.result.fmpc->prediction_horizon) + " steps (" +
                             significant(c.result.fmpc->prediction_horizon * c.result.time_step_s, 3) + " s)");
  if (c.result.settings && load_hz > 0.0)
    append_item(s, ", ", "damping ratio " +
                             verdict_pct(100.0 * rayleigh_ratio(c.result.settings->rayleigh_a0,
                                                                c.result.settings->rayleigh_a1, load_hz)) +
                             " at the load frequency");
  append_item(s, ", ", std::isfinite(c.saturation_N()) ? "input limit " + significant(c.saturation_N() / 1e3, 3) + " kN"
                                                         : std::string("no input limit"));
  return s;
}

VerdictLine rate_line(const StructureReport& s, const Headline& h) {
  VerdictLine l{"control rate", Outcome::NotRun, ""};
  if (h.controlled_case < 0) {
    l.sentence = "No FMPC run with the paper's actuators (" + format_node_list(h.paper_actuators) + ").";
    return l;
  }
  const CaseResult& c = s.cases[h.controlled_case];
  const double ours = h.rows[2].ours, paper = h.rows[2].paper;
  l.sentence = case_title(c) + " lowers that peak by " + verdict_pct(ours);
  if (!std::isfinite(paper) || !std::isfinite(ours)) {
    l.sentence += ".";
    return l;
  }
  const double d = ours - paper;
  const bool ok = std::abs(d) <= kRateAgreementPoints;
  l.outcome = ok ? Outcome::Reproduces : Outcome::DoesNotReproduce;
  l.sentence += " against the paper's " + verdict_pct(paper) + ": " +
                (ok ? "within " + fixed(kRateAgreementPoints, 0) + " points."
                    : significant(std::abs(d), 3) + " points " + (d > 0 ? "higher" : "lower") +
                          ". The rate rests on choices the paper leaves open; ours: " +
                          open_choices(c, s.model.load_hz) + ".");
  return l;
}

// The best 4-actuator placement we know of: certified (enumerated) or the best search.
struct KnownOptimum {
  double objective = kNaN;
  std::vector<std::string> actuators;
  bool certified = false;
};
KnownOptimum known_optimum(const StructureReport& s, int count) {
  KnownOptimum k;
  for (const auto& o : s.optimizations) {
    if (o.actuator_count != count || o.robust) continue;
    if (std::isfinite(o.exhaustive_optimum())) return {o.exhaustive_optimum(), o.exhaustive_best(), true};
    if (o.method() == SearchMethod::Exhaustive) return {o.best_objective(), o.best(), true};
  }
  const int b = s.best_optimization(count);
  if (b >= 0) k = {s.optimizations[b].best_objective(), s.optimizations[b].best(), false};
  return k;
}

VerdictLine placement_line(const StructureReport& s, const Headline& h, const PaperTables& paper) {
  VerdictLine l{"placement", Outcome::NotRun, ""};
  const int count = static_cast<int>(h.paper_actuators.size());
  const KnownOptimum best = known_optimum(s, count);
  if (h.controlled_case < 0 || !std::isfinite(best.objective)) {
    l.sentence = "No search of " + std::to_string(count) + "-actuator placements to rate the paper's against.";
    return l;
  }
  const double theirs = s.cases[h.controlled_case].objective();
  const double ratio = theirs / best.objective;
  const bool ok = ratio <= 1.0 + kPlacementAgreementRelative;
  l.outcome = ok ? Outcome::Reproduces : Outcome::DoesNotReproduce;
  double paper_best = kNaN;
  for (size_t r = 0; r < paper.table10.rows.size(); ++r) {
    const double v = paper.table10.number(r, "objective");
    if (std::isnan(paper_best) || v < paper_best) paper_best = v;
  }
  l.sentence = "The paper's AFSA placement (" + format_node_list(h.paper_actuators) + ") scores " + verdict_m(theirs) +
               " on eq. 40 on our model, " + significant(ratio, 3) + " times " +
               (best.certified ? "the certified optimum" : "our best search's") + " of " + verdict_m(best.objective) +
               " (" + format_actuators(best.actuators) + "): " +
               (ok ? "optimal within " + fixed(100.0 * kPlacementAgreementRelative, 0) + " %."
                   : "not optimal on our model.") +
               (std::isfinite(paper_best) ? " The paper's own optimum is " + verdict_m(paper_best) + " (Table 10)." : "");
  return l;
}

// The headline case on the nonlinear structure from the settled prestress,
// the linear model from the same state beside it.
std::vector<VerdictLine> structure_lines(const StructureReport& s, const Headline& h) {
  std::vector<VerdictLine> out;
  if (!s.plant_comparison) {
    out.push_back({"on the structure", Outcome::NotRun, "The linear model vs the structure runs were not made."});
    return out;
  }
  const PlantComparison& pc = *s.plant_comparison;
  if (!pc.file.ok) {
    out.push_back({"on the structure", Outcome::NotRun, "The structure could not be run: " + pc.file.reason + "."});
    return out;
  }
  const CaseResult *nu = pc.find(PlantKind::Nonlinear, "uncontrolled"), *nc = pc.find(PlantKind::Nonlinear, "paper");
  const CaseResult *lu = pc.find(PlantKind::Linear, "uncontrolled"), *lc = pc.find(PlantKind::Linear, "paper");
  const std::string node = "node " + std::to_string(h.node);
  if (!nu || !nc) {
    out.push_back({"on the structure", Outcome::NotRun, "A run on the nonlinear structure failed."});
    return out;
  }
  const double rate = control_rate_pct(nu->max_abs(h.node), nc->max_abs(h.node));
  const double paper = h.rows[2].paper;
  VerdictLine l{"control rate", Outcome::Note, ""};
  l.sentence = "The same FMPC lowers " + node + "'s peak by " + verdict_pct(rate) + ", from " + verdict_m(nu->max_abs(h.node)) + " to " +
               verdict_m(nc->max_abs(h.node));
  if (std::isfinite(paper) && std::isfinite(rate)) {
    const bool ok = std::abs(rate - paper) <= kRateAgreementPoints;
    l.outcome = ok ? Outcome::Reproduces : Outcome::DoesNotReproduce;
    l.sentence += ", against the paper's " + verdict_pct(paper) + ": " +
                  (ok ? "within " + fixed(kRateAgreementPoints, 0) + " points."
                      : significant(std::abs(rate - paper), 3) + " points " + (rate > paper ? "higher." : "lower."));
  } else {
    l.sentence += ".";
  }
  out.push_back(l);
  if (lu && lc && lu->result.validity) {
    const Validity& v = *lu->result.validity;
    const double lin_rate = control_rate_pct(lu->max_abs(h.node), lc->max_abs(h.node));
    VerdictLine m{"linear model from that state", Outcome::Note, ""};
    if (v.displacement_verdict == Verdict::Warn)
      m.sentence = "The linear model from that state predicts an uncontrolled peak of " +
                   verdict_m(v.peak_displacement_m) + " (" + verdict_pct(100.0 * v.displacement_ratio) +
                   " of the structure's " + verdict_m(v.structure_size_m) + ", valid below " +
                   verdict_pct(100.0 * v.thresholds.displacement_ratio) +
                   "): outside the model's range, so its " + verdict_pct(lin_rate) + " rate rates nothing.";
    else
      m.sentence = "The linear model from that state gives " + verdict_pct(lin_rate) + " within its range (peak " +
                   verdict_pct(100.0 * v.displacement_ratio) + " of the size).";
    out.push_back(m);
  }
  if (nc->result.validity && nc->result.validity->overall() == Verdict::Warn) {
    const Validity& v = *nc->result.validity;
    std::string what;
    if (v.strain_verdict == Verdict::Warn)
      append_item(what, "; ", "member " + v.peak_strain_member + " strains to " + verdict_pct(100.0 * v.peak_strain) +
                                  " (limit " + verdict_pct(100.0 * v.thresholds.strain) + ")");
    if (v.sign_verdict == Verdict::Warn)
      append_item(what, "; ", std::to_string(v.sign_changes.size()) + " members change sign (slack cable or strut in tension)");
    if (v.displacement_verdict == Verdict::Warn)
      append_item(what, "; ", "the peak displacement is " + verdict_pct(100.0 * v.displacement_ratio) +
                                  " of the size (limit " + verdict_pct(100.0 * v.thresholds.displacement_ratio) + ")");
    if (!what.empty())
      out.push_back({"validity", Outcome::Note,
                     "Even controlled, " + what +
                         ": the rates hold for this elastic model, not for a structure built of real members."});
  }
  return out;
}

// The paper's finding 1 (clustered beats standard) on the linear model and on the structure.
VerdictLine finding1_line(const ReportInput& in, const PaperTables& paper) {
  VerdictLine l{"finding 1", Outcome::NotRun, ""};
  const std::vector<Finding> f = paper_findings(in, paper);
  const StructureReport *sb = in.by_role(kRoleStandardBeam), *cb = in.by_role(kRoleClusteredBeam);
  if (f.empty() || !sb || !cb) return l;
  l.sentence = "The paper's finding 1, clustered beats standard for the same actuators: on the linear model it " +
               std::string(finding_verdict_text(f[0].verdict)) + " (" + std::to_string(f[0].supporting) + " of " +
               std::to_string(f[0].compared) + " comparisons)";
  l.outcome = f[0].verdict == FindingVerdict::Holds ? Outcome::Reproduces : Outcome::DoesNotReproduce;
  const Finding s1 = paper_findings_on_structure(in, paper)[0];
  if (s1.verdict == FindingVerdict::NotComputed) {
    l.sentence += "; not run on the structure.";
    return l;
  }
  const char* verb = s1.verdict == FindingVerdict::Holds         ? "holds"
                     : s1.verdict == FindingVerdict::DoesNotHold ? "reverses"
                                                                 : "holds only in part";
  l.sentence += "; on the structure it " + std::string(verb) + " (" + std::to_string(s1.supporting) + " of " +
                std::to_string(s1.compared) + " Table 4 nodes)";
  auto structure_rate = [&](const StructureReport& s, int node) {
    const CaseResult *u = s.plant_comparison->find(PlantKind::Nonlinear, "uncontrolled"),
                     *c = s.plant_comparison->find(PlantKind::Nonlinear, "paper");
    return u && c ? control_rate_pct(u->max_abs(node), c->max_abs(node)) : kNaN;
  };
  const int node = headline_node(*sb, paper);
  l.sentence += ": standard " + verdict_pct(structure_rate(*sb, node)) + ", clustered " +
                verdict_pct(structure_rate(*cb, node)) + " at node " + std::to_string(node) + " with actuators " +
                format_node_list(table4_actuators()) + ".";
  if (s1.verdict != FindingVerdict::Holds) l.outcome = Outcome::DoesNotReproduce;
  return l;
}

// What the validity of the model's prestress means for the linear-model numbers.
VerdictLine prestress_line(const ReportInput& in) {
  VerdictLine l{"validity", Outcome::Note, ""};
  int out_of_equilibrium = 0, checked = 0;
  double lo = kNaN, hi = kNaN;
  for (const auto& s : in.structures) {
    if (s.paper_role.empty() || !s.check) continue;
    ++checked;
    const double r = s.check->equilibrium.residual_relative;
    if (r > s.check->tolerance) {
      ++out_of_equilibrium;
      lo = std::isnan(lo) ? r : std::min(lo, r);
      hi = std::isnan(hi) ? r : std::max(hi, r);
    }
  }
  if (checked == 0) return {"validity", Outcome::NotRun, "No prestress checks (check.json) beside the runs."};
  if (out_of_equilibrium == 0) {
    l.sentence = "The model's prestress is in equilibrium on every structure checked: the linear-model numbers are "
                 "about a state the structure can hold.";
    return l;
  }
  const std::string range = out_of_equilibrium == 1 || significant(100.0 * lo, 3) == significant(100.0 * hi, 3)
                                ? verdict_pct(100.0 * hi)
                                : significant(100.0 * lo, 3) + "-" + verdict_pct(100.0 * hi);
  l.sentence = "The prestress the paper tabulates is out of equilibrium on " + std::to_string(out_of_equilibrium) +
               " of our " + std::to_string(checked) + " structures (residual " + range +
               " of the largest member force): the linear-model rows are about that prestress as given, which the "
               "structure cannot hold at rest; the rows on the structure start from the settled state instead.";
  return l;
}

}  // namespace

PaperVerdict paper_verdict(const ReportInput& in, const PaperTables& paper, const std::vector<ReconstructionGap>& gaps) {
  PaperVerdict v;
  v.citation = "The paper: " + paper.citation.text() + "." +
               (paper.citation.authors.empty() ? " Its authors and venue are not recorded with the study's copy of it."
                                               : "");
  for (const auto& s : in.structures) {
    if (s.paper_role.empty()) continue;
    const Headline h = headline(s, paper);
    StructureVerdict sv;
    sv.role = s.paper_role;
    sv.title = s.title;
    sv.node = h.node;
    sv.headline_case = h.controlled_case >= 0 ? case_title(s.cases[h.controlled_case]) : "-";
    sv.linear.push_back(peak_line(h, verdict_gap(gaps, s.paper_role)));
    sv.linear.push_back(rate_line(s, h));
    if (s.paper_role == kRoleTower) sv.linear.push_back(placement_line(s, h, paper));
    sv.structure = structure_lines(s, h);
    v.structures.push_back(std::move(sv));
  }
  VerdictLine f1 = finding1_line(in, paper);
  if (!f1.sentence.empty()) v.overall.push_back(std::move(f1));
  v.overall.push_back(prestress_line(in));
  return v;
}

}  // namespace tensegrity::reports
