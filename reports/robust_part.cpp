#include "reports/robust_part.hpp"

#include "reports/html.hpp"
#include "reports/html_table.hpp"
#include "reports/paper_tables.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace tensegrity::reports {

namespace {

std::string box_num(double v, const char* format = "%.4g") {
  if (!std::isfinite(v)) return v > 0 ? "diverged" : "-";
  char buf[64];
  std::snprintf(buf, sizeof buf, format, v);
  return buf;
}

std::string box_percent(double v) { return std::isfinite(v) ? box_num(100.0 * v, "%.2f") + " %" : "-"; }

double box_quantile(const ObjectiveDistribution& d, double p) {
  for (const auto& [level, value] : d.quantiles)
    if (std::abs(level - p) < 1e-12) return value;
  return std::nan("");
}

// A "nice" step for about `ticks` ticks over span.
double box_tick_step(double span, int ticks) {
  const double raw = span / ticks, mag = std::pow(10.0, std::floor(std::log10(raw)));
  for (double f : {1.0, 2.0, 2.5, 5.0, 10.0})
    if (f * mag >= raw) return f * mag;
  return 10.0 * mag;
}

std::string box_attr(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.2f", v);
  return buf;
}

}  // namespace

std::string box_plot_svg(const std::vector<BoxRow>& rows, const std::string& x_label) {
  double lo = INFINITY, hi = -INFINITY;
  for (const auto& r : rows)
    for (double v : r.values)
      if (std::isfinite(v)) lo = std::min(lo, v), hi = std::max(hi, v);
  if (!std::isfinite(lo)) return "";
  if (hi <= lo) hi = lo + std::max(1e-12, std::abs(lo) * 1e-3);
  const double pad = 0.04 * (hi - lo);
  lo -= pad, hi += pad;
  const double left = 230.0, right = 24.0, top = 12.0, row_h = 46.0, width = 760.0;
  const double plot_w = width - left - right, height = top + row_h * static_cast<double>(rows.size()) + 48.0;
  const auto x = [&](double v) { return left + (v - lo) / (hi - lo) * plot_w; };
  std::string s = "<svg class=\"box-plot\" xmlns=\"http://www.w3.org/2000/svg\" role=\"img\" viewBox=\"0 0 " +
                  box_attr(width) + " " + box_attr(height) + "\" width=\"" + box_attr(width) + "\" height=\"" + box_attr(height) +
                  "\" font-family=\"sans-serif\" font-size=\"12\">";
  const double bottom = top + row_h * static_cast<double>(rows.size());
  const double step = box_tick_step(hi - lo, 6);
  for (double t = std::ceil(lo / step) * step; t <= hi; t += step) {
    s += "<line x1=\"" + box_attr(x(t)) + "\" x2=\"" + box_attr(x(t)) + "\" y1=\"" + box_attr(top) + "\" y2=\"" + box_attr(bottom) +
         "\" stroke=\"#ddd\"/>";
    s += "<text x=\"" + box_attr(x(t)) + "\" y=\"" + box_attr(bottom + 16) + "\" text-anchor=\"middle\">" +
         escape_html(box_num(t, "%.4g")) + "</text>";
  }
  s += "<text x=\"" + box_attr(left + plot_w / 2) + "\" y=\"" + box_attr(bottom + 36) + "\" text-anchor=\"middle\">" +
       escape_html(x_label) + "</text>";
  for (size_t k = 0; k < rows.size(); ++k) {
    const BoxRow& r = rows[k];
    const ObjectiveDistribution& d = r.distribution;
    const double yc = top + row_h * (static_cast<double>(k) + 0.5), half = 11.0;
    std::string label = r.label;
    if (d.diverged > 0) label += " (" + std::to_string(d.diverged) + " diverged)";
    s += "<text x=\"" + box_attr(left - 8) + "\" y=\"" + box_attr(yc + 4) + "\" text-anchor=\"end\">" + escape_html(label) +
         "</text>";
    // Every value as a dot, spread over the row by its rank (deterministic).
    for (size_t i = 0; i < r.values.size(); ++i) {
      if (!std::isfinite(r.values[i])) continue;
      const double dy = (static_cast<double>(i % 7) - 3.0) * 2.6;
      s += "<circle cx=\"" + box_attr(x(r.values[i])) + "\" cy=\"" + box_attr(yc + dy) +
           "\" r=\"1.8\" fill=\"#4477aa\" fill-opacity=\"0.35\"/>";
    }
    const double q05 = box_quantile(d, 0.05), q25 = box_quantile(d, 0.25), q50 = box_quantile(d, 0.5), q75 = box_quantile(d, 0.75),
                 q95 = box_quantile(d, 0.95);
    if (!(std::isfinite(q05) && std::isfinite(q25) && std::isfinite(q50) && std::isfinite(q75) && std::isfinite(q95)))
      continue;  // a box reaching into diverged runs: the dots and the label say it
    s += "<line x1=\"" + box_attr(x(q05)) + "\" x2=\"" + box_attr(x(q95)) + "\" y1=\"" + box_attr(yc) + "\" y2=\"" + box_attr(yc) +
         "\" stroke=\"#333\"/>";
    for (double w : {q05, q95})
      s += "<line x1=\"" + box_attr(x(w)) + "\" x2=\"" + box_attr(x(w)) + "\" y1=\"" + box_attr(yc - half / 2) + "\" y2=\"" +
           box_attr(yc + half / 2) + "\" stroke=\"#333\"/>";
    s += "<rect x=\"" + box_attr(x(q25)) + "\" y=\"" + box_attr(yc - half) + "\" width=\"" + box_attr(std::max(1.0, x(q75) - x(q25))) +
         "\" height=\"" + box_attr(2 * half) + "\" fill=\"#ccddee\" fill-opacity=\"0.6\" stroke=\"#333\"/>";
    s += "<line x1=\"" + box_attr(x(q50)) + "\" x2=\"" + box_attr(x(q50)) + "\" y1=\"" + box_attr(yc - half) + "\" y2=\"" +
         box_attr(yc + half) + "\" stroke=\"#000\" stroke-width=\"2\"/>";
    if (std::isfinite(d.mean))
      s += "<path d=\"M" + box_attr(x(d.mean)) + " " + box_attr(yc - 5) + " l5 5 l-5 5 l-5 -5 z\" fill=\"#cc3311\"/>";
  }
  return s + "</svg>";
}

std::string robust_finding(const RobustRecord& r) {
  const std::string c = r.criterion;
  const int n = static_cast<int>(r.test.scenarios.size());
  std::string s;
  if (r.robust_set.actuators == r.nominal_set.actuators) {
    s = "The robust search chose the nominal optimum itself (" + format_actuators(r.robust_set.actuators) +
        "): under this scatter the placement that is best on the exact model is also the best by " + c + ".";
  } else if (r.nominal_loss_under_robust > 0.0) {
    s = "On " + std::to_string(n) + " fresh test scenarios the robust set (" + format_actuators(r.robust_set.actuators) +
        ") has a " + c + " of eq. 40 " + box_percent(r.nominal_loss_under_robust_relative) +
        " below what the nominal optimum (" + format_actuators(r.nominal_set.actuators) +
        ") gives, and gives up " + box_percent(r.robust_loss_under_nominal_relative) + " of eq. 40 on the exact model.";
  } else {
    s = "On " + std::to_string(n) + " fresh test scenarios the robust set (" + format_actuators(r.robust_set.actuators) +
        ") does not beat the nominal optimum (" + format_actuators(r.nominal_set.actuators) + ") by " + c +
        " (the nominal set is " + box_percent(-r.nominal_loss_under_robust_relative) +
        " better there): what the search saw on its training scenarios did not carry over.";
  }
  if (r.model_set && std::isfinite(r.model_set->criterion) && std::isfinite(r.robust_set.criterion) &&
      r.robust_set.criterion > 0.0) {
    const double rel = (r.model_set->criterion - r.robust_set.criterion) / r.robust_set.criterion;
    s += " The model's own actuators (" + format_actuators(r.model_set->actuators) + ") have a " + c + " of " +
         box_num(r.model_set->criterion) + ", " + box_percent(std::abs(rel)) + (rel >= 0.0 ? " above" : " below") +
         " the robust set's.";
  }
  return s;
}

std::string robust_table_html(const RobustRecord& r, const std::string& id) {
  HtmlTable t;
  t.id = id;
  t.caption = "Each set on the " + std::to_string(r.test.scenarios.size()) + " test scenarios (" +
              std::to_string(r.test.valid_count()) + " valid), eq. 40 in m; the criterion is " + r.criterion + ".";
  t.head.push_back({th("Set"), th("Actuators"), th("Eq. 40, exact model"), th("Criterion " + r.criterion),
                    th("Mean"), th("Median"), th("95 %"), th("Worst")});
  const auto row = [&](const std::string& name, const RatedPlacement& p) {
    t.body.push_back({td(name), td(format_actuators(p.actuators)), td(box_num(p.nominal, "%.4g"), "num"),
                      td(box_num(p.criterion, "%.4g"), "num"), td(box_num(p.distribution.mean, "%.4g"), "num"),
                      td(box_num(box_quantile(p.distribution, 0.5), "%.4g"), "num"),
                      td(box_num(box_quantile(p.distribution, 0.95), "%.4g"), "num"),
                      td(box_num(p.distribution.worst, "%.4g"), "num")});
  };
  if (r.model_set) row("the model's own", *r.model_set);
  row("nominal optimum", r.nominal_set);
  row("robust optimum", r.robust_set);
  t.notes.push_back("The robust set gives up " + box_percent(r.robust_loss_under_nominal_relative) +
                    " of eq. 40 on the exact model; the nominal set gives up " +
                    box_percent(r.nominal_loss_under_robust_relative) + " of the " + r.criterion +
                    " on the test scenarios.");
  t.notes.push_back(r.statement.text + "; tau: " + r.statement.tau_source + ".");
  const int failed = static_cast<int>(r.training.scenarios.size()) - r.training.valid_count();
  t.notes.push_back("Searched on " + std::to_string(r.training.scenarios.size()) + " training scenarios (" +
                    std::to_string(failed) + " failed their model checks), seed " +
                    std::to_string(r.uncertainty.seed) + "; the test scenarios are drawn apart and never searched on.");
  return t.to_html();
}

std::string robust_figure_html(const RobustRecord& r) {
  std::vector<BoxRow> rows;
  if (r.model_set) rows.push_back({"model's own " + format_actuators(r.model_set->actuators), r.model_set->distribution,
                                   r.model_set->values});
  rows.push_back({"nominal optimum " + format_actuators(r.nominal_set.actuators), r.nominal_set.distribution,
                  r.nominal_set.values});
  rows.push_back({"robust optimum " + format_actuators(r.robust_set.actuators), r.robust_set.distribution,
                  r.robust_set.values});
  const std::string svg = box_plot_svg(rows, "eq. 40 over the test scenarios (m)");
  if (svg.empty()) return "";
  return "<figure class=\"chart-box\">" + svg +
         "<figcaption>Eq. 40 of each set on every valid test scenario (dots); box: 25 % to 75 %, bar: the median, "
         "whiskers: 5 % and 95 %, diamond: the mean. " +
         escape_html(robust_finding(r)) + "</figcaption></figure>\n";
}

std::string ranking_sentence(const CertificateRecord& c) {
  const double rho = c.ranking->spearman;
  std::string s = "Over all " + std::to_string(c.ranking->sets) + " sets the search rated, the " + c.surrogate +
                  " surrogate orders placements against eq. 40 with Spearman's rank correlation " +
                  box_num(rho, "%.2f") + ": ";
  if (rho >= 0.7)
    s += "strongly in line, so a set the surrogate rates highly tends to do well on eq. 40";
  else if (rho >= 0.4)
    s += "moderately in line, so the surrogate's ranking is only a rough guide to eq. 40";
  else if (rho > -0.4)
    s += "hardly related, so the certificate says little about eq. 40";
  else
    s += "in the opposite order, so a set the surrogate rates highly tends to do badly on eq. 40";
  return s + " (the bound is on the surrogate either way).";
}

std::string certificate_findings(const std::vector<OptimizeResult>& searches) {
  std::string s;
  for (const auto& o : searches)
    if (o.certificate && o.certificate->ranking) s += (s.empty() ? "" : " ") + ranking_sentence(*o.certificate);
  return s;
}

std::string certificate_table_html(const std::vector<OptimizeResult>& searches, const std::string& id) {
  HtmlTable t;
  t.id = id;
  t.caption = "Certificate against a bound: the controllability Gramian surrogate of each search's set against the "
              "bound of its relaxation. The bound is on the surrogate, not on eq. 40.";
  t.head.push_back({th("Search"), th("Set"), th("Surrogate"), th("Modes"), th("Set's value"), th("Bound"), th("Gap"),
                    th("Surrogate's greedy set"), th("Its gap"), th("Rank correlation with eq. 40")});
  for (const auto& o : searches) {
    if (!o.certificate) continue;
    const CertificateRecord& c = *o.certificate;
    t.body.push_back({td(std::string(o.robust ? "robust " : "") + search_method_name(o.method()) + ", " +
                         std::to_string(o.actuator_count) + " actuators"),
                      td(format_actuators(c.chosen)), td(c.surrogate), td(std::to_string(c.modes), "num"),
                      td(box_num(c.chosen_value, "%.4g"), "num"), td(box_num(c.bound, "%.4g"), "num"),
                      td(box_num(c.gap, "%.4g"), "num"), td(format_actuators(c.surrogate_greedy)),
                      td(box_num(c.surrogate_greedy_gap, "%.4g"), "num"),
                      td(c.ranking ? box_num(c.ranking->spearman, "%.2f") : "-", "num")});
  }
  if (t.body.empty()) return "";
  t.notes.push_back("A small gap says the set is nearly the best at driving the retained modes, not that its eq. 40 "
                    "is nearly optimal (docs/afsa.md, \"A certificate against a bound\").");
  return t.to_html();
}

}  // namespace tensegrity::reports
