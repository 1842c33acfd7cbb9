// Tests sim/forces/wind.{h,cc}: the 1-cosine gust's shape, the turbulence's axes, and wind in a run: logged as
// wind_x, wind_y, wind_z after the CSV contract's columns, reproducible from its seed, snapshotted.
#include "sim/forces/wind.h"

#include <gtest/gtest.h>

#include <cmath>

#include "sim/run/multirotor_run.h"
#include "sim/run/simulator.h"
#include "tests/support/test_scenes.h"

namespace rotorlab {
namespace {

WindConfig gust_wind() {
  WindConfig w;
  w.enabled = true;
  w.constant_m_s = {1, 0, 0};
  w.gust.enabled = true;
  w.gust.amplitude_m_s = 4.0;
  w.gust.direction = Eigen::Vector3d(0, 0.6, 0.8);
  w.gust.start_s = 2.0;
  w.gust.duration_s = 0.8;
  return w;
}

TEST(Wind, OneMinusCosineGust) {
  // v = A/2 (1 - cos(2 pi (t - t0) / D)) d on [t0, t0 + D]: 0 at both ends, A/2 at a quarter, A at half.
  const Wind wind(gust_wind());
  const Eigen::Vector3d d(0, 0.6, 0.8), mean(1, 0, 0);
  EXPECT_EQ(wind.velocity_m_s(1.99, nullptr), mean);
  EXPECT_EQ(wind.velocity_m_s(2.81, nullptr), mean);
  EXPECT_LT((wind.gust_m_s(2.0)).norm(), 1e-15);
  EXPECT_LT((wind.gust_m_s(2.2) - 2.0 * d).norm(), 1e-12);
  EXPECT_LT((wind.gust_m_s(2.4) - 4.0 * d).norm(), 1e-12);
  EXPECT_LT((wind.gust_m_s(2.6) - 2.0 * d).norm(), 1e-12);
  EXPECT_LT((wind.gust_m_s(2.8)).norm(), 1e-12);
  EXPECT_LT((wind.velocity_m_s(2.4, nullptr) - (mean + 4.0 * d)).norm(), 1e-12);
}

TEST(Wind, TurbulenceAxesFollowTheMeanWind) {
  // Mean wind towards world +y: the u gust is along +y, v along -x (left of u), w up. With sigma only on
  // one axis at a time, the gust shows up only on that world axis.
  for (int axis = 0; axis < 3; ++axis) {
    WindConfig w;
    w.enabled = true;
    w.constant_m_s = {0, 3, 0};
    w.dryden.enabled = true;
    w.dryden.sigma_m_s = Eigen::Vector3d::Zero();
    w.dryden.sigma_m_s[axis] = 1.0;
    w.dryden.length_scale_m = {5, 5, 5};
    w.dryden.airspeed_m_s = 3.0;
    const Wind wind(w);
    Eigen::VectorXd state(wind.state_size());
    wind.init(state);
    const Eigen::Vector3d gust = wind.velocity_m_s(0.0, &state) - w.constant_m_s;
    const Eigen::Vector3d world_axis = axis == 0 ? Eigen::Vector3d(0, 1, 0)
                                       : axis == 1 ? Eigen::Vector3d(-1, 0, 0)
                                                   : Eigen::Vector3d(0, 0, 1);
    EXPECT_GT(std::abs(gust.dot(world_axis)), 1e-6) << axis;
    EXPECT_LT((gust - gust.dot(world_axis) * world_axis).norm(), 1e-15) << axis;
  }
}

Scene windy_scene(std::uint64_t seed) {
  Scene s = test::waypoint_scene("quad_x", {test::waypoint(0, 0, 0, 1)}, 3.0);
  s.initial.position_m = {0, 0, 1};
  test::force_element<AerodynamicsConfig>(s).enabled = true;
  test::force_element<AerodynamicsConfig>(s).c_Dx = test::force_element<AerodynamicsConfig>(s).c_Dy = 0.005;
  test::force_element<AerodynamicsConfig>(s).c_Dz = 0.01;
  test::force_element<AerodynamicsConfig>(s).k_d = 1.19e-4;
  s.wind = gust_wind();
  s.wind.dryden.enabled = true;
  s.wind.dryden.sigma_m_s = {1, 1, 0.5};
  s.wind.dryden.length_scale_m = {10, 10, 5};
  s.wind.dryden.airspeed_m_s = 2.0;
  s.wind.dryden.seed = seed;
  return s;
}

TEST(Wind, LoggedAfterTheContractReproducibleFromItsSeed) {
  const SimulationResult a = simulate(windy_scene(5)), b = simulate(windy_scene(5)), c = simulate(windy_scene(6));
  const std::vector<std::string> contract = trajectory_columns(4);
  const std::vector<std::string>& columns = a.trajectory.columns();
  ASSERT_EQ(columns.size(), contract.size() + 3);
  EXPECT_TRUE(std::equal(contract.begin(), contract.end(), columns.begin()));
  EXPECT_EQ(columns[contract.size()], "wind_x");
  EXPECT_EQ(columns[contract.size() + 2], "wind_z");
  for (const char* name : {"x", "wind_x", "wind_y", "wind_z"}) {
    EXPECT_EQ(a.trajectory.column(name), b.trajectory.column(name)) << name;
    EXPECT_NE(a.trajectory.column(name), c.trajectory.column(name)) << name;
  }
  // The logged wind is the model's: at t = 0 the constant plus the stationary start of the turbulence,
  // and the wind moves the vehicle downwind (+x) on average.
  EXPECT_GT(a.trajectory.column("x").back(), 0.0);
}

TEST(Wind, ASnapshotReplaysTheSameGusts) {
  const Scene scene = windy_scene(9);
  MultirotorRun run(scene, SimulateOptions{});
  SimulationResult first;
  first.trajectory = run.empty_trajectory();
  for (int k = 0; k < 1000; ++k) run.advance(first);
  const MultirotorRun::Snapshot snap = run.snapshot();
  SimulationResult a, b;
  a.trajectory = b.trajectory = run.empty_trajectory();
  while (run.advance(a)) {
  }
  run.restore(snap);
  while (run.advance(b)) {
  }
  ASSERT_GT(a.trajectory.rows(), 100u);
  EXPECT_EQ(a.trajectory.column("wind_x"), b.trajectory.column("wind_x"));
  EXPECT_EQ(a.trajectory.column("y"), b.trajectory.column("y"));
}

}  // namespace
}  // namespace rotorlab
