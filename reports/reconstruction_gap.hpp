// What in our reconstruction makes its displacements differ from the
// paper's, from data: for the node each paper table is about, the linear
// model's static displacement under the load's amplitude (static stiffness),
// its steady-state amplitude under the harmonic load (dynamic amplification,
// from where the load sits against the first natural frequency), and the
// start-up transient on top (our peak over the steady amplitude); then what
// the paper's peak implies for its own structure under each of two single-
// cause assumptions.
#pragma once

#include "reports/html_table.hpp"
#include "reports/paper_tables.hpp"
#include "reports/report_input.hpp"

#include <cmath>
#include <string>
#include <vector>

namespace tensegrity::reports {

struct ReconstructionGap {
  std::string structure, role;
  int node = 0;
  double first_mode_hz = kNaN, load_hz = kNaN;
  double static_m = kNaN;     // |static displacement| under the load amplitude
  double harmonic_m = kNaN;   // steady-state amplitude under the harmonic load
  double peak_m = kNaN;       // our uncontrolled max |u| over the run
  double paper_peak_m = kNaN;
  std::string error;          // why the model could not be analysed (empty: it was)

  double amplification() const { return harmonic_m / static_m; }  // steady state over static
  double start_up() const { return peak_m / harmonic_m; }          // peak over steady state
  double peak_ratio() const { return peak_m / paper_peak_m; }     // ours / paper
  // If the paper's structure had our mass, our start-up and one dominant
  // mode (amplification 1 / |1 - r^2|): the factor k on our stiffness that
  // gives the paper's peak. Its first mode is then sqrt(k) f1 and its peak
  // ours x |1 - r^2| / |k - r^2| (static / k times the amplification at
  // r^2 / k), so k = r^2 +- ours x |1 - r^2| / paper: the positive root
  // nearest 1 (the smaller change), NaN when neither is positive.
  double same_mass_stiffness_ratio() const;
  double same_mass_first_mode_hz() const { return std::sqrt(same_mass_stiffness_ratio()) * first_mode_hz; }
  // If its static response were ours (and its start-up too): the first
  // natural frequency that gives the paper's peak, for one undamped mode
  // (amplification 1 / |1 - r^2|, r = load / f1) on our side of resonance;
  // NaN when no such frequency exists.
  double implied_first_mode_hz() const;
};

// One per structure with a paper role (beams: Table 4's node; tower: the top
// node of Table 8), in the report's order.
std::vector<ReconstructionGap> reconstruction_gaps(const ReportInput& in, const PaperTables& paper);

HtmlTable reconstruction_gap_table(const std::vector<ReconstructionGap>& gaps, const std::string& id);

// A sentence per structure: how far ours moves against the paper and how
// that splits into static, steady-state and start-up factors.
std::string gap_sentence(const ReconstructionGap& g);
// The two beams against each other: our clustered / standard static and peak
// ratios beside the paper's (empty without both).
std::string beams_sentence(const std::vector<ReconstructionGap>& gaps);

}  // namespace tensegrity::reports
