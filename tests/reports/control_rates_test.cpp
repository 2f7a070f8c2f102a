// Peak, steady-state and RMS control rates against closed forms on sampled
// sines, and the plant comparison file's reader on bad input.
#include "reports/control_rates.hpp"
#include "reports/plant_comparison.hpp"
#include "solver/io/atomic_file.hpp"
#include "solver/model/model.hpp"
#include "test_support.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

using namespace tensegrity;
using namespace tensegrity::reports;
using namespace tensegrity::testing;

TEST(ControlRates, SteadyWindowIsTheLastFiveLoadPeriodsOrTheSecondHalf) {
  EXPECT_DOUBLE_EQ(steady_window_start(0.5, 30.0), 20.0);  // 5 periods of 2 s
  EXPECT_DOUBLE_EQ(steady_window_start(0.1, 30.0), 15.0);  // 50 s of periods: the second half
  EXPECT_DOUBLE_EQ(steady_window_start(0.0, 30.0), 15.0);  // no periodic load
}

// u = sin(w t) uncontrolled; controlled = a sin(w t) until t0, then b sin(w t),
// sampled N times per period over whole periods: max and RMS are closed forms.
TEST(ControlRates, PeakSteadyAndRmsRatesOfSampledSines) {
  const double w = 2.0, period = 2 * std::numbers::pi / w;
  const int per = 64, periods = 10;
  const double dt = period / per, a = 1.5, b = 0.25, t0 = 5 * period;
  std::vector<double> t, u, c;
  for (int k = 0; k < per * periods; ++k) {
    const double tk = k * dt, s = std::sin(w * tk + 0.3);
    t.push_back(tk);
    u.push_back(s);
    c.push_back((tk < t0 - 1e-9 ? a : b) * s);
  }
  const ControlRates r = control_rates(t, u, c, t0);
  // max |sin| over the samples is the same in both windows (each holds whole periods).
  EXPECT_NEAR(r.peak_pct, 100.0 * (1.0 - a), 1e-9);
  EXPECT_NEAR(r.steady_pct, 100.0 * (1.0 - b), 1e-9);
  // mean of sin^2 over whole periods of N > 2 samples is 1/2 exactly.
  const double rms_c = std::sqrt(0.5 * (a * a + b * b) / 2.0), rms_u = std::sqrt(0.5);
  EXPECT_NEAR(r.rms_pct, 100.0 * (rms_u - rms_c) / rms_u, 1e-9);
  EXPECT_DOUBLE_EQ(r.steady_from_s, t0);
}

TEST(ControlRates, MismatchedSeriesGiveNoRates) {
  const ControlRates r = control_rates({0.0, 1.0}, {1.0, 2.0}, {1.0}, 0.5);
  EXPECT_TRUE(std::isnan(r.peak_pct) && std::isnan(r.steady_pct) && std::isnan(r.rms_pct));
}

TEST(PlantComparisonFile, WritesAndReadsBackAndNamesTheFileOnBadInput) {
  ScratchDir dir;
  PlantComparisonFile f;
  f.ok = false;
  f.reason = "the settle did not converge";
  f.runs.push_back({"nonlinear_paper", PlantKind::Nonlinear, "paper", {"n4", "n11"}, false, "step 12 failed"});
  write_plant_comparison(dir.path().string(), f);
  const PlantComparisonFile g = read_plant_comparison(dir.path().string());
  EXPECT_FALSE(g.ok);
  EXPECT_EQ(g.reason, f.reason);
  ASSERT_EQ(g.runs.size(), 1u);
  EXPECT_EQ(g.runs[0].actuators, f.runs[0].actuators);
  EXPECT_FALSE(g.runs[0].ok);
  EXPECT_EQ(g.runs[0].reason, "step 12 failed");
  const std::string file = (dir.path() / kPlantComparisonFile).string();
  write_file_atomically(file, R"({"format": "tensegrity-plant-comparison", "version": 1, "prestress": "settled",
    "status": "ok", "runs": [{"folder": "../x", "plant": "linear", "case": "paper", "actuators": [], "status": "ok"}]})");
  try {
    read_plant_comparison(dir.path().string());
    FAIL() << "no error";
  } catch (const ModelError& e) {
    EXPECT_NE(std::string(e.what()).find(file), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("runs[0].folder"), std::string::npos) << e.what();
  }
}
