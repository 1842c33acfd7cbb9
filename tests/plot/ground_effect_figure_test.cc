// Tests the ground-effect model figure (plot/ground_effect_figure.h): its curves against the published
// formulas written out here, and the points it measures from a simulated slow descent (Newton on the
// logged motion) against the Cheeseman-Bennett ratio the run's model applies.
#include "plot/ground_effect_figure.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <unistd.h>

#include "sim/run/simulator.h"
#include "tests/support/test_scenes.h"

namespace rotorlab {
namespace {

double cheeseman_bennett(double z_over_r) { return 1.0 / (1.0 - std::pow(1.0 / (4.0 * z_over_r), 2)); }

// Sanchez-Cuevas et al. 2017, eq. for a multirotor, with z and the distances in propeller radii.
double sanchez_cuevas(double zr, double d, double b, double kb) {
  return 1.0 / (1.0 - std::pow(1.0 / (4.0 * zr), 2) - zr / std::pow(d * d + 4 * zr * zr, 1.5) -
                0.5 * zr / std::pow(2 * d * d + 4 * zr * zr, 1.5) - 2.0 * zr * kb / std::pow(b * b + 4 * zr * zr, 1.5));
}

Scene ground_effect_scene(GroundEffectModel model) {
  Scene s = test::waypoint_scene("quad_x", {test::waypoint(0, 0, 0, 1.0)}, 1.0);
  test::force_element<GroundEffectConfig>(s).model = model;
  return s;
}

TEST(GroundEffectFigure, CurvesAreThePublishedFormulasAndTheModelIsHeldBelowTheFloor) {
  Scene s = ground_effect_scene(GroundEffectModel::kSanchezCuevas);
  test::force_element<GroundEffectConfig>(s).min_height_over_radius = 1.2;  // a floor inside the drawn range
  const double radius = s.airframe.rotors[0].propeller_radius_m;
  // quad_x: neighbours L sqrt(2) apart, hubs L from the centre; in radii.
  const double d = test::kArm * std::sqrt(2.0) / radius, b = test::kArm / radius, kb = 2.0;
  const ScopeData fig = ground_effect_model_curves(s);
  ASSERT_EQ(fig.series.size(), 3u);
  ASSERT_GT(fig.t_s.size(), 100u);
  // Drawn from where both formulas are at most 2.5 (this frame: Sanchez-Cuevas reaches it at z/R = 0.61).
  EXPECT_LE(sanchez_cuevas(fig.t_s.front(), d, b, kb), 2.5);
  EXPECT_GT(sanchez_cuevas(fig.t_s.front() - 0.0143, d, b, kb), 2.5);  // one sample (5.7 / 400) earlier
  EXPECT_LT(fig.t_s.front(), 1.0);  // the held part under the floor shows
  EXPECT_NEAR(fig.t_s.back(), 6.0, 1e-12);
  for (size_t k = 0; k < fig.t_s.size(); ++k) {
    const double zr = fig.t_s[k];
    EXPECT_NEAR(fig.series[0].y[k], cheeseman_bennett(zr), 1e-12) << zr;
    EXPECT_NEAR(fig.series[1].y[k], sanchez_cuevas(zr, d, b, kb), 1e-12) << zr;
    EXPECT_NEAR(fig.series[2].y[k], sanchez_cuevas(std::max(zr, 1.2), d, b, kb), 1e-12) << zr;
  }
  // Two numbers by hand: Cheeseman-Bennett 16/15 at z = R; far up both tend to 1.
  EXPECT_NEAR(cheeseman_bennett(1.0), 16.0 / 15.0, 1e-15);
  EXPECT_NEAR(fig.series[0].y.back(), 1.0 / (1.0 - 1.0 / 576.0), 1e-12);
}

TEST(GroundEffectFigure, PointsMeasuredFromASlowDescentLieOnTheModelsCurve) {
  // Cheeseman-Bennett, not compensated: the cascade PID descends from 1 m to a hub height of about 1.1 R.
  Scene s = ground_effect_scene(GroundEffectModel::kCheesemanBennett);
  const double radius = s.airframe.rotors[0].propeller_radius_m;
  s.reference.interpolation = Interpolation::kLinear;
  s.reference.waypoints = {test::waypoint(0, 0, 0, 0.8), test::waypoint(1, 0, 0, 0.8), test::waypoint(9, 0, 0, 1.1 * radius)};
  s.initial.position_m = {0, 0, 0.8};
  s.simulation.duration_s = 12.0;
  const SimulationResult r = simulate(s);
  ASSERT_FALSE(r.diverged) << r.message;
  const std::vector<MeasuredRatio> points = measured_ground_effect(s, r.trajectory);
  ASSERT_GE(points.size(), 15u);  // z/R from 1.1 to 6 in bins of 0.25
  EXPECT_LT(points.front().height_over_radius, 1.6);  // the PID's lag leaves it at 1.45 R by the end
  double worst = 0.0;
  for (const MeasuredRatio& p : points) {
    // Relative to the ratio's excess over 1 (the effect itself): 2 % of it, e.g. 0.0013 at z = R.
    const double expected = cheeseman_bennett(p.height_over_radius);
    worst = std::max(worst, std::fabs(p.ratio - expected) / (expected - 1.0));
    EXPECT_NEAR(p.ratio, expected, 0.02 * (expected - 1.0)) << "z/R = " << p.height_over_radius;
  }
  std::printf("worst measured point: %.4f of the ratio's excess over 1\n", worst);
}

TEST(GroundEffectFigure, WrittenForAGroundEffectSceneOnly) {
  const std::string dir = std::filesystem::temp_directory_path() / ("ge_figure_" + std::to_string(::getpid()));
  Scene s = ground_effect_scene(GroundEffectModel::kCheesemanBennett);
  const SimulationResult r = simulate(s);
  PlotOptions options;
  options.vector_format = "";
  const std::vector<std::string> files = write_ground_effect_figure(s, r.trajectory, options, dir);
  ASSERT_EQ(files.size(), 1u);
  EXPECT_GT(std::filesystem::file_size(files[0]), 1000u);
  EXPECT_TRUE(write_ground_effect_figure(ground_effect_scene(GroundEffectModel::kNone), r.trajectory, options, dir).empty());
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace rotorlab
