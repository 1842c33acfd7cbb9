// The tuner's inner-loop step experiments against the loops' physics: with ideal motors the rate loop
// alpha = kp (w_d - w) is first order (t63 = 1/kp), and the attitude loop around it is the two-pole loop
// s^2 + k_r s + k_r k_a, whose step response is worked here from its poles.
#include <gtest/gtest.h>

#include <cmath>

#include "sim/control/loop_step_controller.h"
#include "sim/run/simulator.h"
#include "tests/support/test_scenes.h"

namespace rotorlab {
namespace {

// Time after t_step at which column `name` first reaches 63.2 % of `size` (linear between rows).
double t63(const TrajectoryTable& table, const std::string& name, double t_step, double size) {
  const std::vector<double>& t = table.column("t");
  const std::vector<double>& y = table.column(name);
  const double level = (1.0 - std::exp(-1.0)) * size;
  for (size_t k = 1; k < t.size(); ++k) {
    if (t[k] > t_step && y[k] >= level) return t[k - 1] + (level - y[k - 1]) / (y[k] - y[k - 1]) * (t[k] - t[k - 1]) - t_step;
  }
  return -1;
}

TrajectoryTable run(const CascadePidConfig& config, const LoopStep& step, double duration_s) {
  Scene s = test::waypoint_scene("quad_x", {test::waypoint(0, 0, 0, 1)}, duration_s);
  s.initial.position_m = Eigen::Vector3d(0, 0, 1);
  s.airframe.motor_time_constant_s = 0.0;  // ideal motors: the loops are exactly the linear ones
  s.simulation.log_period_s = 0.0;
  s.controller.make = [config, step](const Scene& sc) { return std::make_unique<LoopStepController>(sc.airframe, config, step); };
  const SimulationResult r = simulate(s);
  EXPECT_FALSE(r.diverged) << r.message;
  return r.trajectory;
}

TEST(LoopStepController, RateStepIsFirstOrder) {
  CascadePidConfig c = default_cascade_pid_config();
  c.rate.kp = Eigen::Vector3d(20.0, 20.0, 12.0);
  LoopStep step{StepLoop::kRate, 1, 0.2, 0.5};
  const TrajectoryTable table = run(c, step, 0.6);
  ASSERT_TRUE(table.has("q_ref"));
  EXPECT_EQ(table.column("q_ref").front(), 0.0);
  EXPECT_EQ(table.column("q_ref").back(), 0.5);
  // 1/kp = 50 ms; the 1 ms controller hold adds about half a period.
  EXPECT_NEAR(t63(table, "q", 0.2, 0.5), 0.05, 0.05 * 0.03);
  // The other axes stay still, and the height is held by m g / cos(tilt).
  EXPECT_NEAR(table.column("p").back(), 0.0, 1e-6);
  EXPECT_NEAR(table.column("z").back(), 1.0, 0.01);
}

TEST(LoopStepController, AttitudeStepIsTheTwoPoleLoop) {
  CascadePidConfig c = default_cascade_pid_config();
  const double k_r = 120.0, k_a = 10.0;
  c.rate.kp = Eigen::Vector3d(k_r, k_r, 12.0);
  c.attitude.kp = Eigen::Vector3d(k_a, k_a, 3.0);
  const double size = 0.1;
  const TrajectoryTable table = run(c, LoopStep{StepLoop::kAttitude, 0, 0.2, size}, 1.0);
  ASSERT_TRUE(table.has("roll_ref"));
  // Poles of s^2 + k_r s + k_r k_a; y(t) = 1 - (p2 e^-p1 t - p1 e^-p2 t)/(p2 - p1), 63 % time by bisection.
  const double d = std::sqrt(k_r * k_r - 4 * k_r * k_a), p1 = (k_r - d) / 2, p2 = (k_r + d) / 2;
  double lo = 0, hi = 1;
  for (int i = 0; i < 60; ++i) {
    const double m = (lo + hi) / 2;
    ((p2 * std::exp(-p1 * m) - p1 * std::exp(-p2 * m)) / (p2 - p1) > std::exp(-1.0) ? lo : hi) = m;
  }
  EXPECT_NEAR(t63(table, "roll", 0.2, size), lo, 0.03 * lo);
}

TEST(LoopStepController, ChannelsNameTheSteppedState) {
  EXPECT_EQ(loop_step_channel({StepLoop::kRate, 2, 0, 0}), "r");
  EXPECT_EQ(loop_step_channel({StepLoop::kAttitude, 1, 0, 0}), "pitch");
  EXPECT_EQ(loop_step_channel({StepLoop::kVelocity, 0, 0, 0}), "vx");
}

}  // namespace
}  // namespace rotorlab
