#include "sim/control/cascade_pid_controller.h"
#include "sim/loader/controller_readers.h"

#include <gtest/gtest.h>

#include <cmath>

#include "core/input_error.h"
#include "sim/run/simulator.h"
#include "tests/support/test_scenes.h"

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

// The landed rule, driven tick by tick with a made-up gear switch: detect_s on the ground with the reference
// at rest under the vehicle, then thrust and torques fall linearly to 0 over spin_down_s. Times in binary
// fractions (ticks of 1/1024 s), so the counts are exact.
TEST(CascadePid, LandedRuleSpinsDownAfterDetectTimeAndFliesAgainWhenTheReferenceClimbs) {
  const Airframe a = test::hummingbird("quad_x");
  CascadePidConfig config = default_cascade_pid_config();
  config.landing_detect_s = 0.25;  // 256 ticks
  config.landing_spin_down_s = 0.5;
  CascadePidController c(a, config);
  State s;
  s.position_m = Eigen::Vector3d(0, 0, 0.063);  // standing on its feet
  ReferenceSample ref;
  ref.position_m = Eigen::Vector3d(0, 0, 0.0);  // the landing waypoint, 6 cm under the CoG: unreachable
  c.reset(s);                                    // in the air when the run starts (on_ground false)
  const double dt = 1.0 / 1024.0;
  ControlOutput out = c.update(s, ref, dt);
  EXPECT_GT(out.thrust_N, 0.9 * 0.5 * 9.81);  // flying: it aims lower, but still carries most of the weight
  s.on_ground = true;
  for (int k = 0; k < 255; ++k) EXPECT_GT(c.update(s, ref, dt).thrust_N, 0.0) << k;  // 255 ticks: flying
  // A flicker of the switch does not restart the count: one tick off, then the 256th on the ground lands it.
  s.on_ground = false;
  const double before_N = c.update(s, ref, dt).thrust_N;
  s.on_ground = true;
  out = c.update(s, ref, dt);
  EXPECT_NEAR(out.thrust_N, before_N * (1.0 - dt / 0.5), 1e-12);  // the ramp's first tick
  for (int i = 1; i < 256; ++i) out = c.update(s, ref, dt);
  EXPECT_NEAR(out.thrust_N, before_N * 0.5, 1e-12);  // half way down
  s.on_ground = false;                               // (landed, the switch is not read any more)
  for (int i = 0; i < 256; ++i) out = c.update(s, ref, dt);
  EXPECT_EQ(out.thrust_N, 0.0);
  EXPECT_EQ(out.torque_N_m, Eigen::Vector3d::Zero());
  for (Eigen::Index i = 0; i < 4; ++i) EXPECT_EQ(out.rotor_speed_cmd_rad_s[i], 0.0);
  // A reference 1 cm above the vehicle is not yet a take-off; 1.1 cm is, from fresh integrators.
  ref.position_m.z() = s.position_m.z() + 0.0099;
  EXPECT_EQ(c.update(s, ref, dt).thrust_N, 0.0);
  ref.position_m.z() = s.position_m.z() + 0.011;
  out = c.update(s, ref, dt);
  // First tick: v_d = kp e, a_d = kv v_d + g, plus the velocity integral of one tick (ki v_d dt, 2e-6 N).
  const double kp_z = 1.2, kv_z = 4.0, m = 0.5, g = 9.81;
  EXPECT_NEAR(out.thrust_N, m * (g + kv_z * kp_z * 0.011), 1e-5);
}

TEST(CascadePid, ALandedVehicleStaysLandedWhileTheReferenceMovesOrWithoutTheRule) {
  const Airframe a = test::hummingbird("quad_x");
  State s;
  s.position_m = Eigen::Vector3d(0, 0, 0.063);
  s.on_ground = true;
  ReferenceSample moving;
  moving.position_m = Eigen::Vector3d(0.5, 0, 0.0);
  moving.velocity_m_s = Eigen::Vector3d(0.1, 0, 0);  // a reference still on its way: no landing yet
  CascadePidController c(a, default_cascade_pid_config());
  s.on_ground = false;
  c.reset(s);
  s.on_ground = true;
  for (int i = 0; i < 2000; ++i) EXPECT_GT(c.update(s, moving, 0.001).thrust_N, 0.0) << i;
  // Starting on the ground: landed from the first tick, motors at rest.
  CascadePidController standing(a, default_cascade_pid_config());
  standing.reset(s);
  ReferenceSample here;
  here.position_m = s.position_m;
  EXPECT_EQ(standing.update(s, here, 0.001).thrust_N, 0.0);
  // `landing: {enabled: false}`: the plain cascade, which keeps flying.
  CascadePidConfig off = parse_cascade_pid_config(test::yaml_section("{landing: {enabled: false}}", "controller"));
  CascadePidController plain(a, off);
  plain.reset(s);
  EXPECT_NEAR(plain.update(s, here, 0.001).thrust_N, 0.5 * 9.81, 1e-9);
  EXPECT_THROW(parse_cascade_pid_config(test::yaml_section("{landing: {spin_down_s: -1}}", "controller")), InputError);
  EXPECT_THROW(parse_cascade_pid_config(test::yaml_section("{landing: {detect: 1}}", "controller")), InputError);
}

}  // namespace
}  // namespace rotorlab
