#include "sim/dynamics/motor.h"

#include <gtest/gtest.h>

#include <cmath>

#include "sim/dynamics/integrator.h"
#include "tests/support/test_scenes.h"

namespace rotorlab {
namespace {

TEST(Motor, StepReaches63PercentAtTheTimeConstant) {
  const Airframe a = test::hummingbird("quad_x");
  const MotorBank motors(a.rotors, 0.005);
  RotorVector w = RotorVector::Zero(4);
  const RotorVector cmd = motors.saturate(RotorVector::Constant(4, 1000.0));
  const auto f = [&](double, const RotorVector& x, RotorVector& d) { d = motors.derivative(x, cmd); };
  const double h = 1e-5;
  for (int k = 0; k < 500; ++k) rk4_step(f, k * h, h, w);  // 5 ms = tau_M
  for (int i = 0; i < 4; ++i) EXPECT_NEAR(w[i], 1000.0 * (1.0 - std::exp(-1.0)), 1e-6);
  EXPECT_NEAR(w[0] / 1000.0, 0.632, 5e-4);
}

TEST(Motor, CommandsAreSaturated) {
  Airframe a = test::hummingbird("quad_x");
  a.rotors[1].min_speed_rad_s = 100.0;
  const MotorBank motors(a.rotors, 0.005);
  RotorVector cmd(4);
  cmd << 2000.0, 50.0, -10.0, 700.0;
  const RotorVector s = motors.saturate(cmd);
  EXPECT_EQ(s[0], 1500.0);
  EXPECT_EQ(s[1], 100.0);
  EXPECT_EQ(s[2], 0.0);
  EXPECT_EQ(s[3], 700.0);
}

TEST(Motor, ZeroTimeConstantIsIdeal) {
  const Airframe a = test::hummingbird("quad_x");
  EXPECT_TRUE(MotorBank(a.rotors, 0.0).ideal());
  EXPECT_FALSE(MotorBank(a.rotors, 0.005).ideal());
}

}  // namespace
}  // namespace rotorlab
