#include "sim/model/mixer.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <Eigen/LU>
#include <cmath>

#include "tests/support/test_scenes.h"

namespace rotorlab {
namespace {

using test::hummingbird;

TEST(Mixer, HoverSpeedIsSqrtMgOverNCt) {
  for (const auto& name : preset_names()) {
    const Airframe a = hummingbird(name);
    const double n = static_cast<double>(a.rotors.size());
    EXPECT_NEAR(hover_speed_rad_s(a), std::sqrt(0.5 * 9.81 / (n * 5.57e-6)), 1e-9) << name;
  }
  // Quad: sqrt(4.905 / 2.228e-5) = 469.2 rad/s.
  EXPECT_NEAR(hover_speed_rad_s(hummingbird("quad_x")), 469.21, 0.01);
}

TEST(Mixer, QuadPlusMatrixMatchesHandDerivation) {
  const Mixer m(hummingbird("quad_plus").rotors);
  const double ct = 5.57e-6, cd = 1.36e-7, l = 0.17;
  // Rotor 1 at +x: tau = r x F = (l,0,0) x (0,0,ct) = (0, -l ct, 0); CCW spin: yaw -cd.
  // Rotor 2 at +y: (0,l,0) x (0,0,ct) = (l ct, 0, 0); CW spin: yaw +cd.
  Eigen::Matrix<double, 6, 4> expected;
  expected << 0, 0, 0, 0,  //
      0, 0, 0, 0,          //
      ct, ct, ct, ct,      //
      0, l * ct, 0, -l * ct,  //
      -l * ct, 0, l * ct, 0,  //
      -cd, cd, -cd, cd;
  EXPECT_TRUE(m.matrix().isApprox(Eigen::MatrixXd(expected), 1e-12)) << m.matrix();
}

TEST(Mixer, TorqueSignPerSpinDirection) {
  // A single CW rotor at the CoG pushes the body about +axis, a CCW one about -axis.
  Rotor r;
  r.thrust_factor_N_s2 = 1e-5;
  r.drag_factor_N_m_s2 = 2e-7;
  r.max_speed_rad_s = 1000;
  r.spin = Spin::kCW;
  RotorVector w(1);
  w << 100.0;
  EXPECT_NEAR(Mixer({r}).wrench(w)[5], 2e-7 * 1e4, 1e-15);
  r.spin = Spin::kCCW;
  EXPECT_NEAR(Mixer({r}).wrench(w)[5], -2e-7 * 1e4, 1e-15);
  // Tilted axis: the drag torque lies along the axis.
  r.axis = Eigen::Vector3d(1, 0, 1).normalized();
  const Wrench tilted = Mixer({r}).wrench(w);
  EXPECT_NEAR(tilted[3], -2e-3 / std::sqrt(2.0), 1e-15);
  EXPECT_NEAR(tilted[0], 1e-1 / std::sqrt(2.0), 1e-15);
}

TEST(Mixer, SpeedingUpCwRotorsYawsPositive) {
  // quad_x rotors 2 and 4 spin CW: more speed on them -> positive yaw torque, zero roll/pitch.
  const Mixer m(hummingbird("quad_x").rotors);
  RotorVector w(4);
  w << 450, 500, 450, 500;
  const Wrench f = m.wrench(w);
  EXPECT_GT(f[5], 0.0);
  EXPECT_NEAR(f[3], 0.0, 1e-12);
  EXPECT_NEAR(f[4], 0.0, 1e-12);
}

TEST(InverseMixer, RoundTripEveryPreset) {
  for (const auto& name : preset_names()) {
    const Airframe a = hummingbird(name);
    const Mixer m(a.rotors);
    const InverseMixer inv(a.rotors);
    const double thrust = 6.0;
    const Eigen::Vector3d torque(0.02, -0.015, 0.002);
    const RotorVector w = inv.speeds(thrust, torque);
    const Wrench back = m.wrench(w);
    EXPECT_NEAR(back[0], 0.0, 1e-9) << name;
    EXPECT_NEAR(back[1], 0.0, 1e-9) << name;
    EXPECT_NEAR(back[2], thrust, 1e-9) << name;
    EXPECT_NEAR(back[3], torque.x(), 1e-9) << name;
    EXPECT_NEAR(back[4], torque.y(), 1e-9) << name;
    EXPECT_NEAR(back[5], torque.z(), 1e-9) << name;
  }
}

TEST(InverseMixer, TiltedHexaIsFullyActuatedAndRoundTrips) {
  const auto rotors = test::tilted_hexa_rotors();
  const Mixer m(rotors);
  Eigen::FullPivLU<Eigen::MatrixXd> lu(Eigen::MatrixXd(m.matrix()));
  EXPECT_EQ(lu.rank(), 6);
  const InverseMixer inv(rotors);
  Wrench desired;
  desired << 0.3, -0.2, 5.5, 0.01, 0.01, -0.003;  // sideways force without tilting the body
  const Wrench back = m.wrench(inv.speeds(desired));
  EXPECT_TRUE(back.isApprox(desired, 1e-9)) << back.transpose();
}

// What the tilted hexarotor's policy must deliver: F_z and roll/pitch torque in full, the sideways force
// and yaw torque scaled towards 0 along their own directions (never reversed), speeds inside the limits.
void expect_thrust_first(const Wrench& desired, const Wrench& back, const RotorVector& w, double max_rad_s) {
  EXPECT_NEAR(back[2], desired[2], 1e-6) << back.transpose();
  EXPECT_NEAR(back[3], desired[3], 1e-9) << back.transpose();
  EXPECT_NEAR(back[4], desired[4], 1e-9) << back.transpose();
  const Eigen::Vector2d lateral = desired.head<2>(), got = back.head<2>();
  const double fraction = got.dot(lateral) / lateral.squaredNorm();
  EXPECT_GE(fraction, -1e-9);
  EXPECT_LE(fraction, 1.0 + 1e-9);
  EXPECT_NEAR((got - fraction * lateral).norm(), 0.0, 1e-6) << "sideways force turned";
  EXPECT_GE(back[5] * desired[5], 0.0) << "yaw reversed";
  EXPECT_LE(std::abs(back[5]), std::abs(desired[5]) + 1e-9);
  EXPECT_LE(w.maxCoeff(), max_rad_s + 1e-9);
  EXPECT_GE(w.minCoeff(), 0.0);
}

TEST(InverseMixer, TiltedHexaKeepsThrustWhenSidewaysForceAndYawSaturate) {
  // The request of scenes/tilted_hexa_fully_actuated.yaml at its 8 s yaw + y step: 5-6 N with a
  // sideways push and 0.169 N m of yaw. It used to come out as every rotor at 0 (the vehicle fell 21 cm).
  const auto rotors = test::tilted_hexa_rotors();
  const Mixer m(rotors);
  const InverseMixer inv(rotors);
  Wrench desired;
  desired << 0.8, 1.5, 5.5, 0.0, 0.0, 0.169;
  const RotorVector w = inv.speeds(desired);
  expect_thrust_first(desired, m.wrench(w), w, rotors[0].max_speed_rad_s);  // 5.5 N: not all cut
}

TEST(InverseMixer, TiltedHexaGivesUpYawBeforeSidewaysForce) {
  // Sideways force alone fits; with a yaw torque far beyond the frame's authority on top, the force is
  // delivered in full and only yaw is scaled.
  const auto rotors = test::tilted_hexa_rotors();
  const Mixer m(rotors);
  const InverseMixer inv(rotors);
  Wrench lateral_only;
  lateral_only << 0.5, 0.0, 4.905, 0.0, 0.0, 0.0;
  ASSERT_TRUE(m.wrench(inv.speeds(lateral_only)).isApprox(lateral_only, 1e-9));
  Wrench desired = lateral_only;
  desired[5] = 5.0;
  const RotorVector w = inv.speeds(desired);
  const Wrench back = m.wrench(w);
  expect_thrust_first(desired, back, w, rotors[0].max_speed_rad_s);
  EXPECT_NEAR(back[0], 0.5, 1e-6);
  EXPECT_LT(back[5], 5.0);
  EXPECT_GT(back[5], 0.0);
}

TEST(InverseMixer, TiltedHexaScalesAnImpossibleSidewaysForce) {
  // 5 N sideways at hover is far beyond what +-20 deg tilts give (about sin 20 deg of the total thrust):
  // hover thrust and level attitude are kept, the push is what the rotors have left.
  const auto rotors = test::tilted_hexa_rotors();
  const Mixer m(rotors);
  const InverseMixer inv(rotors);
  Wrench desired;
  desired << 5.0, -2.0, 4.905, 0.01, -0.01, 0.0;
  const RotorVector w = inv.speeds(desired);
  const Wrench back = m.wrench(w);
  expect_thrust_first(desired, back, w, rotors[0].max_speed_rad_s);
  EXPECT_GT(back.head<2>().norm(), 0.1);
  EXPECT_LT(back.head<2>().norm(), desired.head<2>().norm());
}

TEST(InverseMixer, SaturationSacrificesYawFirst) {
  const Airframe a = hummingbird("quad_x");
  const Mixer m(a.rotors);
  const InverseMixer inv(a.rotors);
  // Near full thrust, a large yaw demand cannot be met; thrust and roll must be.
  const double thrust = 0.9 * 4 * 5.57e-6 * 1500 * 1500;
  const Eigen::Vector3d torque(0.05, 0.0, 0.2);
  const Wrench back = m.wrench(inv.speeds(thrust, torque));
  EXPECT_NEAR(back[2], thrust, 1e-6);
  EXPECT_NEAR(back[3], 0.05, 1e-9);
  EXPECT_LT(back[5], 0.2);
  EXPECT_GT(back[5], 0.0);  // yaw reduced, not reversed
  const RotorVector w = inv.speeds(thrust, torque);
  EXPECT_LE(w.maxCoeff(), 1500.0 + 1e-9);
  EXPECT_GE(w.minCoeff(), 0.0);
}

TEST(InverseMixer, RollPitchKeptOverThrustAtFullThrottle) {
  const Airframe a = hummingbird("quad_x");
  const Mixer m(a.rotors);
  const InverseMixer inv(a.rotors);
  // Asking for the maximum thrust plus a roll torque: the roll torque must be delivered in full and
  // thrust reduced just enough.
  const double max_thrust = 4 * 5.57e-6 * 1500 * 1500;
  const Wrench back = m.wrench(inv.speeds(max_thrust, Eigen::Vector3d(0.1, 0.0, 0.0)));
  EXPECT_NEAR(back[3], 0.1, 1e-9);
  EXPECT_LT(back[2], max_thrust);
  // Roll torque 0.1 N m on quad_x needs w^2 of +-d on the two sides, d = 0.1 / (4 C_T L / sqrt 2); at the
  // top the left pair stays at w_max^2 and the right pair drops by 2d: thrust loses 2 * 2d * C_T.
  const double spread = 0.1 / (4.0 * 5.57e-6 * 0.17 / std::sqrt(2.0));
  EXPECT_NEAR(back[2], max_thrust - 4.0 * 5.57e-6 * spread, 1e-6);
}

TEST(InverseMixer, NegativeRequestsClipAtMinimumSpeed) {
  const Airframe a = hummingbird("hexa_x");
  const InverseMixer inv(a.rotors);
  const RotorVector w = inv.speeds(-3.0, Eigen::Vector3d::Zero());
  EXPECT_NEAR(w.maxCoeff(), 0.0, 1e-12);
}

}  // namespace
}  // namespace rotorlab
