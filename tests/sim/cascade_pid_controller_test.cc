#include "sim/cascade_pid_controller.h"

#include <gtest/gtest.h>

#include <cmath>

#include "sim/input_error.h"
#include "sim/simulator.h"
#include "tests/sim/test_scenes.h"

namespace rotorlab {
namespace {

using test::waypoint;

TEST(CascadePid, DesiredRotationEq4) {
  // Hover force, yaw 90 degrees: x_d = world y, y_d = -world x, z_d = world z.
  const Eigen::Matrix3d r = CascadePidController::desired_rotation(Eigen::Vector3d(0, 0, 5), M_PI / 2);
  EXPECT_TRUE(r.col(0).isApprox(Eigen::Vector3d::UnitY(), 1e-12));
  EXPECT_TRUE(r.col(1).isApprox(-Eigen::Vector3d::UnitX(), 1e-12));
  EXPECT_TRUE(r.col(2).isApprox(Eigen::Vector3d::UnitZ(), 1e-12));
  // Force tilted towards +x at yaw 0: pure pitch of atan(fx/fz), positive about +y.
  const Eigen::Matrix3d p = CascadePidController::desired_rotation(Eigen::Vector3d(1, 0, 1), 0.0);
  EXPECT_NEAR(std::asin(-p(2, 0)), M_PI / 4, 1e-12);
  EXPECT_NEAR(std::atan2(p(2, 1), p(2, 2)), 0.0, 1e-12);
  EXPECT_NEAR((p.transpose() * p - Eigen::Matrix3d::Identity()).norm(), 0.0, 1e-12);
}

TEST(CascadePid, HoverCommandIsHoverSpeed) {
  const Airframe a = test::hummingbird("hexa_x");
  CascadePidController c(a, default_cascade_pid_config());
  State s;
  s.position_m = Eigen::Vector3d(0, 0, 2);
  ReferenceSample ref;
  ref.position_m = s.position_m;
  c.reset(s);
  const ControlOutput out = c.update(s, ref, 0.001);
  EXPECT_NEAR(out.thrust_N, 0.5 * 9.81, 1e-9);
  for (Eigen::Index i = 0; i < 6; ++i) {
    EXPECT_NEAR(out.rotor_speed_cmd_rad_s[i], std::sqrt(0.5 * 9.81 / (6 * 5.57e-6)), 1e-6);
  }
}

// Each preset, default gains: reaches every waypoint (within 5 cm and 0.05 rad) before the next one.
class EveryPreset : public ::testing::TestWithParam<std::string> {};

TEST_P(EveryPreset, ReachesEveryWaypoint) {
  const std::vector<Waypoint> wps = {waypoint(0, 0, 0, 1), waypoint(1, 2, 0, 1, 1.0), waypoint(7, 2, 3, 2, 3.0),
                                     waypoint(14, -1, -1, 1, -2.5), waypoint(21, 0, 0, 1, 0.0)};
  const Scene s = test::waypoint_scene(GetParam(), wps, 27.0);
  const SimulationResult r = simulate(s);
  ASSERT_FALSE(r.diverged) << r.message;
  const TrajectoryTable& t = r.trajectory;
  for (size_t k = 1; k < wps.size(); ++k) {
    const double t_check = (k + 1 < wps.size() ? wps[k + 1].t_s : 27.0) - 0.02;
    const size_t row = static_cast<size_t>(std::lround(t_check / 0.01));
    const Eigen::Vector3d p(t.column("x")[row], t.column("y")[row], t.column("z")[row]);
    EXPECT_LT((p - wps[k].position_m).norm(), 0.05) << GetParam() << " waypoint " << k;
    EXPECT_LT(std::abs(wrap_angle_rad(t.column("yaw")[row] - wps[k].yaw_rad)), 0.05) << GetParam() << k;
  }
  // Never beyond the tilt limit (30 degrees) by more than a little transient.
  for (size_t i = 0; i < t.rows(); ++i) {
    const double tilt = std::acos(std::cos(t.column("roll")[i]) * std::cos(t.column("pitch")[i]));
    ASSERT_LT(tilt, 35.0 * M_PI / 180.0) << GetParam() << " t=" << t.column("t")[i];
  }
}

INSTANTIATE_TEST_SUITE_P(Presets, EveryPreset, ::testing::ValuesIn(preset_names()));

TEST(CascadePid, MinimumJerkTrackingIsClose) {
  const Scene s = test::waypoint_scene("quad_x", {waypoint(0, 0, 0, 1), waypoint(4, 3, 2, 2, 1.5)}, 5.0,
                                       Interpolation::kMinimumJerk);
  const SimulationResult r = simulate(s);
  const TrajectoryTable& t = r.trajectory;
  double worst = 0.0;
  for (size_t i = 0; i < t.rows(); ++i) {
    worst = std::max(worst, std::hypot(t.column("x")[i] - t.column("x_ref")[i], t.column("y")[i] - t.column("y_ref")[i]));
  }
  EXPECT_LT(worst, 0.15);
}

TEST(CascadePid, FullyActuatedTiltedHexaMovesWithoutTilting) {
  Scene s = test::waypoint_scene("hexa_plus", {waypoint(0, 0, 0, 1), waypoint(0.5, 1, -0.5, 1.5, 0.5)}, 8.0);
  s.airframe.rotors = test::tilted_hexa_rotors();
  s.controller = test::controller_spec("{fully_actuated: true}", s);
  const SimulationResult r = simulate(s);
  ASSERT_FALSE(r.diverged) << r.message;
  const TrajectoryTable& t = r.trajectory;
  const size_t last = t.rows() - 1;
  EXPECT_NEAR(t.column("x")[last], 1.0, 0.03);
  EXPECT_NEAR(t.column("y")[last], -0.5, 0.03);
  EXPECT_NEAR(t.column("z")[last], 1.5, 0.03);
  EXPECT_NEAR(t.column("yaw")[last], 0.5, 0.03);
  double worst_tilt = 0.0;
  for (size_t i = 0; i < t.rows(); ++i) {
    worst_tilt = std::max({worst_tilt, std::abs(t.column("roll")[i]), std::abs(t.column("pitch")[i])});
  }
  EXPECT_LT(worst_tilt, 2.0 * M_PI / 180.0);
  // The same request on an untilted frame is refused with the reason.
  Scene flat = test::waypoint_scene("hexa_plus", {waypoint(0, 0, 0, 1)}, 1.0);
  try {
    test::controller_spec("{fully_actuated: true}", flat);  // refused when the scene loads
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("rank 6"), std::string::npos) << e.what();
  }
}

TEST(CascadePid, YamlGainsOverrideDefaultsPerAxis) {
  const YamlSection c = test::yaml_section(
      "{type: cascade_pid, position: {kp: [2, 2, 3]}, max_tilt_deg: 20, rate: {derivative_filter_s: 0.01}}",
      "controller");
  const CascadePidConfig cfg = parse_cascade_pid_config(c);
  EXPECT_EQ(cfg.position.kp, Eigen::Vector3d(2, 2, 3));
  EXPECT_EQ(cfg.velocity.kp, default_cascade_pid_config().velocity.kp);
  EXPECT_NEAR(cfg.max_tilt_rad, 20.0 * M_PI / 180.0, 1e-12);
  EXPECT_EQ(cfg.rate.derivative_filter_s, 0.01);
}

TEST(CascadePid, BadKeysNameFileLineAndClosestKey) {
  const YamlSection c = test::yaml_section("type: cascade_pid\nposition:\n  kp: [1, 1, 1]\n  kdd: [0, 0, 0]\n",
                                           "controller");
  try {
    parse_cascade_pid_config(c);
    FAIL();
  } catch (const InputError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("test.yaml:4"), std::string::npos) << m;
    EXPECT_NE(m.find("controller.position.kdd"), std::string::npos) << m;
    EXPECT_NE(m.find("did you mean 'kd'"), std::string::npos) << m;
  }
  EXPECT_THROW(parse_cascade_pid_config(test::yaml_section("{max_tilt: 20}", "controller")), InputError);
  EXPECT_THROW(parse_cascade_pid_config(test::yaml_section("{position: {kp: [1, 2]}}", "controller")), InputError);
  EXPECT_THROW(parse_cascade_pid_config(test::yaml_section("{rate: {kp: [1, -2, 3]}}", "controller")), InputError);
}

}  // namespace
}  // namespace rotorlab
