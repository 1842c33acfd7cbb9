// Behaviour shared by the tracking controllers (geometric, backstepping; cascade_pid where it compares):
// every preset with default gains, recovery from upside down, a circle at steady state, rotor saturation.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <tuple>

#include "sim/loader/controller_registry.h"
#include "sim/model/mixer.h"
#include "sim/run/simulator.h"
#include "tests/support/closed_loop.h"
#include "tests/support/test_scenes.h"

namespace rotorlab {
namespace {

using test::waypoint;

Scene with_controller(Scene s, const std::string& type) {
  s.controller = test::controller_spec("{type: " + type + "}", s);
  return s;
}

Eigen::Vector3d position_at(const TrajectoryTable& t, size_t row) {
  return {t.column("x")[row], t.column("y")[row], t.column("z")[row]};
}

class TrackingEveryPreset : public ::testing::TestWithParam<std::tuple<std::string, std::string>> {};

// Default gains, every preset: each waypoint reached (5 cm, 0.05 rad) before the next one.
TEST_P(TrackingEveryPreset, ReachesEveryWaypoint) {
  const auto& [type, preset] = GetParam();
  const std::vector<Waypoint> wps = {waypoint(0, 0, 0, 1), waypoint(1, 2, 0, 1, 1.0), waypoint(7, 2, 3, 2, 3.0),
                                     waypoint(14, -1, -1, 1, -2.5), waypoint(21, 0, 0, 1, 0.0)};
  const SimulationResult r = simulate(with_controller(test::waypoint_scene(preset, wps, 27.0), type));
  ASSERT_FALSE(r.diverged) << r.message;
  const TrajectoryTable& t = r.trajectory;
  for (size_t k = 1; k < wps.size(); ++k) {
    const double t_check = (k + 1 < wps.size() ? wps[k + 1].t_s : 27.0) - 0.02;
    const size_t row = static_cast<size_t>(std::lround(t_check / 0.01));
    EXPECT_LT((position_at(t, row) - wps[k].position_m).norm(), 0.05) << type << " " << preset << " waypoint " << k;
    EXPECT_LT(std::abs(wrap_angle_rad(t.column("yaw")[row] - wps[k].yaw_rad)), 0.05) << type << " " << preset << k;
  }
}

INSTANTIATE_TEST_SUITE_P(Presets, TrackingEveryPreset,
                         ::testing::Combine(::testing::Values("geometric", "backstepping"),
                                            ::testing::Values("quad_plus", "quad_x", "hexa_plus", "hexa_x",
                                                              "octo_plus", "octo_x")));

}  // namespace
}  // namespace rotorlab

namespace rotorlab {
namespace {

struct Recovery {
  bool diverged = false;
  double upright_at_s = -1.0;  // first time the body z is within 10 degrees of vertical for good
  double lowest_z_m = 1e9;
  double final_error_m = 0.0;
  double final_tilt_rad = 0.0;
};

// Hover at (0, 0, 10) from an initial roll (and pitch), at rest.
Recovery recover(const std::string& type, double roll_rad, double pitch_rad, double duration_s) {
  Scene s = with_controller(test::waypoint_scene("quad_x", {waypoint(0, 0, 0, 10)}, duration_s), type);
  s.initial.position_m = Eigen::Vector3d(0, 0, 10);
  s.initial.roll_pitch_yaw_rad = Eigen::Vector3d(roll_rad, pitch_rad, 0.0);
  const SimulationResult r = simulate(s);
  Recovery out;
  out.diverged = r.diverged;
  const TrajectoryTable& t = r.trajectory;
  for (size_t i = 0; i < t.rows(); ++i) {
    const double tilt = std::acos(std::cos(t.column("roll")[i]) * std::cos(t.column("pitch")[i]));
    if (tilt > 10.0 * M_PI / 180.0) out.upright_at_s = -1.0;
    else if (out.upright_at_s < 0.0) out.upright_at_s = t.column("t")[i];
    out.lowest_z_m = std::min(out.lowest_z_m, t.column("z")[i]);
    out.final_tilt_rad = tilt;
    out.final_error_m = (position_at(t, i) - Eigen::Vector3d(0, 0, 10)).norm();
  }
  return out;
}

// Lee et al.'s almost-global attitude convergence: from 170 degrees of roll (and with 20 of pitch) the geometric
// controller is upright within 2 s and back on the point, while the cascade never rights itself: its thrust
// f_d . z_B (eq. 3) is clamped to 0 once z_B points down, so the mixer has no collective to make torque from
// and the vehicle falls. Backstepping rights itself too (its Euler roll error is wrapped, not a sine).
TEST(Recovery, GeometricRightsItselfFrom170DegreesWhereTheCascadeFalls) {
  for (const double pitch_deg : {0.0, 20.0}) {
    const Recovery g = recover("geometric", 170.0 * M_PI / 180, pitch_deg * M_PI / 180, 6.0);
    ASSERT_FALSE(g.diverged);
    EXPECT_GT(g.upright_at_s, 0.0);
    EXPECT_LT(g.upright_at_s, 2.0) << pitch_deg;
    EXPECT_GT(g.lowest_z_m, 7.5) << pitch_deg;  // measured 8.1: under 2 m lost while it turns over
    EXPECT_LT(g.final_error_m, 0.01) << pitch_deg;
    const Recovery b = recover("backstepping", 170.0 * M_PI / 180, pitch_deg * M_PI / 180, 6.0);
    EXPECT_GT(b.upright_at_s, 0.0);
    EXPECT_LT(b.upright_at_s, 2.0) << pitch_deg;
    EXPECT_LT(b.final_error_m, 0.01) << pitch_deg;
    const Recovery c = recover("cascade_pid", 170.0 * M_PI / 180, pitch_deg * M_PI / 180, 6.0);
    EXPECT_LT(c.upright_at_s, 0.0) << pitch_deg;            // never upright
    EXPECT_LT(c.lowest_z_m, 10.0 - 0.45 * 9.81 * 36.0) << pitch_deg;  // free fall: 10 - g t^2/2 (within 10 %)
  }
}

// Lee et al.'s e_R vanishes at 180 degrees (|e_R| = sin of the angle): 178 degrees takes longer than 170.
TEST(Recovery, GeometricIsSlowerCloserToUpsideDown) {
  EXPECT_GT(recover("geometric", 178.0 * M_PI / 180, 0.0, 6.0).upright_at_s,
            recover("geometric", 170.0 * M_PI / 180, 0.0, 6.0).upright_at_s + 0.5);
}

}  // namespace
}  // namespace rotorlab

namespace rotorlab {
namespace {

// Largest position error over [t0, t1] flying the circle (r, w) at 2 m height from on the circle at rest.
double circle_error_m(const std::string& type, double r_m, double w_rad_s, double motor_tau_s, double t0, double t1) {
  Scene s = with_controller(test::waypoint_scene("quad_x", {waypoint(0, 0, 0, 2)}, t1), type);
  s.airframe.motor_time_constant_s = motor_tau_s;
  std::unique_ptr<Controller> c = make_controller(s);
  InitialState init;
  init.position_m = Eigen::Vector3d(r_m, 0, 2);
  double worst = 0.0;
  test::fly(s.airframe, *c, [&](double t) { return test::circle(t, r_m, w_rad_s, 2.0); }, init, t1, 0.001,
            [&](const State& st, const ReferenceSample& ref) {
              if (st.t_s >= t0) worst = std::max(worst, (st.position_m - ref.position_m).norm());
            });
  return worst;
}

// Exact tracking at steady state. Both controllers feed the reference's acceleration, jerk and snap forward
// (flat_reference.h), so with exact feed-forward the continuous closed loop converges to the circle and only
// the 5 ms motor lag and the 1 kHz sampling are left. Independent estimate of that residue (r 1 m, w 2 rad/s):
// the body rate to follow is |W_d| = w sin(tilt) = 0.76 rad/s, its rate 1.5 rad/s^2; a torque 5 ms late leaves
// an angular acceleration error 5e-3 * 1.5 * 2 = 0.015 rad/s^2, an attitude error 0.015/k_R = 6e-5 rad and a
// position error g 6e-5 / |k_x - w^2 + i k_v w| < 0.1 mm. Bound: 2 mm. Without the jerk feed-forward the
// attitude would lag by k_W |W_d| / k_R = 0.09 rad: ~14 cm; without the acceleration one a_c/6.4 = 62 cm; the
// cascade (no jerk feed-forward, speed-limited loops) is off by ~30 cm.
TEST(Circle, SteadyStateTrackingIsExact) {
  for (const char* type : {"geometric", "backstepping"}) {
    EXPECT_LT(circle_error_m(type, 1.0, 2.0, test::kMotorTau, 8.0, 12.0), 0.002) << type;
    EXPECT_LT(circle_error_m(type, 2.0, 1.5, test::kMotorTau, 8.0, 12.0), 0.002) << type;
    EXPECT_LT(circle_error_m(type, 1.0, 2.0, 0.0, 8.0, 12.0), 0.0005) << type << " (ideal motors)";
  }
  EXPECT_GT(circle_error_m("cascade_pid", 1.0, 2.0, test::kMotorTau, 8.0, 12.0), 0.1);
}

}  // namespace
}  // namespace rotorlab

namespace rotorlab {
namespace {

// Rotor saturation: w_max = sqrt(1.5) hover speed, so the rotors give at most 1.5 m g and the vertical
// acceleration is at most a_up = 0.5 g. A step of 3 m up and 2 m sideways (with a yaw step) saturates them.
// Physics bounds the arrival: rising h from rest takes at least sqrt(2 h / a_up) (1.1 s for 2.95 m), so a
// controller must not arrive earlier; the mixer's policy (mixer.h) keeps the attitude so the tilt stays
// near the controller's limit and the vehicle arrives anyway.
struct SaturatedStep {
  double first_within_5cm_s = -1.0;
  double max_tilt_rad = 0.0;
  double final_error_m = 0.0;
  double saturated_fraction = 0.0;  // of the rows before arrival with some command at w_max
};

SaturatedStep saturated_step(const std::string& type) {
  Scene s = with_controller(
      test::waypoint_scene("quad_x", {waypoint(0, 0, 0, 1), waypoint(0.5, 2, 0, 4, 1.0)}, 8.0), type);
  s.initial.position_m = Eigen::Vector3d(0, 0, 1);
  const double w_max = std::sqrt(1.5) * hover_speed_rad_s(s.airframe);
  for (Rotor& r : s.airframe.rotors) r.max_speed_rad_s = w_max;
  const SimulationResult r = simulate(s);
  EXPECT_FALSE(r.diverged) << r.message;
  const TrajectoryTable& t = r.trajectory;
  SaturatedStep out;
  int saturated = 0, before = 0;
  for (size_t i = 0; i < t.rows(); ++i) {
    out.max_tilt_rad = std::max(out.max_tilt_rad, std::acos(std::cos(t.column("roll")[i]) * std::cos(t.column("pitch")[i])));
    const double err = (position_at(t, i) - Eigen::Vector3d(2, 0, 4)).norm();
    if (out.first_within_5cm_s < 0.0 && t.column("t")[i] > 0.5) {
      ++before;
      bool any = false;
      for (int k = 1; k <= 4; ++k) any = any || t.column("w" + std::to_string(k) + "_cmd")[i] >= w_max - 1e-9;
      saturated += any ? 1 : 0;
      if (err < 0.05) out.first_within_5cm_s = t.column("t")[i] - 0.5;
    }
    out.final_error_m = err;
  }
  out.saturated_fraction = before > 0 ? static_cast<double>(saturated) / before : 0.0;
  return out;
}

TEST(Saturation, StaysUprightAndArrivesNoSoonerThanPhysicsAllows) {
  const double a_up_m_s2 = 0.5 * test::kGravity;
  const double t_min_s = std::sqrt(2.0 * 2.95 / a_up_m_s2);
  for (const auto& [type, max_tilt_deg] : {std::pair<const char*, double>{"geometric", 35.0}, {"backstepping", 30.0}}) {
    const SaturatedStep r = saturated_step(type);
    EXPECT_GT(r.saturated_fraction, 0.2) << type;  // the rotors really were at their limit
    EXPECT_GE(r.first_within_5cm_s, t_min_s) << type;
    EXPECT_LT(r.first_within_5cm_s, 3.0) << type;  // measured 2.0 (geometric), 2.5 (backstepping)
    EXPECT_LT(r.max_tilt_rad, (max_tilt_deg + 3.0) * M_PI / 180.0) << type;
    EXPECT_LT(r.final_error_m, 0.005) << type;
  }
}

}  // namespace
}  // namespace rotorlab
