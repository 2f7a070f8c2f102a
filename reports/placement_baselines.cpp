#include "reports/placement_baselines.hpp"

#include "reports/html.hpp"
#include "reports/paper_comparison.hpp"
#include "reports/paper_tables.hpp"

#include <cmath>

namespace tensegrity::reports {
namespace {

std::string method_title(const MethodRun& m) {
  switch (m.method) {
    case SearchMethod::Afsa: return "AFSA";
    case SearchMethod::Exhaustive: return "exhaustive enumeration";
    case SearchMethod::Random: return "random placements";
    case SearchMethod::Greedy: return "greedy";
    case SearchMethod::GreedySwap: return "greedy-swap";
    case SearchMethod::Auto: return "auto";
  }
  return search_method_name(m.method);
}

std::string count_text(std::uint64_t n) {  // 10626 -> "10,626"
  std::string digits = std::to_string(n), out;
  for (size_t i = 0; i < digits.size(); ++i) {
    if (i > 0 && (digits.size() - i) % 3 == 0) out += ',';
    out += digits[i];
  }
  return out;
}

std::string share_text(long evaluations, std::uint64_t space) {
  if (space == 0) return "-";
  return significant(100.0 * static_cast<double>(evaluations) / static_cast<double>(space), 3) + " %";
}

const MethodRun* exhaustive_of(const OptimizeResult& o) {
  for (const auto& m : o.comparison)
    if (m.method == SearchMethod::Exhaustive) return &m;
  return nullptr;
}

// The search itself: the first entry (record_comparison puts it there).
const MethodRun* search_of(const OptimizeResult& o) { return o.comparison.empty() ? nullptr : &o.comparison.front(); }

std::string objective_m(double v) { return significant(v, 4) + " m"; }

// "2.5 % above AFSA's", "AFSA's value", "1.2 % below AFSA's"
std::string against(double value, double reference, const std::string& whose) {
  if (!std::isfinite(value)) return "no finite objective";
  if (!std::isfinite(reference)) return objective_m(value);
  if (reaches(value, reference) && reaches(reference, value)) return objective_m(value) + ", " + whose + " value";
  const double rel = 100.0 * (value - reference) / std::abs(reference);
  return objective_m(value) + ", " + significant(std::abs(rel), 2) + " % " + (rel > 0 ? "above " : "below ") + whose;
}

}  // namespace

bool has_baselines(const OptimizeResult& o) { return o.comparison.size() >= 2; }

std::string baselines_sentence(const OptimizeResult& o) {
  const MethodRun* self = search_of(o);
  if (!self || !has_baselines(o)) return "";
  const std::uint64_t space = o.search_space;
  const int n = static_cast<int>(o.candidates.size());
  const MethodRun* exhaustive = exhaustive_of(o);
  const double optimum = exhaustive ? exhaustive->best_objective : kNaN;
  std::string s = "The search space holds C(" + std::to_string(n) + ", " + std::to_string(o.actuator_count) +
                  ") = " + count_text(space) + " placements of " + std::to_string(o.actuator_count) +
                  " actuators. " + method_title(*self);
  if (self->method == SearchMethod::Afsa && o.fish() > 0)
    s += " (" + std::to_string(o.fish()) + " fish x " + std::to_string(o.generations()) + " generations)";
  s += " evaluated " + count_text(static_cast<std::uint64_t>(self->evaluations)) + " of them (" +
       share_text(self->evaluations, space) + ")";
  if (std::isfinite(optimum))
    s += reaches(self->best_objective, optimum)
             ? " and found the certified optimum, " + objective_m(optimum) + " (every placement enumerated)."
             : " and stopped at " + objective_m(self->best_objective) + ", " +
                   significant(100.0 * (self->best_objective - optimum) / std::abs(optimum), 2) +
                   " % above the certified optimum of " + objective_m(optimum) + " (every placement enumerated).";
  else
    s += " and found " + objective_m(self->best_objective) + "; the space was not enumerated, so no optimum is "
         "certified.";
  std::string others;
  for (const auto& m : o.comparison) {
    if (&m == self || m.method == SearchMethod::Exhaustive) continue;
    std::string part = method_title(m) + " with " + count_text(static_cast<std::uint64_t>(m.evaluations)) +
                       " evaluations found " + against(m.best_objective, self->best_objective, method_title(*self) + "'s");
    if (std::isfinite(optimum) && reaches(m.best_objective, optimum)) part += " (the optimum)";
    append_item(others, "; ", part);
  }
  if (!others.empty()) s += " Given the same budget, " + others + ".";
  return s;
}

HtmlTable baselines_table(const OptimizeResult& o, const std::string& id) {
  HtmlTable t;
  t.id = id;
  t.caption = "Search space and baselines: " + std::to_string(o.actuator_count) + " actuators among " +
              std::to_string(o.candidates.size()) + " candidates (" + count_text(o.search_space) + " placements)";
  const MethodRun* exhaustive = exhaustive_of(o);
  const double optimum = exhaustive ? exhaustive->best_objective : kNaN;
  t.head.push_back({th("Method"), th("Evaluations"), th("Share of the space"), th("Best placement"),
                    th("Objective eq. 40 (m)"), th("Above the optimum (%)"), th("Stopped by")});
  for (const auto& m : o.comparison) {
    const double gap = std::isfinite(optimum) && optimum != 0.0 ? 100.0 * (m.best_objective - optimum) / optimum : kNaN;
    t.body.push_back({th(method_title(m)), td(count_text(static_cast<std::uint64_t>(m.evaluations)), "num"),
                      td(share_text(m.evaluations, o.search_space), "num"), td(format_actuators(m.best)),
                      td(significant(m.best_objective, 4), "num"),
                      td(std::isfinite(gap) ? significant(std::max(0.0, gap), 3) : "-", "num"), td(m.stop_reason)});
  }
  t.notes.push_back("Evaluations: distinct placements each method asked for (one closed-loop run each); the baselines "
                    "were given the search's own count.");
  if (!exhaustive) t.notes.push_back("No enumeration of this space was run, so no optimum is certified.");
  return t;
}

}  // namespace tensegrity::reports
