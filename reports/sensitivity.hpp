// How the headline control rate depends on the choices the paper leaves open
// (the prediction horizon, the damping ratio, the input timing, a saturation
// limit), from a study's sensitivity runs of the paper's FMPC case (one
// parameter changed at a time; `tensegrity paper` writes them under
// <structure>/sensitivity/<parameter>/<value>/).
#pragma once

#include "reports/charts.hpp"
#include "reports/html_table.hpp"
#include "reports/paper_tables.hpp"
#include "reports/report_input.hpp"

#include <string>
#include <vector>

namespace tensegrity::reports {

// One run: the parameter's value as the record gives it (Np, the damping
// ratio from the folder, 0/1 for hold/next-sample, the limit in N) and the
// peak control rate (%) of the structure's headline node.
struct SensitivityPoint {
  double value = 0.0;
  std::string label;  // "Np = 20", "2 %", "hold", "45.2 kN (0.5 of the peak)"
  double rate_pct = 0.0;
};

// The points of one parameter, in increasing value.
std::vector<SensitivityPoint> sensitivity_points(const StructureReport& s, const std::string& parameter, int node);

// Whether any structure has sensitivity runs.
bool has_sensitivity(const ReportInput& in);

// Rate against a numeric parameter (prediction_horizon or damping_ratio), one
// series per structure that has its runs.
ChartSpec sensitivity_chart(const std::string& id, const ReportInput& in, const PaperTables& paper,
                            const std::string& parameter);

// Per structure: the input timings and the saturation limits beside the
// study's own setting.
HtmlTable sensitivity_table(const ReportInput& in, const PaperTables& paper, const std::string& id);

// One sentence per structure, computed from its runs: the range over the
// horizon and the damping ratio, the timing and the limits.
std::vector<std::string> sensitivity_sentences(const ReportInput& in, const PaperTables& paper);

}  // namespace tensegrity::reports
