#include "reports/reconstruction_gap.hpp"

#include "reports/headline.hpp"
#include "reports/html.hpp"
#include "solver/dynamics/load_response.hpp"
#include "solver/model/model.hpp"

#include <cmath>

namespace tensegrity::reports {

double ReconstructionGap::same_mass_stiffness_ratio() const {
  const double r2 = std::pow(load_hz / first_mode_hz, 2);
  const double c = peak_m * std::abs(1.0 - r2) / paper_peak_m;
  if (!std::isfinite(r2) || !std::isfinite(c)) return kNaN;
  double best = kNaN;
  for (double k : {r2 + c, r2 - c})
    if (k > 0.0 && (std::isnan(best) || std::abs(std::log(k)) < std::abs(std::log(best)))) best = k;
  return best;
}

double ReconstructionGap::implied_first_mode_hz() const {
  const double r = load_hz / first_mode_hz;
  const double a = paper_peak_m / (static_m * start_up());  // the paper's steady-state amplification
  if (!std::isfinite(r) || !std::isfinite(a) || !(a > 0.0)) return kNaN;
  if (r < 1.0) {
    if (a < 1.0) return kNaN;  // below resonance a single mode amplifies, never attenuates
    return load_hz / std::sqrt(1.0 - 1.0 / a);
  }
  return load_hz / std::sqrt(1.0 + 1.0 / a);
}

std::vector<ReconstructionGap> reconstruction_gaps(const ReportInput& in, const PaperTables& paper) {
  std::vector<ReconstructionGap> gaps;
  for (const auto& st : in.structures) {
    if (st.paper_role.empty()) continue;
    const Headline h = headline(st, paper);
    ReconstructionGap g;
    g.structure = st.title;
    g.role = st.paper_role;
    g.node = h.node;
    if (!h.rows.empty()) {
      g.paper_peak_m = h.rows.front().paper;
      g.peak_m = h.rows.front().ours;
    }
    try {
      // A model the collector did not read (outside the result folders) is not read here either.
      if (!st.model.loaded && !st.model.error.empty()) throw std::runtime_error(st.model.file + ": " + st.model.error);
      const Model model = load_model(st.model.file);
      const LoadResponse r = load_response(model);
      const int index = model.node_index(g.node);
      g.first_mode_hz = r.first_mode_hz;
      g.load_hz = r.load_hz;
      g.static_m = std::abs(static_displacement(model, r, index, model.control.observed_direction));
      g.harmonic_m = harmonic_amplitude(model, r, index, model.control.observed_direction);
    } catch (const std::exception& e) {
      g.error = e.what();
    }
    gaps.push_back(g);
  }
  return gaps;
}

HtmlTable reconstruction_gap_table(const std::vector<ReconstructionGap>& gaps, const std::string& id) {
  HtmlTable t;
  t.id = id;
  t.caption = "Where the uncontrolled displacements come from: our linear model against its load, and what the "
              "paper's peak implies";
  t.head.push_back({th("Structure", 1, 2), th("Node", 1, 2), th("Ours", 8), th("Paper", 1), th("Implied for the paper's structure", 2)});
  t.head.push_back({th("f1 (Hz)"), th("load (Hz)"), th("load / f1"), th("static (m)"), th("steady state (m)"),
                    th("amplification"), th("start-up"), th("peak (m)"), th("peak (m)"),
                    th("stiffness / ours, same mass"), th("f1 (Hz), same static stiffness")});
  for (const auto& g : gaps) {
    if (!g.error.empty()) {
      t.body.push_back({td(g.structure), td(std::to_string(g.node), "num"), td("not analysed: " + g.error, "warn")});
      continue;
    }
    t.body.push_back({td(g.structure), td(std::to_string(g.node), "num"), td(fixed(g.first_mode_hz, 3), "num ours"),
                      td(fixed(g.load_hz, 3), "num"), td(fixed(g.load_hz / g.first_mode_hz, 2), "num ours"),
                      td(fixed(g.static_m, 3), "num ours"), td(fixed(g.harmonic_m, 3), "num ours"),
                      td(fixed(g.amplification(), 2), "num ours"), td(fixed(g.start_up(), 2), "num ours"),
                      td(fixed(g.peak_m, 3), "num ours"), td(fixed(g.paper_peak_m, 2), "num paper"),
                      td(significant(g.same_mass_stiffness_ratio(), 3), "num"), td(fixed(g.implied_first_mode_hz(), 3), "num")});
  }
  t.notes.push_back("Ours, for the node the paper's table is about, in the observed direction: static = the displacement "
                    "under the load's amplitude applied statically (K q = P); steady state = the amplitude under the "
                    "harmonic load, |(K - w^2 M + i w C)^-1 P|; amplification = steady state / static; start-up = our "
                    "uncontrolled peak over the run / steady state (the transient of a load that starts at sin(40))."
                    " Implied, each under one assumption and one undamped dominant mode with our start-up: the "
                    "factor k on our stiffness that gives the paper's peak with our mass (its first mode moves to "
                    "sqrt(k) f1 and its amplification with it); or, with our static response (so another mass), "
                    "the first natural frequency that gives it, on our side of resonance (- when none does).");
  return t;
}

std::string gap_sentence(const ReconstructionGap& g) {
  if (!g.error.empty()) return g.structure + ": not analysed (" + g.error + ").";
  std::string s = g.structure + ", node " + std::to_string(g.node) + ": ours moves " + fixed(g.peak_ratio(), 2) +
                  " times as far as the paper's (" + fixed(g.peak_m, 2) + " m against " + fixed(g.paper_peak_m, 2) +
                  " m). Statically the load's amplitude moves it " + fixed(g.static_m, 3) + " m; the load at " +
                  fixed(g.load_hz / g.first_mode_hz, 2) + " of our first natural frequency (" +
                  fixed(g.first_mode_hz, 3) + " Hz) amplifies that " + fixed(g.amplification(), 2) +
                  " times in steady state and the start-up another " + fixed(g.start_up(), 2) + " times.";
  const double k = g.same_mass_stiffness_ratio(), f = g.implied_first_mode_hz();
  if (std::isfinite(k)) {
    const double fk = g.same_mass_first_mode_hz();
    s += " With our mass and start-up and one dominant mode, the paper's peak fits a structure " + significant(k, 3) +
         " times as stiff as ours, whose first mode is then at " + fixed(fk, 3) + " Hz (" +
         (fk > g.load_hz ? "above" : "below") + " the load's " + fixed(g.load_hz, 3) + " Hz)";
  } else {
    s += " No stiffness alone, with our mass, gives the paper's peak";
  }
  s += std::isfinite(f) ? "; with our static stiffness instead (so another mass), one whose first mode were at " +
                              fixed(f, 3) + " Hz."
                        : ".";
  return s;
}

std::string beams_sentence(const std::vector<ReconstructionGap>& gaps) {
  const ReconstructionGap *standard = nullptr, *clustered = nullptr;
  for (const auto& g : gaps) {
    if (g.role == kRoleStandardBeam) standard = &g;
    if (g.role == kRoleClusteredBeam) clustered = &g;
  }
  if (!standard || !clustered || !standard->error.empty() || !clustered->error.empty()) return "";
  const std::string nodes = clustered->node == standard->node
                                ? "node " + std::to_string(clustered->node)
                                : "nodes " + std::to_string(clustered->node) + " and " + std::to_string(standard->node);
  return "Clustered against standard beam (" + nodes + "): statically ours moves " + fixed(clustered->static_m / standard->static_m, 2) +
         " times as far, in steady state " + fixed(clustered->harmonic_m / standard->harmonic_m, 2) + " times, at its peak " +
         fixed(clustered->peak_m / standard->peak_m, 2) + " times (first natural frequencies " +
         fixed(clustered->first_mode_hz, 3) + " and " + fixed(standard->first_mode_hz, 3) + " Hz); the paper's peaks give " +
         fixed(clustered->paper_peak_m / standard->paper_peak_m, 2) + ".";
}

}  // namespace tensegrity::reports
