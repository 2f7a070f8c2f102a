// The report's robust placement part from a search record: the finding in
// words follows the record (a changed record changes the sentence), the box
// plot draws every finite value and its quantiles where they are, and the
// certificate table says the bound is on the surrogate.
#include "reports/html.hpp"
#include "reports/robust_part.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <regex>

using namespace tensegrity;
using namespace tensegrity::reports;

namespace {

RatedPlacement set_of(std::vector<std::string> labels, std::vector<double> values, double nominal, double criterion) {
  RatedPlacement p;
  p.actuators = std::move(labels);
  p.values = values;
  p.nominal = nominal;
  p.criterion = criterion;
  ObjectiveDistribution& d = p.distribution;
  std::sort(values.begin(), values.end());
  d.count = static_cast<int>(values.size());
  d.min = values.front();
  d.worst = values.back();
  double sum = 0;
  for (double v : values) sum += v;
  d.mean = sum / d.count;
  for (double q : {0.05, 0.25, 0.5, 0.75, 0.9, 0.95}) {
    const double h = q * (d.count - 1);
    const size_t lo = static_cast<size_t>(std::floor(h));
    d.quantiles.emplace_back(q, values[lo] + (h - lo) * (values[std::min(lo + 1, values.size() - 1)] - values[lo]));
  }
  return p;
}

RobustRecord record() {
  RobustRecord r;
  r.criterion = "cvar:0.9";
  r.test.scenarios.resize(5);
  r.training.scenarios.resize(3);
  r.nominal_set = set_of({"n4", "n11"}, {10, 11, 12, 13, 20}, 9.0, 20.0);
  r.robust_set = set_of({"n5", "n11"}, {10.5, 11, 11.5, 12, 15}, 9.5, 15.0);
  r.model_set = set_of({"n4", "n12"}, {12, 13, 14, 15, 18}, 11.0, 18.0);
  r.nominal_loss_under_robust = 5.0;
  r.nominal_loss_under_robust_relative = 5.0 / 15.0;
  r.robust_loss_under_nominal = 0.5;
  r.robust_loss_under_nominal_relative = 0.5 / 9.0;
  r.statement.text = "P(eq. 40 > 14) <= 0.6 with confidence 0.95 from 5 test scenarios";
  return r;
}

}  // namespace

TEST(RobustPart, TheFindingFollowsTheRecord) {
  RobustRecord r = record();
  const std::string a = robust_finding(r);
  EXPECT_NE(a.find("33.33 % below what the nominal optimum"), std::string::npos) << a;
  EXPECT_NE(a.find("gives up 5.56 % of eq. 40 on the exact model"), std::string::npos) << a;
  EXPECT_NE(a.find("20.00 % above the robust set's"), std::string::npos) << a;  // 18 against 15
  // The nominal set better on the test draws: the sentence says the training did not carry over.
  r.nominal_loss_under_robust = -1.5;
  r.nominal_loss_under_robust_relative = -0.1;
  const std::string b = robust_finding(r);
  EXPECT_NE(b.find("does not beat the nominal optimum"), std::string::npos) << b;
  EXPECT_NE(b.find("10.00 % better there"), std::string::npos) << b;
  // The same set: said so.
  r.robust_set.actuators = r.nominal_set.actuators;
  EXPECT_NE(robust_finding(r).find("chose the nominal optimum itself"), std::string::npos);
}

TEST(RobustPart, TheBoxPlotDrawsEveryFiniteValueAtItsPlace) {
  RobustRecord r = record();
  r.robust_set.values[4] = std::numeric_limits<double>::infinity();
  r.robust_set.distribution.diverged = 1;
  std::vector<BoxRow> rows{{"a", r.nominal_set.distribution, r.nominal_set.values},
                           {"b", r.robust_set.distribution, r.robust_set.values}};
  const std::string svg = box_plot_svg(rows, "eq. 40 (m)");
  const std::regex dot("<circle cx=\"([0-9.]+)\"");
  std::vector<double> xs;
  for (auto it = std::sregex_iterator(svg.begin(), svg.end(), dot); it != std::sregex_iterator(); ++it)
    xs.push_back(std::stod((*it)[1]));
  ASSERT_EQ(xs.size(), 9u);  // 5 + 4 finite
  // Linear in the value: the dots of 10 and 20 (the extremes) bracket the rest in proportion.
  const double x10 = xs[0], x20 = xs[4], x12 = xs[2];
  EXPECT_NEAR((x12 - x10) / (x20 - x10), 0.2, 1e-3);
  EXPECT_NE(svg.find("b (1 diverged)"), std::string::npos);
  EXPECT_EQ(svg.find("<script"), std::string::npos);
  EXPECT_EQ(box_plot_svg({{"none", {}, {}}}, "x"), "");
}

TEST(RobustPart, TheTablesNameTheSetsAndTheSurrogate) {
  const RobustRecord r = record();
  const std::string t = robust_table_html(r, "t");
  EXPECT_NE(t.find("robust optimum"), std::string::npos);
  EXPECT_NE(t.find("the model&#39;s own"), std::string::npos) << t;
  EXPECT_NE(t.find(escape_html(r.statement.text)), std::string::npos) << t;  // the whole statement, as HTML
  OptimizeResult o;
  o.actuator_count = 2;
  EXPECT_EQ(certificate_table_html({o}, "c"), "");  // no certificate, no table
  o.certificate = CertificateRecord{"logdet", 12, 1e-9, {"n4", "n9"}, {"n4", "n7"}, -3.5, -3.0, 0.5, -3.1, 0.1,
                                    77, true, 0.01};
  const std::string c = certificate_table_html({o}, "c");
  EXPECT_NE(c.find("The bound is on the surrogate, not on eq. 40"), std::string::npos);
  EXPECT_NE(c.find("0.5"), std::string::npos);  EXPECT_EQ(certificate_findings({o}), "");  // no enumeration, no ranking sentence
  // The ranking's sentence follows its correlation; the table shows the value.
  o.certificate->ranking = CertificateRecord::Ranking{10626, 0.83};
  const std::string strong = certificate_findings({o});
  EXPECT_NE(strong.find("Over all 10626 sets"), std::string::npos) << strong;
  EXPECT_NE(strong.find("rank correlation 0.83: strongly in line"), std::string::npos) << strong;
  EXPECT_NE(certificate_table_html({o}, "c").find(">0.83<"), std::string::npos);
  o.certificate->ranking->spearman = 0.12;
  const std::string weak = certificate_findings({o});
  EXPECT_NE(weak.find("0.12: hardly related, so the certificate says little about eq. 40"), std::string::npos) << weak;
  o.certificate->ranking->spearman = -0.6;
  EXPECT_NE(certificate_findings({o}).find("in the opposite order"), std::string::npos);
}
