// Chart specifications: plain JSON the report's script (assets/report/
// report.js) turns into uPlot charts. One spec per chart, all axes labelled
// with units; charts of one `sync` group share the cursor.
#pragma once

#include "reports/report_input.hpp"

#include <nlohmann/json.hpp>

#include <string>
#include <vector>

namespace tensegrity::reports {

struct Series {
  std::string label;
  std::vector<double> values;   // NaN: a gap
  std::string style = "line";   // "line", "dashed", "step", "points", "scatter" (points only)
  std::string color;            // empty: the script's palette
  // Series of one chart with the same non-empty group share one palette
  // colour (e.g. ours and the paper's value of one node, told apart by style).
  std::string group;
};

struct ChartSpec {
  std::string id;               // unique in the report, safe for HTML ids
  std::string title;
  std::string x_label, y_label; // with units, e.g. "time t (s)"
  std::string sync;             // cursor sync group (empty: none)
  std::vector<double> x;
  std::vector<Series> series;
  bool x_integer = false;       // ticks at integers (generations, counts)
  nlohmann::json to_json() const;  // values rounded to 6 significant digits (display only)
};

// Displacement history of `node` (observed direction) in every listed case.
ChartSpec displacement_chart(const std::string& id, int node,
                             const std::vector<const CaseResult*>& cases,
                             const std::vector<std::string>& labels, const std::string& sync);

// Actuator forces of one FMPC case, with the saturation limit (if any) drawn
// at +/- the limit. Empty series when the case has no history.
ChartSpec actuator_force_chart(const std::string& id, const CaseResult& c, const std::string& sync);

// The searches of one structure that differ only by their seed (same
// method, count, objective and settings), grouped in first-seen order.
std::vector<std::vector<const OptimizeResult*>> seed_groups(const std::vector<OptimizeResult>& runs);

// Best objective found by generation (the shape of the paper's Figure 7): one
// search's best so far, or over several seeds the median with the lowest and
// highest beside it; the exhaustive optimum as a flat line when known.
ChartSpec convergence_chart(const std::string& id, const std::vector<const OptimizeResult*>& seeds,
                            double exhaustive_optimum);

double round_display(double v);  // 6 significant digits

}  // namespace tensegrity::reports
