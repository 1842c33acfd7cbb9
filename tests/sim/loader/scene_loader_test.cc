// Tests load_scene (sim/loader/load_scene.cc): defaults, parsing, and every bad-input case with its
// "FILE:LINE: field '...'" message and what is allowed. Expected numbers are worked out here by hand.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <string>

#include "core/input_error.h"
#include "sim/loader/load_scene.h"
#include "sim/loader/scene_document.h"
#include "tests/support/scene_text.h"

namespace rotorlab {
namespace {

constexpr double kPi = 3.14159265358979323846;

using test::error_of;
using test::load_text;

#define EXPECT_HAS(message, text) EXPECT_NE((message).find(text), std::string::npos) << (message)

TEST(SceneLoader, CommentOnlyFileGivesHummingbirdDefaults) {
  const Scene s = load_text("# nothing but defaults\n");
  EXPECT_EQ(s.model, ModelKind::kMultirotor);
  EXPECT_EQ(s.airframe.name, "quad_x");
  EXPECT_DOUBLE_EQ(s.airframe.mass_kg, 0.5);
  EXPECT_DOUBLE_EQ(s.airframe.inertia_kg_m2(0, 0), 3.65e-3);
  EXPECT_DOUBLE_EQ(s.airframe.inertia_kg_m2(1, 1), 3.68e-3);
  EXPECT_DOUBLE_EQ(s.airframe.inertia_kg_m2(2, 2), 7.03e-3);
  EXPECT_DOUBLE_EQ(s.airframe.inertia_kg_m2(0, 1), 0.0);
  EXPECT_DOUBLE_EQ(s.airframe.arm_length_m, 0.17);
  EXPECT_DOUBLE_EQ(s.airframe.motor_time_constant_s, 0.005);
  EXPECT_DOUBLE_EQ(s.airframe.gravity_m_s2, 9.81);
  ASSERT_EQ(s.airframe.rotors.size(), 4u);
  for (const Rotor& r : s.airframe.rotors) {
    EXPECT_DOUBLE_EQ(r.thrust_factor_N_s2, 5.57e-6);
    EXPECT_DOUBLE_EQ(r.drag_factor_N_m_s2, 1.36e-7);
    EXPECT_DOUBLE_EQ(r.max_speed_rad_s, 1500.0);
    EXPECT_DOUBLE_EQ(r.min_speed_rad_s, 0.0);
    EXPECT_NEAR(r.position_m.head<2>().norm(), 0.17, 1e-12);
  }
  // No reference: hold the initial pose (on its feet under the origin, yaw 0) from t = 0.
  ASSERT_EQ(s.reference.waypoints.size(), 1u);
  EXPECT_EQ(s.reference.waypoints[0].t_s, 0.0);
  EXPECT_LT((s.reference.waypoints[0].position_m - Eigen::Vector3d(0, 0, 0.093 * 0.68)).norm(), 1e-12);
  EXPECT_EQ(s.simulation.integrator, IntegratorKind::kRk4);
  EXPECT_DOUBLE_EQ(s.simulation.controller_period_s, s.simulation.dynamics_step_s);
  EXPECT_TRUE(s.initial.rotor_speeds_rad_s.empty());
  EXPECT_EQ(s.controller.type, "cascade_pid");
  EXPECT_TRUE(s.controller.make);  // read at load into the cascade's typed config
}

TEST(SceneLoader, ReadsEverySection) {
  const Scene s = load_text(R"(
model: multirotor
airframe:
  preset: hexa_plus
  mass_kg: 1.5
  inertia_kg_m2: [[0.02, 0.001, 0], [0.001, 0.03, 0], [0, 0, 0.04]]
  arm_length_m: 0.25
  thrust_factor: 1.0e-5
  drag_factor: 2.0e-7
  min_speed_rad_s: 50
  max_speed_rad_s: 1000
  motor_time_constant_s: 0.02
  gravity_m_s2: 9.8
controller:
  type: cascade_pid
reference:
  interpolation: minimum_jerk
  waypoints:
    - {t: 0, position: [0, 0, 1], yaw_deg: 90}
    - {t: 2.5, position: [1, 2, 3]}
    - {t: 4, position: [1, 2, 2], yaw: -1.0}
initial:
  position: [0, 0, 1]
  velocity: [0.1, 0, 0]
  roll_pitch_yaw_deg: [10, 0, 180]
  body_rates: [0, 0.2, 0]
  rotor_speeds: [400, 400, 400, 400, 400, 400]
simulation:
  duration_s: 5
  dynamics_step_s: 0.0005
  controller_period_s: 0.002
  log_rate_hz: 50
  integrator: euler
render: {anything: goes}
panels: [whatever]
)");
  EXPECT_EQ(s.airframe.name, "hexa_plus");
  EXPECT_EQ(s.airframe.rotors.size(), 6u);
  EXPECT_DOUBLE_EQ(s.airframe.inertia_kg_m2(0, 1), 0.001);
  EXPECT_DOUBLE_EQ(s.airframe.rotors[0].min_speed_rad_s, 50.0);
  EXPECT_DOUBLE_EQ(s.airframe.rotors[5].thrust_factor_N_s2, 1.0e-5);
  EXPECT_NEAR(s.airframe.rotors[0].position_m.head<2>().norm(), 0.25, 1e-12);
  EXPECT_EQ(s.controller.type, "cascade_pid");
  EXPECT_EQ(s.reference.interpolation, Interpolation::kMinimumJerk);
  ASSERT_EQ(s.reference.waypoints.size(), 3u);
  EXPECT_NEAR(s.reference.waypoints[0].yaw_rad, kPi / 2, 1e-12);
  EXPECT_NEAR(s.reference.waypoints[1].yaw_rad, kPi / 2, 1e-12);  // no yaw: keeps the previous one
  EXPECT_DOUBLE_EQ(s.reference.waypoints[2].yaw_rad, -1.0);
  EXPECT_EQ(s.reference.waypoints[1].position_m, Eigen::Vector3d(1, 2, 3));
  EXPECT_NEAR(s.initial.roll_pitch_yaw_rad.x(), 10 * kPi / 180, 1e-12);
  EXPECT_NEAR(s.initial.roll_pitch_yaw_rad.z(), kPi, 1e-12);
  EXPECT_EQ(s.initial.velocity_m_s, Eigen::Vector3d(0.1, 0, 0));
  EXPECT_EQ(s.initial.body_rates_rad_s, Eigen::Vector3d(0, 0.2, 0));
  EXPECT_EQ(s.initial.rotor_speeds_rad_s.size(), 6u);
  EXPECT_DOUBLE_EQ(s.simulation.duration_s, 5.0);
  EXPECT_DOUBLE_EQ(s.simulation.dynamics_step_s, 0.0005);
  EXPECT_DOUBLE_EQ(s.simulation.controller_period_s, 0.002);
  EXPECT_DOUBLE_EQ(s.simulation.log_period_s, 0.02);
  EXPECT_EQ(s.simulation.integrator, IntegratorKind::kEuler);
  EXPECT_TRUE(scene_root(s).node()["render"].IsMap());
}

TEST(SceneLoader, PresetRotorCounts) {
  const std::pair<const char*, size_t> cases[] = {{"quad_plus", 4}, {"quad_x", 4}, {"hexa_plus", 6},
                                                  {"hexa_x", 6},    {"octo_plus", 8}, {"octo_x", 8}};
  for (const auto& [preset, n] : cases) {
    const Scene s = load_text(std::string("airframe: {preset: ") + preset + "}\n");
    EXPECT_EQ(s.airframe.rotors.size(), n) << preset;
  }
}

TEST(SceneLoader, CustomRotorsAreNormalisedAndKeepPerRotorFactors) {
  const Scene s = load_text(R"(airframe:
  preset: custom
  rotors:
    - {position_m: [0.2, 0, 0], axis: [0, 1, 1], spin: ccw, thrust_factor: 8.0e-6}
    - {position_m: [-0.2, 0, 0], axis: [0, -1, 1], spin: cw, drag_factor: 3.0e-7}
    - {position_m: [0, 0.2, 0], spin: ccw}
    - {position_m: [0, -0.2, 0], spin: cw}
)");
  ASSERT_EQ(s.airframe.rotors.size(), 4u);
  const Rotor& r1 = s.airframe.rotors[0];
  EXPECT_NEAR(r1.axis.y(), std::sqrt(0.5), 1e-12);
  EXPECT_NEAR(r1.axis.z(), std::sqrt(0.5), 1e-12);
  EXPECT_EQ(r1.spin, Spin::kCCW);
  EXPECT_DOUBLE_EQ(r1.thrust_factor_N_s2, 8.0e-6);
  EXPECT_DOUBLE_EQ(r1.drag_factor_N_m_s2, 1.36e-7);
  EXPECT_EQ(s.airframe.rotors[1].spin, Spin::kCW);
  EXPECT_DOUBLE_EQ(s.airframe.rotors[1].drag_factor_N_m_s2, 3.0e-7);
  EXPECT_DOUBLE_EQ(s.airframe.rotors[1].thrust_factor_N_s2, 5.57e-6);
  EXPECT_EQ(s.airframe.rotors[2].axis, Eigen::Vector3d::UnitZ());
}

TEST(SceneLoader, PlanarModelNeedsNoAirframe) {
  const Scene s = load_text("model: planar\nplanar:\n  mass_kg: 1\n  inputs: [{t: 0, thrust: 9.81}]\n");
  EXPECT_EQ(s.model, ModelKind::kPlanar);
  EXPECT_EQ(s.planar.parameters.mass_kg, 1.0);  // read at load into the typed setup
  ASSERT_EQ(s.planar.inputs.size(), 1u);
  EXPECT_EQ(s.planar.inputs[0].u.thrust_N, 9.81);
  EXPECT_EQ(s.airframe.rotors.size(), 4u);  // default airframe, drawn by the renderer
}

// A planar scene flies the planar controller of its mode (or, open loop, none), never the cascade that a
// multirotor scene without a controller section gets: its controller type says so.
TEST(SceneLoader, APlanarSceneReportsThePlanarControllerOfItsMode) {
  EXPECT_EQ(load_text("model: planar\nplanar:\n  inputs: [{t: 0, thrust: 4.9}]\n").controller.type, "planar_open_loop");
  EXPECT_EQ(load_text("model: planar\nplanar:\n  mode: pitch\n").controller.type, "planar_pitch");
  EXPECT_EQ(load_text("model: planar\nplanar:\n  mode: full\n").controller.type, "planar_full");
  EXPECT_EQ(load_text("model: multirotor\n").controller.type, "cascade_pid");
}

// ---- bad input: each message names file:line, the field and what is allowed ----

TEST(SceneLoaderErrors, UnknownTopLevelKeySuggestsClosest) {
  const std::string m = error_of("model: multirotor\nairfame:\n  mass_kg: 1\n");
  EXPECT_HAS(m, "S:2: field 'airfame'");
  EXPECT_HAS(m, "did you mean 'airframe'");
  EXPECT_HAS(m, "allowed: model, airframe, controller");
}

TEST(SceneLoaderErrors, UnknownKeysInEverySection) {
  EXPECT_HAS(error_of("airframe:\n  preset: quad_x\n  mas_kg: 1\n"), "S:3: field 'airframe.mas_kg': unknown key; did you mean 'mass_kg'");
  EXPECT_HAS(error_of("reference:\n  waypoint: []\n"), "S:2: field 'reference.waypoint': unknown key; did you mean 'waypoints'");
  EXPECT_HAS(error_of("reference:\n  waypoints:\n    - {t: 0, positon: [0, 0, 1]}\n"),
             "S:3: field 'reference.waypoints[0].positon': unknown key; did you mean 'position'");
  EXPECT_HAS(error_of("initial:\n  rol_pitch_yaw: [0, 0, 0]\n"), "did you mean 'roll_pitch_yaw'");
  EXPECT_HAS(error_of("simulation:\n\n  duration: 3\n"), "S:3: field 'simulation.duration': unknown key; did you mean 'duration_s'");
  EXPECT_HAS(error_of("airframe:\n  preset: custom\n  rotors:\n    - {position_m: [1, 0, 0], spin: cw, axes: [0, 0, 1]}\n"),
             "S:4: field 'airframe.rotors[0].axes': unknown key; did you mean 'axis'");
}

TEST(SceneLoaderErrors, NonPositiveMass) {
  const std::string m = error_of("airframe:\n  preset: quad_x\n  mass_kg: 0\n");
  EXPECT_HAS(m, "S:3: field 'airframe.mass_kg'");
  EXPECT_HAS(m, "must be > 0 kg");
  EXPECT_HAS(error_of("airframe:\n  mass_kg: -1.5\n"), "S:2: field 'airframe.mass_kg': must be > 0 kg, got -1.5");
}

TEST(SceneLoaderErrors, InertiaNotPositiveDefinite) {
  std::string m = error_of("airframe:\n  inertia_kg_m2: [0.01, 0, 0.02]\n");
  EXPECT_HAS(m, "S:2: field 'airframe.inertia_kg_m2'");
  EXPECT_HAS(m, "not positive definite");
  EXPECT_HAS(m, "allowed: a symmetric positive definite matrix");
  // Positive diagonal but eigenvalues 0.03 and -0.01: still not positive definite.
  m = error_of("airframe:\n  inertia_kg_m2: [[0.01, 0.02, 0], [0.02, 0.01, 0], [0, 0, 0.01]]\n");
  EXPECT_HAS(m, "not positive definite (smallest principal moment -0.01 kg m^2)");
  m = error_of("airframe:\n  inertia_kg_m2: [[0.01, 0.001, 0], [0, 0.01, 0], [0, 0, 0.01]]\n");
  EXPECT_HAS(m, "S:2: field 'airframe.inertia_kg_m2': must be symmetric");
  EXPECT_HAS(error_of("airframe:\n  inertia_kg_m2: [0.01, 0.01]\n"), "expected [Ixx, Iyy, Izz] or a 3x3 list of lists");
  // Izz = 0.03 > Ixx + Iyy = 0.02: no mass distribution gives that.
  EXPECT_HAS(error_of("airframe:\n  inertia_kg_m2: [0.01, 0.01, 0.03]\n"),
             "S:2: field 'airframe.inertia_kg_m2': principal moments 0.01, 0.01, 0.03 kg m^2 are not those of a rigid body");
  // A flat plate sits exactly on the limit (Izz = Ixx + Iyy) and is allowed.
  EXPECT_DOUBLE_EQ(load_text("airframe:\n  inertia_kg_m2: [0.004, 0.003, 0.007]\n").airframe.inertia_kg_m2(2, 2), 0.007);
}

// Hover speed sqrt(m g / (N C_T)) for the default Hummingbird quad: 0.5 * 9.81 / (4 * 5.57e-6).
double number_after(const std::string& message, const std::string& prefix) {
  const size_t at = message.find(prefix);
  if (at == std::string::npos) return NAN;
  return std::stod(message.substr(at + prefix.size()));
}

TEST(SceneLoaderErrors, MaxSpeedBelowHoverSpeedSaysHoverSpeed) {
  const std::string m = error_of("airframe:\n  preset: quad_x\n  max_speed_rad_s: 400\n");
  EXPECT_HAS(m, "S:3: field 'airframe.max_speed_rad_s': 400 rad/s is below the hover speed");
  const double hover = std::sqrt(0.5 * 9.81 / (4 * 5.57e-6));  // 469.2 rad/s
  EXPECT_NEAR(number_after(m, "hover speed "), hover, 1e-3);
  EXPECT_HAS(m, "allowed: max_speed_rad_s >");
}

TEST(SceneLoaderErrors, TiltedRotorsNeedMoreSpeedToHover) {
  // Four rotors tilted 60 deg: only cos 60 = 0.5 of each thrust lifts, so hover is sqrt(2) * 469.2 rad/s.
  // 600 rad/s would hover the untilted quad but not this one.
  const std::string m = error_of(R"(airframe:
  preset: custom
  max_speed_rad_s: 600
  rotors:
    - {position_m: [0.17, 0, 0], axis: [0, 0.8660254037844386, 0.5], spin: ccw}
    - {position_m: [0, 0.17, 0], axis: [-0.8660254037844386, 0, 0.5], spin: cw}
    - {position_m: [-0.17, 0, 0], axis: [0, -0.8660254037844386, 0.5], spin: ccw}
    - {position_m: [0, -0.17, 0], axis: [0.8660254037844386, 0, 0.5], spin: cw}
)");
  EXPECT_HAS(m, "S:3: field 'airframe.max_speed_rad_s'");
  EXPECT_NEAR(number_after(m, "hover speed "), std::sqrt(0.5 * 9.81 / (4 * 5.57e-6 * 0.5)), 1e-2);
}

TEST(SceneLoaderErrors, MinSpeedAboveMaxOrHover) {
  std::string m = error_of("airframe:\n  min_speed_rad_s: 1600\n  max_speed_rad_s: 1500\n");
  EXPECT_HAS(m, "S:2: field 'airframe.min_speed_rad_s'");
  EXPECT_HAS(m, "allowed: 0 <= min <= max");
  m = error_of("airframe:\n  min_speed_rad_s: 600\n");  // always climbs: hover is 469 rad/s
  EXPECT_HAS(m, "S:2: field 'airframe.min_speed_rad_s': 600 rad/s is above the hover speed");
}

TEST(SceneLoaderErrors, WaypointTimesNotIncreasing) {
  const std::string m = error_of(R"(reference:
  waypoints:
    - {t: 0, position: [0, 0, 1]}
    - {t: 2, position: [1, 0, 1]}
    - {t: 2, position: [1, 1, 1]}
)");
  EXPECT_HAS(m, "S:5: field 'reference.waypoints[2].t': 2 s is not after the previous waypoint's 2 s");
  EXPECT_HAS(m, "allowed: waypoint times strictly increasing");
  EXPECT_HAS(error_of("reference:\n  waypoints:\n    - {t: -1, position: [0, 0, 1]}\n"), "S:3: field 'reference.waypoints[0].t': must be >= 0 s");
  EXPECT_HAS(error_of("reference:\n  waypoints: []\n"), "S:2: field 'reference.waypoints': needs at least 1 waypoint");
  EXPECT_HAS(error_of("reference:\n  waypoints:\n    - {t: 1}\n"), "S:3: field 'reference.waypoints[0].position': is required");
}

TEST(SceneLoaderErrors, UnknownPresetSuggestsClosest) {
  const std::string m = error_of("airframe:\n  preset: hexx_x\n");
  EXPECT_HAS(m, "S:2: field 'airframe.preset': 'hexx_x' is not allowed; did you mean 'hexa_x'?");
  EXPECT_HAS(m, "quad_plus, quad_x, hexa_plus, hexa_x, octo_plus, octo_x, custom");
}

TEST(SceneLoaderErrors, WrongTypes) {
  EXPECT_HAS(error_of("airframe:\n  mass_kg: heavy\n"), "S:2: field 'airframe.mass_kg': expected a finite number, got 'heavy'");
  EXPECT_HAS(error_of("airframe: quad_x\n"), "S:1: field 'airframe': expected a map of keys");
  EXPECT_HAS(error_of("initial:\n  position: [0, 0]\n"), "S:2: field 'initial.position': expected 3 numbers [x, y, z], got 2");
  EXPECT_HAS(error_of("initial:\n  position: 1\n"), "expected a list of numbers");
  EXPECT_HAS(error_of("reference:\n  waypoints: {t: 0}\n"), "S:2: field 'reference.waypoints': expected a list");
  EXPECT_HAS(error_of("- a\n- b\n"), "S:1: the scene must be a map of sections");
}

TEST(SceneLoaderErrors, NegativeTimeConstant) {
  const std::string m = error_of("airframe:\n  motor_time_constant_s: -0.01\n");
  EXPECT_HAS(m, "S:2: field 'airframe.motor_time_constant_s': must be >= 0");
}

TEST(SceneLoaderErrors, FewerThanOneRotorOrZeroAxis) {
  EXPECT_HAS(error_of("airframe:\n  preset: custom\n  rotors: []\n"), "S:3: field 'airframe.rotors': needs at least 1 rotor");
  EXPECT_HAS(error_of("airframe:\n  preset: custom\n"), "S:2: field 'airframe.rotors': is required with preset 'custom'");
  EXPECT_HAS(error_of("airframe:\n  preset: custom\n  rotors:\n    - {position_m: [0, 0, 0], axis: [0, 0, 0], spin: cw}\n"),
             "S:4: field 'airframe.rotors[0].axis': must not be zero");
  EXPECT_HAS(error_of("airframe:\n  preset: custom\n  rotors:\n    - {position_m: [0, 0, 0], spin: up}\n"),
             "S:4: field 'airframe.rotors[0].spin': 'up' is not allowed; did you mean");
  EXPECT_HAS(error_of("airframe:\n  preset: custom\n  rotors:\n    - {position_m: [0, 0, 0]}\n"),
             "S:4: field 'airframe.rotors[0].spin': is required; allowed: cw, ccw");
  EXPECT_HAS(error_of("airframe:\n  preset: quad_x\n  rotors:\n    - {position_m: [0, 0, 0], spin: cw}\n"),
             "S:3: field 'airframe.rotors': is only allowed with preset 'custom'");
  // Rotors that all point sideways give no lift at all.
  EXPECT_HAS(error_of("airframe:\n  preset: custom\n  rotors:\n    - {position_m: [0, 0, 0], axis: [1, 0, 0], spin: cw}\n"),
             "the rotors give no upward thrust");
}

TEST(SceneLoaderErrors, AnglesInRadiansOrDegreesNotBoth) {
  EXPECT_HAS(error_of("reference:\n  waypoints:\n    - {t: 0, position: [0, 0, 1], yaw: 1, yaw_deg: 57}\n"),
             "S:3: field 'reference.waypoints[0].yaw_deg': give either 'yaw' (rad) or 'yaw_deg' (degrees), not both");
  EXPECT_HAS(error_of("initial:\n  roll_pitch_yaw: [0, 0, 0]\n  roll_pitch_yaw_deg: [0, 0, 0]\n"),
             "S:3: field 'initial.roll_pitch_yaw_deg': give either");
}

TEST(SceneLoaderErrors, RotorSpeedsOnePerRotorWithinLimits) {
  EXPECT_HAS(error_of("initial:\n  rotor_speeds: [400, 400]\n"),
             "S:2: field 'initial.rotor_speeds': has 2 values; allowed: one per rotor (4) in rad/s");
  EXPECT_HAS(error_of("initial:\n  rotor_speeds: [400, 400, 1600, 400]\n"),
             "S:2: field 'initial.rotor_speeds': w3 = 1600 rad/s is outside [0, 1500] rad/s");
}

TEST(SceneLoaderErrors, SimulationTimes) {
  EXPECT_HAS(error_of("simulation:\n  dynamics_step_s: 0.002\n  controller_period_s: 0.001\n"),
             "S:3: field 'simulation.controller_period_s': 0.001 s; allowed: a whole multiple (1, 2, ...) of dynamics_step_s (0.002 s)");
  EXPECT_HAS(error_of("simulation:\n  dynamics_step_s: 0.002\n  controller_period_s: 0.005\n"), "a whole multiple");
  EXPECT_HAS(error_of("simulation:\n  duration_s: 0\n"), "S:2: field 'simulation.duration_s': must be > 0");
  EXPECT_HAS(error_of("simulation:\n  dynamics_step_s: -0.001\n"), "S:2: field 'simulation.dynamics_step_s': must be > 0");
  EXPECT_HAS(error_of("simulation:\n  duration_s: 1\n  dynamics_step_s: 2\n"), "dynamics_step_s <= duration_s");
  EXPECT_HAS(error_of("simulation:\n  log_rate_hz: 10\n  log_period_s: 0.1\n"),
             "S:3: field 'simulation.log_period_s': give either log_rate_hz or log_period_s, not both");
  EXPECT_HAS(error_of("simulation:\n  log_rate_hz: 0\n"), "S:2: field 'simulation.log_rate_hz': must be > 0");
  EXPECT_HAS(error_of("simulation:\n  integrator: rk45\n"),
             "S:2: field 'simulation.integrator': 'rk45' is not allowed; did you mean 'rk4'? allowed: rk4, euler");
}

TEST(SceneLoaderErrors, ModelAndPlanarSection) {
  EXPECT_HAS(error_of("model: planer\n"), "S:1: field 'model': 'planer' is not allowed; did you mean 'planar'?");
  EXPECT_HAS(error_of("planar:\n  mass_kg: 1\n"), "S:1: field 'planar': is only read with 'model: planar'");
  EXPECT_HAS(error_of("reference:\n  interpolation: cubic\n"), "allowed: step, linear, minimum_jerk");
}

TEST(SceneLoaderErrors, DuplicateKeysAnywhere) {
  // yaml-cpp would silently keep the first value; the loader names the second copy's line.
  EXPECT_HAS(error_of("airframe:\n  mass_kg: 0.5\n  preset: quad_x\n  mass_kg: 0.6\n"),
             "S:4: field 'airframe.mass_kg': appears twice (first on line 2); allowed: each key once");
  EXPECT_HAS(error_of("controller:\n  type: cascade_pid\n  rate:\n    kp: [1, 1, 1]\n    kp: [2, 2, 2]\n"),
             "S:5: field 'controller.rate.kp': appears twice (first on line 4)");
  EXPECT_HAS(error_of("reference:\n  waypoints:\n    - {t: 0, position: [0, 0, 1], t: 1}\n"),
             "field 'reference.waypoints[0].t': appears twice");
  EXPECT_HAS(error_of("simulation: {}\nsimulation: {}\n"), "S:2: field 'simulation': appears twice");
}

// A fuzz_scene finding: a list as a key next to a duplicate key threw yaml-cpp's
// bad conversion out of the loader (an uncaught exception instead of exit 2).
TEST(SceneLoaderErrors, AListOrAMapAsAKeyIsRefusedWithItsLine) {
  EXPECT_HAS(error_of("airframe: {preset: quad_x}\n? [a, b]\n: 1\nairframe: {preset: quad_x}\n"),
             "S:2: a key in the top level is a list or a map; allowed: plain names");
  EXPECT_HAS(error_of("airframe:\n  preset: quad_x\n  ? {x: 1}\n  : 2\n"),
             "S:3: a key in field 'airframe' is a list or a map");
}

TEST(SceneLoaderErrors, SyntaxErrorAndMissingFile) {
  EXPECT_HAS(error_of("airframe:\n  mass_kg: [1, 2\n"), "S:3:");
  EXPECT_HAS(error_of("airframe:\n  mass_kg: [1, 2\n"), "YAML syntax error");
  try {
    load_scene("/nonexistent/scene.yaml");
    ADD_FAILURE() << "no error for a missing file";
  } catch (const InputError& e) {
    EXPECT_HAS(std::string(e.what()), "/nonexistent/scene.yaml: cannot open scene file");
  }
}

TEST(SceneLoader, WorldObjectsBelongToTheScene) {
  const Scene s = load_text(
      "world:\n  objects:\n"
      "    - {position_m: [3, 0, 1], size_m: [0.1, 4, 2], roll_pitch_yaw_deg: [0, 0, 90], friction: 0.3}\n"
      "    - {mesh: box.obj, position_m: [-3, 0, 0]}\n");
  ASSERT_EQ(s.world.obstacles.size(), 2u);
  const Obstacle& wall = s.world.obstacles[0];
  EXPECT_EQ(wall.shape, WorldShape::kBox);
  EXPECT_EQ(wall.size_m, Eigen::Vector3d(0.1, 4, 2));
  EXPECT_NEAR(wall.roll_pitch_yaw_rad.z(), M_PI / 2, 1e-15);
  EXPECT_EQ(wall.friction, 0.3);
  EXPECT_EQ(s.world.obstacles[1].shape, WorldShape::kMesh);  // implied by `mesh:`
  EXPECT_TRUE(s.world.ground.enabled);
  EXPECT_EQ(s.world.ground.height_m, 0.0);
}

TEST(SceneLoader, OlderScenesKeepTheirWorldUnderRender) {
  const Scene s = load_text("render:\n  world:\n    - {position_m: [3, 0, 1]}\n");
  ASSERT_EQ(s.world.obstacles.size(), 1u);
  EXPECT_EQ(s.world.obstacles[0].position_m, Eigen::Vector3d(3, 0, 1));
  const std::string both = error_of("world:\n  objects: []\nrender:\n  world:\n    - {position_m: [3, 0, 1]}\n");
  EXPECT_HAS(both, "S:4: field 'render.world'");
  EXPECT_HAS(both, "world.objects");
}

TEST(SceneLoader, AnObstacleOverTheStartIsRefusedNamingBoth) {
  // Hummingbird quad_x: rotors 0.17 m out, 0.10 m propellers -> the vehicle's radius is 0.27 m. A wall
  // whose face is 0.2 m from the start overlaps it; at 0.3 m it does not. (With contact on, the default,
  // the contact shapes decide instead: tests/sim/loader/scene_contact_test.cc.)
  const std::string wall = "contact: false\nworld:\n  objects:\n    - {position_m: [0.25, 0, 1], size_m: [0.1, 4, 2]}\n";
  const std::string e = error_of(wall + "initial:\n  position: [0, 0, 1]\n");
  EXPECT_HAS(e, "S:4: field 'world.objects[0]'");
  EXPECT_HAS(e, "S:6: field 'initial.position'");
  EXPECT_HAS(e, "0.2 m");
  EXPECT_NO_THROW(load_text(wall + "initial:\n  position: [-0.1, 0, 1]\n"));
  const std::string shape = error_of("world:\n  objects:\n    - {shape: sphere}\n");
  EXPECT_HAS(shape, "field 'world.objects[0].shape'");
  EXPECT_HAS(shape, "box, plane, mesh");
  EXPECT_HAS(error_of("world:\n  object: []\n"), "did you mean 'objects'");
}

TEST(SceneLoader, RotorCountBeyondTheCapacityIsRefusedAtItsLine) {
  std::string rotors;
  for (int i = 0; i < 40; ++i) rotors += "    - {position_m: [" + std::to_string(0.01 * i) + ", 0.3, 0], spin: cw}\n";
  const std::string e = error_of("airframe:\n  preset: custom\n  rotors:\n" + rotors);
  EXPECT_HAS(e, "S:3: field 'airframe.rotors'");
  EXPECT_HAS(e, "40 rotors; allowed 1 to 32");
}

// ---- arm: section (sim/loader/scene_arm.cc) ----------------------------------------------------------------

// A valid 2-link arm; `link2` replaces the second link's lines (at line 9 of the file).
std::string arm_scene(const std::string& link2, const std::string& reference = "") {
  return "arm:\n"                                                     // 1
         "  links:\n"                                                 // 2
         "    - name: shoulder\n"                                     // 3
         "      limits_deg: [-10, 150]\n"                             // 4
         "      initial_deg: 90\n"                                    // 5
         "      mass_kg: 0.1\n"                                       // 6
         "      inertia_kg_m2: [1.0e-5, 3.4e-4, 3.4e-4]\n"            // 7
         "      offset_m: [0.2, 0, 0]\n"                              // 8
         "    - " + link2 + "\n" + reference;                        // 9
}

const std::string kElbow = "{name: elbow, mass_kg: 0.08, inertia_kg_m2: [8.0e-6, 2.2e-4, 2.2e-4], limits: [-2, 2]}";

TEST(SceneLoader, ReadsTheArm) {
  const Scene s = load_text(arm_scene(kElbow, "  reference:\n    waypoints:\n      - {t: 1, q_deg: [45, 10]}\n"));
  ASSERT_EQ(s.arm.links.size(), 2u);
  EXPECT_EQ(s.arm.links[0].name, "shoulder");
  EXPECT_NEAR(s.arm.links[0].initial_q_rad, kPi / 2, 1e-15);
  EXPECT_NEAR(s.arm.links[0].lower_rad, -10 * kPi / 180, 1e-15);
  EXPECT_EQ(s.arm.links[1].upper_rad, 2.0);
  EXPECT_TRUE(s.arm.links[1].axis.isApprox(Eigen::Vector3d::UnitY()));
  ASSERT_EQ(s.arm.reference.waypoints.size(), 1u);
  EXPECT_NEAR(s.arm.reference.waypoints[0].q_rad[1], 10 * kPi / 180, 1e-15);
  EXPECT_FALSE(load_text("").arm.present());
}

TEST(SceneLoaderErrors, ArmBadInputNamesTheLine) {
  const std::string elbow = "{name: elbow, mass_kg: 0.08, ";
  const std::string not_pd = error_of(arm_scene(elbow + "inertia_kg_m2: [1e-4, -1e-4, 1e-4]}"));
  EXPECT_HAS(not_pd, "S:9: field 'arm.links[1].inertia_kg_m2'");
  EXPECT_HAS(not_pd, "not positive definite");
  const std::string triangle = error_of(arm_scene(elbow + "inertia_kg_m2: [1e-5, 1e-5, 5e-5]}"));
  EXPECT_HAS(triangle, "S:9: field 'arm.links[1].inertia_kg_m2'");
  EXPECT_HAS(triangle, "each moment <= the sum of the other two");
  const std::string axis = error_of(arm_scene(elbow + "inertia_kg_m2: [8.0e-6, 2.2e-4, 2.2e-4], axis: [0, 0, 0]}"));
  EXPECT_HAS(axis, "S:9: field 'arm.links[1].axis'");
  EXPECT_HAS(axis, "must not be zero");
  const std::string order = error_of(arm_scene(elbow + "inertia_kg_m2: [8.0e-6, 2.2e-4, 2.2e-4], limits: [1, -1]}"));
  EXPECT_HAS(order, "S:9: field 'arm.links[1].limits'");
  EXPECT_HAS(order, "lower < upper");
  const std::string ref = error_of(arm_scene(kElbow, "  reference:\n    waypoints:\n      - {t: 1, q_deg: [160, 0]}\n"));
  EXPECT_HAS(ref, "S:12: field 'arm.reference.waypoints[0].q_deg'");
  EXPECT_HAS(ref, "joint 'shoulder'");
  EXPECT_HAS(ref, "outside its limits");
  const std::string count = error_of(arm_scene(kElbow, "  reference:\n    waypoints:\n      - {t: 1, q: [0.1]}\n"));
  EXPECT_HAS(count, "has 1 angles; allowed: one per joint (2)");
  EXPECT_HAS(error_of(arm_scene("{name: shoulder, mass_kg: 0.1, inertia_kg_m2: [1e-5, 1e-4, 1e-4]}")), "unique names");
  EXPECT_HAS(error_of(arm_scene("{name: x, mass_kg: 0.1, inertia_kg_m2: [1e-5, 1e-4, 1e-4]}")), "not x, y or z");
  EXPECT_HAS(error_of(arm_scene("{name: e, mass_kg: 0, inertia_kg_m2: [1e-5, 1e-4, 1e-4]}")), "must be > 0 kg");
  EXPECT_HAS(error_of(arm_scene("{name: e, mass_kg: 30, inertia_kg_m2: [1e-5, 1e-4, 1e-4]}")), "rotors lift at most");
  EXPECT_HAS(error_of(arm_scene("{name: e, mass_kg: 0.1, inertia_kg_m2: [1e-5, 1e-4, 1e-4], initial: 4}")),
             "outside the limits");
  EXPECT_HAS(error_of(arm_scene(kElbow) + "  controler: {}\n"), "did you mean 'controller'");
}

// arm.payload (sim/dynamics/arm_payload.h): read with the end effector as its default point, refused with file:line.
TEST(SceneLoader, ReadsTheArmPayload) {
  const Scene s = load_text(arm_scene(kElbow, "  payload: {mass_kg: 0.15, pickup_s: 4}\n"));
  ASSERT_TRUE(s.arm.payload.present());
  EXPECT_EQ(s.arm.payload.mass_kg, 0.15);
  EXPECT_EQ(s.arm.payload.pickup_s, 4.0);
  EXPECT_EQ(s.arm.payload.offset_m, Eigen::Vector3d::Zero());  // the elbow's offset: none given
  const Scene moving = load_text(arm_scene(kElbow, "  payload: {mass_kg: 0.1, pickup_s: 0, offset_m: [0.1, 0, 0.02], "
                                                   "velocity_m_s: [0.5, 0, 0]}\n"));
  EXPECT_EQ(moving.arm.payload.offset_m, Eigen::Vector3d(0.1, 0, 0.02));
  EXPECT_EQ(moving.arm.payload.velocity_m_s, Eigen::Vector3d(0.5, 0, 0));
  EXPECT_FALSE(load_text(arm_scene(kElbow)).arm.payload.present());
}

TEST(SceneLoaderErrors, ArmPayloadBadInputNamesTheLine) {
  const auto payload = [](const std::string& fields) { return error_of(arm_scene(kElbow, "  payload: {" + fields + "}\n")); };
  const std::string zero = payload("mass_kg: 0, pickup_s: 1");
  EXPECT_HAS(zero, "S:10: field 'arm.payload.mass_kg'");
  EXPECT_HAS(zero, "must be > 0 kg");
  EXPECT_HAS(payload("mass_kg: -0.1, pickup_s: 1"), "must be > 0 kg");
  EXPECT_HAS(payload("mass_kg: .nan, pickup_s: 1"), "expected a finite number");
  EXPECT_HAS(payload("mass_kg: .inf, pickup_s: 1"), "expected a finite number");
  const std::string late = payload("mass_kg: 0.1, pickup_s: 10");  // the default run lasts 10 s
  EXPECT_HAS(late, "S:10: field 'arm.payload.pickup_s'");
  EXPECT_HAS(late, "outside the run; allowed: 0 <= pickup_s < simulation.duration 10 s");
  EXPECT_HAS(payload("mass_kg: 0.1, pickup_s: -0.5"), "outside the run");
  EXPECT_HAS(payload("mass_kg: 0.1, pickup_s: .nan"), "expected a finite number");
  EXPECT_HAS(payload("mass_kg: 0.1"), "S:10: field 'arm.payload.pickup_s'");
  EXPECT_HAS(payload("pickup_s: 1"), "field 'arm.payload.mass_kg'");
  EXPECT_HAS(payload("mass_kg: 0.1, pickup_s: 1, offset_m: [0, .inf, 0]"), "field 'arm.payload.offset_m'");
  EXPECT_HAS(payload("mass_kg: 0.1, pickup_s: 1, offset_m: [0, 0]"), "field 'arm.payload.offset_m'");
  EXPECT_HAS(payload("mass_kg: 0.1, pickup_s: 1, velocity_m_s: [0, 0, .nan]"), "field 'arm.payload.velocity_m_s'");
  EXPECT_HAS(payload("mass_kg: 0.1, pickup_s: 1, pickup: 2"), "arm.payload");
  EXPECT_HAS(payload("mass_kg: 30, pickup_s: 1"), "with its arm and payload weighs");
  EXPECT_HAS(error_of(arm_scene(kElbow, "  payload: 0.1\n")), "S:10: field 'arm.payload'");
}

}  // namespace
}  // namespace rotorlab
