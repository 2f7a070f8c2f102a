#include "reports/charts.hpp"

#include <algorithm>

#include "reports/case_labels.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>

namespace tensegrity::reports {

double round_display(double v) {
  if (!std::isfinite(v) || v == 0.0) return v;
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return std::strtod(buf, nullptr);
}

namespace {
nlohmann::json values_json(const std::vector<double>& v) {
  nlohmann::json a = nlohmann::json::array();
  for (double x : v) {
    if (std::isfinite(x)) a.push_back(round_display(x));
    else a.push_back(nullptr);  // uPlot draws null as a gap
  }
  return a;
}
}  // namespace

nlohmann::json ChartSpec::to_json() const {
  nlohmann::json j;
  j["id"] = id;
  j["title"] = title;
  j["x_label"] = x_label;
  j["y_label"] = y_label;
  j["sync"] = sync;
  j["x_integer"] = x_integer;
  j["x"] = values_json(x);
  j["series"] = nlohmann::json::array();
  for (const auto& s : series) {
    j["series"].push_back({{"label", s.label}, {"style", s.style}, {"color", s.color}, {"group", s.group},
                           {"values", values_json(s.values)}});
  }
  return j;
}

ChartSpec displacement_chart(const std::string& id, int node,
                             const std::vector<const CaseResult*>& cases,
                             const std::vector<std::string>& labels, const std::string& sync) {
  ChartSpec c;
  c.id = id;
  c.title = "Node " + std::to_string(node);
  c.x_label = "time t (s)";
  c.y_label = "displacement (m)";
  c.sync = sync;
  for (size_t k = 0; k < cases.size(); ++k) {
    const CaseResult* r = cases[k];
    if (!r->history) continue;
    const std::vector<double> t = r->times(), u = r->node_displacement(node);
    if (u.empty()) continue;
    if (c.x.empty()) c.x = t;
    Series s;
    s.label = labels[k];
    s.style = r->controlled() ? "line" : "dashed";
    // Cases share the time grid of the first one; a run of another length
    // is cut or padded with gaps rather than drawn against the wrong times.
    s.values.assign(c.x.size(), kNaN);
    for (size_t i = 0; i < c.x.size() && i < u.size(); ++i) s.values[i] = u[i];
    c.series.push_back(std::move(s));
  }
  return c;
}

ChartSpec actuator_force_chart(const std::string& id, const CaseResult& r, const std::string& sync) {
  ChartSpec c;
  c.id = id;
  c.title = "Actuator forces: " + case_title(r);
  c.x_label = "time t (s)";
  c.y_label = "actuator force (N)";
  c.sync = sync;
  if (!r.history) return c;
  c.x = r.times();
  for (const ActuatorRecord& a : r.result.actuators) {
    if (!a.force()) continue;  // rest-length inputs (m) have their own scale
    c.series.push_back({"actuator at node " + a.label.substr(1), r.input(a.label), "line", ""});
  }
  if (std::isfinite(r.saturation_N()) && !c.x.empty()) {
    c.series.push_back({"+saturation", std::vector<double>(c.x.size(), r.saturation_N()), "dashed", "#b00"});
    c.series.push_back({"-saturation", std::vector<double>(c.x.size(), -r.saturation_N()), "dashed", "#b00"});
  }
  return c;
}

std::vector<std::vector<const OptimizeResult*>> seed_groups(const std::vector<OptimizeResult>& runs) {
  auto key = [](const OptimizeResult& o) {
    SearchSettings k = o.settings;
    k.seed.reset();
    k.threads = 1;
    k.plant_setup_s = 0.0;
    k.store_placements_before.reset();
    return k;
  };
  std::vector<std::vector<const OptimizeResult*>> groups;
  for (const auto& o : runs) {
    bool placed = false;
    for (auto& g : groups) {
      const OptimizeResult& f = *g.front();
      if (f.method() == o.method() && f.actuator_count == o.actuator_count && f.objective == o.objective &&
          f.candidates == o.candidates && key(f) == key(o)) {
        g.push_back(&o);
        placed = true;
        break;
      }
    }
    if (!placed) groups.push_back({&o});
  }
  return groups;
}

namespace {

// The best objective a search had found by `step`: its last history point at
// or before it (NaN before the first).
double best_by_step(const OptimizeResult& o, double step) {
  double v = kNaN;
  for (const auto& p : o.history) {
    if (static_cast<double>(p.step) > step) break;
    v = p.best_objective;
  }
  return v;
}

double median_of(std::vector<double> v) {
  v.erase(std::remove_if(v.begin(), v.end(), [](double x) { return !std::isfinite(x); }), v.end());
  if (v.empty()) return kNaN;
  std::sort(v.begin(), v.end());
  const size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

}  // namespace

ChartSpec convergence_chart(const std::string& id, const std::vector<const OptimizeResult*>& seeds,
                            double exhaustive_optimum) {
  ChartSpec c;
  c.id = id;
  const OptimizeResult& first = *seeds.front();
  c.title = search_title(first);
  if (seeds.size() > 1) {
    const size_t cut = c.title.rfind(", seed ");
    if (cut != std::string::npos) c.title.erase(cut);
    c.title += ", " + std::to_string(seeds.size()) + " seeds";
  }
  c.x_label = first.afsa() ? "generation" : "step";
  c.y_label = "best objective, eq. 40 (m)";
  c.x_integer = true;
  std::vector<double> steps;
  for (const OptimizeResult* o : seeds)
    for (const auto& p : o->history) steps.push_back(static_cast<double>(p.step));
  std::sort(steps.begin(), steps.end());
  steps.erase(std::unique(steps.begin(), steps.end()), steps.end());
  c.x = steps;
  if (seeds.size() == 1) {
    Series best{"best so far", {}, "step", ""};
    for (double x : steps) best.values.push_back(best_by_step(first, x));
    c.series.push_back(std::move(best));
  } else {
    Series med{"median over seeds", {}, "step", ""}, lo{"lowest seed", {}, "dashed", ""},
        hi{"highest seed", {}, "dashed", ""};
    for (double x : steps) {
      std::vector<double> v;
      for (const OptimizeResult* o : seeds) v.push_back(best_by_step(*o, x));
      med.values.push_back(median_of(v));
      double mn = kNaN, mx = kNaN;
      for (double y : v)
        if (std::isfinite(y)) {
          mn = std::isnan(mn) ? y : std::min(mn, y);
          mx = std::isnan(mx) ? y : std::max(mx, y);
        }
      lo.values.push_back(mn);
      hi.values.push_back(mx);
    }
    c.series.push_back(std::move(med));
    c.series.push_back(std::move(lo));
    c.series.push_back(std::move(hi));
  }
  if (std::isfinite(exhaustive_optimum) && !c.x.empty())
    c.series.push_back({"exhaustive optimum", std::vector<double>(c.x.size(), exhaustive_optimum), "dashed", "#b00"});
  return c;
}

}  // namespace tensegrity::reports
