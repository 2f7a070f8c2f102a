#include "reports/sensitivity.hpp"

#include "reports/headline.hpp"
#include "reports/html.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>

namespace tensegrity::reports {
namespace {

const char* kRoles[] = {kRoleStandardBeam, kRoleClusteredBeam, kRoleTower};

double node_rate(const CaseResult& c, int node) {
  const auto it = c.result.nodes.find(node);
  if (it == c.result.nodes.end() || !it->second.control_rate) return kNaN;
  return 100.0 * *it->second.control_rate;
}

double largest_limit(const SimulationResult& r) {
  double limit = kNaN;
  for (const auto& a : r.actuators)
    if (a.limit && std::isfinite(*a.limit)) limit = std::isnan(limit) ? *a.limit : std::max(limit, *a.limit);
  return limit;
}

double largest_peak(const SimulationResult& r) {
  double peak = 0.0;
  for (const auto& a : r.actuators) peak = std::max(peak, a.peak);
  return peak;
}

// The run of the study's own settings: the horizon run at the Np the study's
// FMPC cases use (every other parameter as the study has it).
const CaseResult* study_setting(const StructureReport& s) {
  for (const auto& c : s.cases)
    if (c.controlled() && c.result.fmpc)
      for (const auto& r : s.sensitivity)
        if (r.parameter == "prediction_horizon" && r.run.result.fmpc &&
            r.run.result.fmpc->prediction_horizon == c.result.fmpc->prediction_horizon)
          return &r.run;
  return nullptr;
}

std::string rate_text(double pct) { return significant(pct, 3) + " %"; }

std::string capitalised(std::string text) {
  if (!text.empty() && text[0] >= 'a' && text[0] <= 'z') text[0] = static_cast<char>(text[0] - 'a' + 'A');
  return text;
}

}  // namespace

std::vector<SensitivityPoint> sensitivity_points(const StructureReport& s, const std::string& parameter, int node) {
  std::vector<SensitivityPoint> out;
  double peak = kNaN;  // the unsaturated run's largest actuator force
  if (parameter == "saturation")
    if (const CaseResult* base = study_setting(s)) peak = largest_peak(base->result);
  for (const auto& r : s.sensitivity) {
    if (r.parameter != parameter) continue;
    const SimulationResult& res = r.run.result;
    SensitivityPoint p;
    p.rate_pct = node_rate(r.run, node);
    if (parameter == "prediction_horizon" && res.fmpc) {
      p.value = res.fmpc->prediction_horizon;
      p.label = "Np = " + std::to_string(res.fmpc->prediction_horizon);
    } else if (parameter == "input_timing" && res.fmpc) {
      p.value = res.fmpc->timing == InputTiming::Hold ? 0.0 : 1.0;
      p.label = input_timing_name(res.fmpc->timing);
    } else if (parameter == "saturation") {
      p.value = largest_limit(res);
      p.label = significant(p.value / 1000.0, 3) + " kN" +
                (std::isfinite(peak) && peak > 0 ? " (" + significant(p.value / peak, 2) + " of the peak)" : "");
    } else if (parameter == "damping_ratio") {
      // The ratio the run was made with is its folder's name (the record
      // holds the Rayleigh coefficients it gave).
      p.value = std::strtod(std::filesystem::path(r.run.dir).filename().c_str(), nullptr);
      p.label = significant(100.0 * p.value, 2) + " %";
    } else {
      continue;
    }
    out.push_back(p);
  }
  std::sort(out.begin(), out.end(), [](const auto& a, const auto& b) { return a.value < b.value; });
  return out;
}

bool has_sensitivity(const ReportInput& in) {
  for (const auto& s : in.structures)
    if (!s.sensitivity.empty()) return true;
  return false;
}

ChartSpec sensitivity_chart(const std::string& id, const ReportInput& in, const PaperTables& paper,
                            const std::string& parameter) {
  ChartSpec c;
  c.id = id;
  const bool horizon = parameter == "prediction_horizon";
  c.title = horizon ? "Headline control rate against the prediction horizon"
                    : "Headline control rate against the damping ratio";
  c.x_label = horizon ? "prediction horizon Np (steps)" : "damping ratio at the reference modes (%)";
  c.y_label = "peak control rate (%)";
  c.x_integer = horizon;
  std::map<double, size_t> column;
  std::vector<std::pair<std::string, std::vector<SensitivityPoint>>> lines;
  for (const char* role : kRoles) {
    const StructureReport* s = in.by_role(role);
    if (!s || s->sensitivity.empty()) continue;
    auto points = sensitivity_points(*s, parameter, headline_node(*s, paper));
    if (points.empty()) continue;
    for (const auto& p : points) column.emplace(horizon ? p.value : 100.0 * p.value, 0);
    lines.push_back({s->title + ", node " + std::to_string(headline_node(*s, paper)), std::move(points)});
  }
  size_t k = 0;
  for (auto& [x, i] : column) {
    i = k++;
    c.x.push_back(x);
  }
  for (const auto& [label, points] : lines) {
    Series s;
    s.label = label;
    s.values.assign(c.x.size(), kNaN);
    for (const auto& p : points) s.values[column[horizon ? p.value : 100.0 * p.value]] = p.rate_pct;
    c.series.push_back(std::move(s));
  }
  return c;
}

HtmlTable sensitivity_table(const ReportInput& in, const PaperTables& paper, const std::string& id) {
  HtmlTable t;
  t.id = id;
  t.caption = "Headline control rate (%) under the other input timing and under saturation limits";
  t.head.push_back({th("Structure (node)"), th("The study's settings"), th("Input timing"), th("Saturation limit")});
  for (const char* role : kRoles) {
    const StructureReport* s = in.by_role(role);
    if (!s || s->sensitivity.empty()) continue;
    const int node = headline_node(*s, paper);
    const CaseResult* base = study_setting(*s);
    std::string timing, limits;
    for (const auto& p : sensitivity_points(*s, "input_timing", node)) append_item(timing, "; ", p.label + ": " + rate_text(p.rate_pct));
    for (const auto& p : sensitivity_points(*s, "saturation", node)) append_item(limits, "; ", p.label + ": " + rate_text(p.rate_pct));
    t.body.push_back({th(s->title + " (" + std::to_string(node) + ")"),
                      td(base ? rate_text(node_rate(*base, node)) : "-", "num"), td(timing.empty() ? "-" : timing),
                      td(limits.empty() ? "-" : limits)});
  }
  t.notes.push_back("One setting changed at a time from the study's (the paper's FMPC actuators, the model's prestress, "
                    "the linear model); a limit is a fraction of the unsaturated run's largest actuator force, the "
                    "inputs clipped to it.");
  return t;
}

std::vector<std::string> sensitivity_sentences(const ReportInput& in, const PaperTables& paper) {
  std::vector<std::string> out;
  for (const char* role : kRoles) {
    const StructureReport* s = in.by_role(role);
    if (!s || s->sensitivity.empty()) continue;
    const int node = headline_node(*s, paper);
    std::string line = capitalised(s->title) + " (node " + std::to_string(node) + "):";
    const CaseResult* base = study_setting(*s);
    const auto horizon = sensitivity_points(*s, "prediction_horizon", node);
    if (horizon.size() >= 2) {
      const auto [lo, hi] = std::minmax_element(horizon.begin(), horizon.end(),
                                                [](const auto& a, const auto& b) { return a.rate_pct < b.rate_pct; });
      line += " the rate runs from " + rate_text(lo->rate_pct) + " (" + lo->label + ") to " + rate_text(hi->rate_pct) +
              " (" + hi->label + ")";
      if (base && base->result.fmpc)
        line += "; the study's Np = " + std::to_string(base->result.fmpc->prediction_horizon) + " gives " +
                rate_text(node_rate(*base, node));
      line += ".";
    }
    const auto damping = sensitivity_points(*s, "damping_ratio", node);
    if (damping.size() >= 2)
      line += " From " + damping.front().label + " to " + damping.back().label + " damping it moves from " +
              rate_text(damping.front().rate_pct) + " to " + rate_text(damping.back().rate_pct) + ".";
    const auto timing = sensitivity_points(*s, "input_timing", node);
    if (timing.size() == 2)
      line += " Held inputs give " + rate_text(timing[0].rate_pct) + ", next-sample inputs " +
              rate_text(timing[1].rate_pct) + ".";
    const auto limits = sensitivity_points(*s, "saturation", node);
    if (!limits.empty())
      line += " Clipped at " + limits.front().label + " the rate is " + rate_text(limits.front().rate_pct) + ".";
    out.push_back(line);
  }
  return out;
}

}  // namespace tensegrity::reports
