// Several runs on one set of axes: resampling onto the first run's grid, one colour per run in every cell,
// the reference once, one unit prefix per cell.
#include "plot/run_comparison.h"

#include <gtest/gtest.h>
#include "tests/support/scratch_files.h"

#include <cmath>
#include <filesystem>

namespace rotorlab {
namespace {

TEST(RunComparison, ResampleIsLinearAndHeldBeyondTheEnds) {
  const std::vector<double> ts = {0.0, 1.0, 3.0}, ys = {0.0, 2.0, 6.0};  // y = 2 t
  const std::vector<double> at = {-1.0, 0.25, 2.0, 3.0, 9.0};
  const std::vector<double> y = resample(ts, ys, at);
  EXPECT_DOUBLE_EQ(y[0], 0.0);
  EXPECT_DOUBLE_EQ(y[1], 0.5);
  EXPECT_DOUBLE_EQ(y[2], 4.0);
  EXPECT_DOUBLE_EQ(y[3], 6.0);
  EXPECT_DOUBLE_EQ(y[4], 6.0);
}

// Run A logged every 0.1 s, run B every 0.25 s on a different line; both x = slope t.
TrajectoryTable line(double dt_s, double slope, double torque_N_m) {
  TrajectoryTable t({"t", "x", "y", "z", "x_ref", "y_ref", "z_ref", "tau_x", "tau_y", "tau_z"});
  for (int i = 0; i * dt_s <= 2.0 + 1e-9; ++i) {
    const double s = i * dt_s;
    t.append({s, slope * s, 0.0, 1.0, 1.0, 0.0, 1.0, torque_N_m, 0.0, 0.0});
  }
  return t;
}

TEST(RunComparison, EachSignalIsACellWithOneCurvePerRunAndTheReferenceOnce) {
  const TrajectoryTable a = line(0.1, 1.0, 0.002), b = line(0.25, 3.0, 0.5);
  const std::vector<ScopeData> cells = compare_group("position", {{"A", &a}, {"B", &b}}, {});
  ASSERT_EQ(cells.size(), 3u);  // x, y, z
  const ScopeData& x = cells[0];
  EXPECT_EQ(x.title, "Position: x");
  EXPECT_EQ(x.y_label, "x [m]");
  ASSERT_EQ(x.series.size(), 3u);  // A, B, reference
  EXPECT_EQ(x.series[0].label, "A");
  EXPECT_EQ(x.series[1].label, "B");
  EXPECT_EQ(x.series[0].color, 0);
  EXPECT_EQ(x.series[1].color, 1);
  EXPECT_EQ(x.series[2].kind, LineKind::kDashed);
  ASSERT_EQ(x.t_s.size(), a.rows());  // the first run's grid
  for (size_t k = 0; k < x.t_s.size(); ++k) EXPECT_NEAR(x.series[1].y[k], 3.0 * x.t_s[k], 1e-9) << k;
  // Torques of 2 mN m and 0.5 N m share one axis: both in N m (the prefix of the combined range).
  const std::vector<ScopeData> tau = compare_group("torques", {{"A", &a}, {"B", &b}}, {});
  ASSERT_FALSE(tau.empty());
  EXPECT_NEAR(tau[0].series[0].y[3] / tau[0].series[1].y[3], 0.002 / 0.5, 1e-12);
  EXPECT_EQ(tau[0].y_label.find("mN"), std::string::npos) << tau[0].y_label;
}

TEST(RunComparison, WritesOneSheetPerGroup) {
  const TrajectoryTable a = line(0.1, 1.0, 0.002), b = line(0.25, 3.0, 0.5);
  PlotOptions o;
  o.vector_format = "";
  o.figure_width_px = 400;
  o.figure_height_px = 240;
  const std::string dir = test::scratch_path("run_comparison");
  const PlotReport r = write_comparison_plots({{"A", &a}, {"B", &b}}, o, dir);
  EXPECT_TRUE(std::filesystem::exists(dir + "/compare_position.png"));
  EXPECT_TRUE(std::filesystem::exists(dir + "/compare_torques.png"));
  EXPECT_EQ(r.files.size(), r.groups.size());
}

}  // namespace
}  // namespace rotorlab
