// Tests sim/forces/aerodynamics.{h,cc}: each lumped term against a hand computation or an analytic solution.
#include "sim/forces/aerodynamics.h"

#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include "sim/dynamics/multirotor_plant.h"
#include "sim/run/simulator.h"
#include "tests/support/test_scenes.h"

namespace rotorlab {
namespace {

// RotorPy's Hummingbird coefficients (rotorpy/vehicles/hummingbird_params.py).
AerodynamicsConfig hummingbird_aero() {
  AerodynamicsConfig c;
  c.enabled = true;
  c.c_Dx = 0.5e-2;
  c.c_Dy = 0.5e-2;
  c.c_Dz = 1e-2;
  c.k_d = 1.19e-4;
  c.k_z = 2.32e-4;
  c.k_h = 3.39e-3;
  return c;
}

AerodynamicsConfig only(double AerodynamicsConfig::*term, double value) {
  AerodynamicsConfig c;
  c.enabled = true;
  c.*term = value;
  return c;
}

PlantVector state(const Model& m, const Eigen::Vector3d& v, const Eigen::Quaterniond& q, const Eigen::Vector3d& rates,
                  double rotor_speed) {
  PlantVector x = PlantVector::Zero(m.layout().size());
  StateLayout::velocity(x) = v;
  StateLayout::set_quaternion(x, q);
  StateLayout::body_rates(x) = rates;
  m.layout().rotor_speeds(x).setConstant(rotor_speed);
  return x;
}

ForceAccumulator forces(const Model& m, const AerodynamicsConfig& c, const PlantVector& x, const WindConfig& wind = {}) {
  const Aerodynamics aero(c, wind);
  ForceAccumulator acc;
  acc.reset(m.rotor_count());
  aero.add_forces(ForceInput{m, 0.0, x}, acc);
  return acc;
}

constexpr double kKd = 1.19e-4, kKz = 2.32e-4, kKh = 3.39e-3;

TEST(Aerodynamics, RotorDragOpposesTheLocalAirspeed) {
  // quad_x, level, 2 m/s forward, yawing at 1 rad/s, every rotor at 1000 rad/s. Rotor i sees
  // v_i = (2, 0, 0) + e_z x r_i, so H_i = -1000 k_d v_i. The yaw parts cancel in the sum:
  //   F = -1000 k_d * 4 * (2, 0, 0) = (-0.952, 0, 0) N,
  // and sum r_i x H_i = -1000 k_d sum r_i x (e_z x r_i) = -1000 k_d * 4 d^2 e_z (d = 0.17 m):
  //   tau_z = -4 * 1000 * 1.19e-4 * 0.0289 = -0.0137564 N m (the yaw rate is damped).
  const Model m(test::hummingbird("quad_x"));
  const PlantVector x = state(m, {2, 0, 0}, Eigen::Quaterniond::Identity(), {0, 0, 1}, 1000.0);
  const ForceAccumulator acc = forces(m, only(&AerodynamicsConfig::k_d, kKd), x);
  EXPECT_NEAR(acc.force_body_N.x(), -0.952, 1e-12);
  EXPECT_NEAR(acc.force_body_N.y(), 0.0, 1e-12);
  EXPECT_NEAR(acc.force_body_N.z(), 0.0, 1e-12);
  EXPECT_NEAR(acc.torque_body_N_m.z(), -0.0137564, 1e-9);
  EXPECT_NEAR(acc.torque_body_N_m.head<2>().norm(), 0.0, 1e-12);
  EXPECT_EQ(acc.force_world_N, Eigen::Vector3d::Zero());
}

TEST(Aerodynamics, InducedInflowPushesAgainstTheVerticalAirspeed) {
  // Descending at 3 m/s: H_z = -w k_z v_z per rotor = 1000 * 2.32e-4 * 3 = 0.696 N up, 2.784 N for four.
  const Model m(test::hummingbird("quad_x"));
  const PlantVector x = state(m, {0, 0, -3}, Eigen::Quaterniond::Identity(), {0, 0, 0}, 1000.0);
  const ForceAccumulator acc = forces(m, only(&AerodynamicsConfig::k_z, kKz), x);
  EXPECT_NEAR(acc.force_body_N.z(), 2.784, 1e-12);
  EXPECT_NEAR(acc.force_body_N.head<2>().norm(), 0.0, 1e-12);
}

TEST(Aerodynamics, AirspeedIsRelativeToTheWindInTheBodyFrame) {
  // Hovering in place, yawed 90 degrees (body y is world -x), in a 2 m/s wind along world +x:
  // v_a = R^T (0 - (2, 0, 0)) = (0, 2, 0), so rotor drag is -4 * 1000 k_d (0, 2, 0).
  const Model m(test::hummingbird("quad_x"));
  const Eigen::Quaterniond yaw90(Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitZ()));
  const PlantVector x = state(m, {0, 0, 0}, yaw90, {0, 0, 0}, 1000.0);
  WindConfig wind;
  wind.enabled = true;
  wind.constant_m_s = {2, 0, 0};
  const ForceAccumulator acc = forces(m, only(&AerodynamicsConfig::k_d, kKd), x, wind);
  EXPECT_NEAR(acc.force_body_N.x(), 0.0, 1e-12);
  EXPECT_NEAR(acc.force_body_N.y(), -0.952, 1e-12);
}

TEST(Aerodynamics, TranslationalLiftGrowsWithTheSquareOfTheDiscAirspeed) {
  // 3 m/s forward and 4 m/s left, level: each rotor gains k_h (3^2 + 4^2) = 0.08475 N of thrust.
  const Model m(test::hummingbird("quad_x"));
  const PlantVector x = state(m, {3, 4, 0}, Eigen::Quaterniond::Identity(), {0, 0, 0}, 1000.0);
  const ForceAccumulator acc = forces(m, only(&AerodynamicsConfig::k_h, kKh), x);
  EXPECT_NEAR(acc.force_body_N.z(), 4 * 0.08475, 1e-12);
  EXPECT_NEAR(acc.force_body_N.head<2>().norm(), 0.0, 1e-12);
  EXPECT_NEAR(acc.torque_body_N_m.norm(), 0.0, 1e-12);  // equal on every rotor: no moment
}

TEST(Aerodynamics, FlappingMomentHasRotorPysSign) {
  // RotorPy: M_i = -k_flap w_i (v_i x e_z). At 2 m/s forward, v_i x e_z = (0, -2, 0), so with
  // k_flap = 1e-3 and w = 1000 rad/s each rotor gives (0, 2, 0) N m: (0, 8, 0) for four.
  const Model m(test::hummingbird("quad_x"));
  const PlantVector x = state(m, {2, 0, 0}, Eigen::Quaterniond::Identity(), {0, 0, 0}, 1000.0);
  const ForceAccumulator acc = forces(m, only(&AerodynamicsConfig::k_flap, 1e-3), x);
  EXPECT_NEAR(acc.torque_body_N_m.x(), 0.0, 1e-12);
  EXPECT_NEAR(acc.torque_body_N_m.y(), 8.0, 1e-12);
  EXPECT_NEAR(acc.torque_body_N_m.z(), 0.0, 1e-12);
  EXPECT_EQ(acc.force_body_N, Eigen::Vector3d::Zero());
}

TEST(Aerodynamics, FrameDragIsQuadraticPerBodyAxis) {
  // v_a = (1, -2, 2) m/s, |v_a| = 3: D = -3 (c_Dx * 1, c_Dy * -2, c_Dz * 2) = (-0.015, 0.03, -0.06) N.
  const Model m(test::hummingbird("quad_x"));
  const PlantVector x = state(m, {1, -2, 2}, Eigen::Quaterniond::Identity(), {0, 0, 0}, 0.0);
  AerodynamicsConfig c = hummingbird_aero();
  c.k_h = 0.0;  // RotorPy's translational lift does not scale with the rotor speed: it would lift here too
  const ForceAccumulator acc = forces(m, c, x);  // rotors stopped: no rotor drag
  EXPECT_NEAR(acc.force_body_N.x(), -0.015, 1e-15);
  EXPECT_NEAR(acc.force_body_N.y(), 0.03, 1e-15);
  EXPECT_NEAR(acc.force_body_N.z(), -0.06, 1e-15);
  EXPECT_NEAR(acc.torque_body_N_m.norm(), 0.0, 1e-15);
}

TEST(Aerodynamics, TiltedRotorsTakeEachTermInTheirOwnFrame) {
  // The tilted hexa, moving and turning. For each rotor build an explicit frame whose z is the rotor axis
  // (and an arbitrary turn about it, which must not matter), apply RotorPy's untilted formulas there and
  // rotate back: the element's frame-free form must give the same wrench.
  Airframe a = test::hummingbird("hexa_plus");
  a.name = "custom";
  a.rotors = test::tilted_hexa_rotors();
  const Model m(a);
  const Eigen::Quaterniond q(Eigen::AngleAxisd(0.3, Eigen::Vector3d(1, 2, 3).normalized()));
  const Eigen::Vector3d v(2.0, -1.0, 0.5), rates(0.4, -0.7, 1.1);
  PlantVector x = state(m, v, q, rates, 0.0);
  for (Eigen::Index i = 0; i < m.rotor_count(); ++i) m.layout().rotor_speeds(x)[i] = 800.0 + 30.0 * static_cast<double>(i);
  AerodynamicsConfig c = hummingbird_aero();
  c.k_flap = 2e-4;
  const ForceAccumulator acc = forces(m, c, x);

  const Eigen::Vector3d va = q.conjugate() * v;
  const Eigen::Vector3d cd(c.c_Dx, c.c_Dy, c.c_Dz);
  Eigen::Vector3d force = -va.norm() * cd.cwiseProduct(va), torque = Eigen::Vector3d::Zero();
  for (size_t i = 0; i < m.rotors().size(); ++i) {
    const Rotor& r = m.rotors()[i];
    const double w = m.layout().rotor_speeds(x)[static_cast<Eigen::Index>(i)];
    const Eigen::Matrix3d frame = (Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), r.axis) *
                                   Eigen::AngleAxisd(0.7 * static_cast<double>(i) + 0.2, Eigen::Vector3d::UnitZ()))
                                      .toRotationMatrix();
    const Eigen::Vector3d vr = frame.transpose() * (va + rates.cross(r.position_m));  // rotor frame
    const Eigen::Vector3d h = -w * Eigen::Vector3d(c.k_d, c.k_d, c.k_z).cwiseProduct(vr);
    const Eigen::Vector3d lift(0, 0, c.k_h * (vr.x() * vr.x() + vr.y() * vr.y()));
    const Eigen::Vector3d flap = -c.k_flap * w * vr.cross(Eigen::Vector3d::UnitZ());
    const Eigen::Vector3d f = frame * (h + lift);
    force += f;
    torque += r.position_m.cross(f) + frame * flap;
  }
  EXPECT_LT((acc.force_body_N - force).norm(), 1e-12 * force.norm());
  EXPECT_LT((acc.torque_body_N_m - torque).norm(), 1e-12 * torque.norm());
}

TEST(Aerodynamics, FallingBodyReachesTerminalVelocity) {
  // Rotors stopped, level, falling from rest with frame drag: m dv/dt = m g - c_Dz v^2, so
  //   v(t) = v_T tanh(g t / v_T),  v_T = sqrt(m g / c_Dz) = sqrt(0.5 * 9.81 / 0.01) = 22.147 m/s.
  // Every other term is on too (Hummingbird values): with the rotors stopped and the air coming straight
  // up through the discs they add nothing.
  Scene s = test::waypoint_scene("quad_x", {test::waypoint(0, 0, 0, 0)}, 15.0);
  s.controller = test::controller_spec("{type: open_loop, schedule: [{t: 0, rotor_speeds: [0, 0, 0, 0]}]}", s);
  s.initial.rotor_speeds_rad_s = {0, 0, 0, 0};
  set_force_element(s, hummingbird_aero());
  const SimulationResult r = simulate(s);
  ASSERT_FALSE(r.diverged) << r.message;
  const double v_terminal = std::sqrt(test::kMass * test::kGravity / 1e-2);
  const auto& t = r.trajectory.column("t");
  const auto& vz = r.trajectory.column("vz");
  for (size_t k = 0; k < t.size(); ++k) {
    const double expected = -v_terminal * std::tanh(test::kGravity * t[k] / v_terminal);
    ASSERT_NEAR(vz[k], expected, 1e-4 * v_terminal) << "t = " << t[k];
  }
  EXPECT_NEAR(vz.back(), -v_terminal, 1e-3 * v_terminal);
}

// Tilt alpha of a vehicle holding still in a horizontal wind W with frame drag only, worked out by hand:
// thrust T along body z tilted by alpha into the wind, body axes h (in the tilt plane) and z see the air
// at (-W cos a, W sin a), so the body drag is (c_h W^2 cos a, -c_z W^2 sin a), and in the world
//   x:  -T sin a + W^2 (c_h cos^2 a + c_z sin^2 a) = 0
//   z:   T cos a + W^2 sin a cos a (c_h - c_z) - m g = 0.
// Eliminating T leaves one equation in alpha, decreasing on (0, pi/2): solved by bisection.
double hand_tilt_rad(double c_h, double c_z, double wind_m_s, double m, double g) {
  const double w2 = wind_m_s * wind_m_s;
  const auto residual = [&](double a) {
    const double s = std::sin(a), c = std::cos(a);
    return w2 * (c_h * c * c + c_z * s * s) * c / s + w2 * s * c * (c_h - c_z) - m * g;
  };
  double lo = 1e-9, hi = M_PI / 2 - 1e-9;
  for (int i = 0; i < 200; ++i) {
    const double mid = 0.5 * (lo + hi);
    (residual(mid) > 0 ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

void expect_hover_tilt(double yaw_rad, double c_h, const char* tilt_column) {
  const double wind = 8.0;
  Scene s = test::waypoint_scene("quad_x", {test::waypoint(0, 0, 0, 0, yaw_rad)}, 40.0);
  s.initial.roll_pitch_yaw_rad = {0, 0, yaw_rad};
  // A faster velocity integral than the default (and room for the side wind's 2.6 m/s^2), to settle in 40 s.
  s.controller = test::controller_spec("{velocity: {ki: [1, 1, 0.3], integral_limit: [4, 4, 2]}}", s);
  test::force_element<AerodynamicsConfig>(s).enabled = true;
  test::force_element<AerodynamicsConfig>(s).c_Dx = 0.005;
  test::force_element<AerodynamicsConfig>(s).c_Dy = 0.02;
  test::force_element<AerodynamicsConfig>(s).c_Dz = 0.01;
  s.wind.enabled = true;
  s.wind.constant_m_s = {wind, 0, 0};
  const SimulationResult r = simulate(s);
  ASSERT_FALSE(r.diverged) << r.message;
  const double alpha = hand_tilt_rad(c_h, 0.01, wind, test::kMass, test::kGravity);
  // Thrust tilted towards world -x: pitch -alpha at yaw 0, roll -alpha at yaw 90 degrees.
  EXPECT_NEAR(r.trajectory.column(tilt_column).back(), -alpha, 5e-6) << "alpha = " << alpha;
  EXPECT_NEAR(std::abs(r.trajectory.column("vx").back()), 0.0, 1e-6);
  // And the thrust the rotors make is the hand T = W^2 (c_h cos^2 a + c_z sin^2 a) / sin a.
  const double sa = std::sin(alpha), ca = std::cos(alpha);
  const double thrust = wind * wind * (c_h * ca * ca + 0.01 * sa * sa) / sa;
  double made = 0.0;
  for (int i = 1; i <= 4; ++i) {
    const double w = r.trajectory.column("w" + std::to_string(i)).back();
    made += test::kThrustFactor * w * w;
  }
  EXPECT_NEAR(made, thrust, 1e-5 * thrust);
}

TEST(Aerodynamics, HoverInConstantWindSettlesAtTheHandTilt) {
  expect_hover_tilt(0.0, 0.005, "pitch");       // wind on the nose: body x's c_Dx
  expect_hover_tilt(M_PI / 2, 0.02, "roll");    // wind from the side: body y's c_Dy
}

}  // namespace
}  // namespace rotorlab
