#include "sim/run/simulator.h"

#include <gtest/gtest.h>

#include <cmath>

#include "core/input_error.h"
#include "tests/support/test_scenes.h"

namespace rotorlab {
namespace {

using test::waypoint;

TEST(Simulator, ColumnContract) {
  const std::vector<std::string> expected = {
      "t",  "x",  "y",  "z",  "vx", "vy", "vz", "qw", "qx", "qy", "qz", "roll", "pitch", "yaw", "p", "q", "r",
      "w1", "w2", "w3", "w4", "w1_cmd", "w2_cmd", "w3_cmd", "w4_cmd", "x_ref", "y_ref", "z_ref", "yaw_ref",
      "thrust", "tau_x", "tau_y", "tau_z"};
  EXPECT_EQ(trajectory_columns(4), expected);
  EXPECT_EQ(trajectory_columns(8).size(), expected.size() + 8);
}

TEST(Simulator, LogsAtTheLogPeriodIncludingBothEnds) {
  Scene s = test::waypoint_scene("hexa_x", {waypoint(0, 0, 0, 1)}, 2.0);
  s.initial.position_m = Eigen::Vector3d(0, 0, 1);
  s.simulation.log_period_s = 0.05;
  const SimulationResult r = simulate(s);
  ASSERT_EQ(r.trajectory.rows(), 41u);
  EXPECT_EQ(r.trajectory.columns(), trajectory_columns(6));
  EXPECT_NEAR(r.trajectory.column("t")[40], 2.0, 1e-12);
  // Hovering at the waypoint from hover speed: nothing moves.
  EXPECT_NEAR(r.trajectory.column("z")[40], 1.0, 1e-9);
  EXPECT_NEAR(r.trajectory.column("w6")[40], std::sqrt(0.5 * 9.81 / (6 * 5.57e-6)), 1e-6);
  s.simulation.log_period_s = 0.0;  // every dynamics step
  EXPECT_EQ(simulate(s).trajectory.rows(), 2001u);
  EXPECT_EQ(simulate(s, SimulateOptions{false, {}}).trajectory.rows(), 0u);
}

TEST(Simulator, ControllerOutputIsHeldBetweenTicks) {
  Scene s = test::waypoint_scene("quad_x", {waypoint(0, 0, 0, 0), waypoint(0.05, 1, 0, 0.5)}, 0.2);
  s.simulation.controller_period_s = 0.01;
  s.simulation.log_period_s = 0.001;
  const SimulationResult r = simulate(s);
  const auto& cmd = r.trajectory.column("w1_cmd");
  for (size_t i = 0; i < cmd.size(); ++i) {
    if (i % 10 != 0) {
      EXPECT_EQ(cmd[i], cmd[i - 1]) << i;
    }
  }
  EXPECT_NE(cmd[60], cmd[50]);
}

TEST(Simulator, EulerIntegratorAlsoFlies) {
  Scene s = test::waypoint_scene("quad_plus", {waypoint(0, 0, 0, 0), waypoint(0.5, 1, 1, 1)}, 8.0);
  s.simulation.integrator = IntegratorKind::kEuler;
  s.simulation.dynamics_step_s = 0.0005;
  s.simulation.controller_period_s = 0.001;
  const SimulationResult r = simulate(s);
  ASSERT_FALSE(r.diverged) << r.message;
  const size_t last = r.trajectory.rows() - 1;
  EXPECT_NEAR(r.trajectory.column("x")[last], 1.0, 0.02);
  EXPECT_NEAR(r.trajectory.column("z")[last], 1.0, 0.02);
}

TEST(Simulator, DivergenceStopsWithTimeAndKeepsRows) {
  // Open loop, left rotors at full speed and right ones stopped: a constant roll torque
  // tau = C_T (L / sqrt 2) 2 w_max^2 = 3.013 N m spins the body up at tau / I_xx = 825.5 rad/s^2, so the
  // roll rate passes the 1e3 rad/s runaway limit at t = 1.211 s (plus ~tau_M of motor lag).
  Scene s = test::waypoint_scene("quad_x", {waypoint(0, 0, 0, 0)}, 5.0);
  s.controller = test::controller_spec("{type: open_loop, schedule: [{t: 0, rotor_speeds: [1500, 1500, 0, 0]}]}", s);
  const double alpha = 5.57e-6 * 0.17 / std::sqrt(2.0) * 2 * 1500.0 * 1500.0 / 3.65e-3;
  const SimulationResult r = simulate(s);
  ASSERT_TRUE(r.diverged);
  EXPECT_NEAR(r.diverged_at_s, 1e3 / alpha + 0.005, 0.01);
  EXPECT_NE(r.message.find("diverged at t = "), std::string::npos) << r.message;
  EXPECT_NE(r.message.find("body rate"), std::string::npos) << r.message;
  ASSERT_GT(r.trajectory.rows(), 100u);
  EXPECT_LE(r.trajectory.column("t").back(), r.diverged_at_s);
}

TEST(Simulator, NanInitialStateIsDivergedAtZero) {
  Scene s = test::waypoint_scene("quad_x", {waypoint(0, 0, 0, 0)}, 1.0);
  s.initial.position_m.x() = std::nan("");
  const SimulationResult r = simulate(s);
  EXPECT_TRUE(r.diverged);
  EXPECT_EQ(r.diverged_at_s, 0.0);
  EXPECT_NE(r.message.find("not finite"), std::string::npos);
}

TEST(Simulator, ForceElementPushesTheBody) {
  struct Push : ForceElement {
    const char* name() const override { return "push"; }
    void add_forces(const ForceInput&, ForceAccumulator& acc) const override {
      acc.force_world_N += Eigen::Vector3d(0, 0, 0.5 * 9.81);  // carries the whole weight
    }
  };
  Scene s = test::waypoint_scene("quad_x", {waypoint(0, 0, 0, 0)}, 1.0);
  s.initial.position_m = Eigen::Vector3d(0, 0, 5);
  s.controller = test::controller_spec("{type: open_loop, schedule: [{t: 0, thrust: 0}]}", s);
  SimulateOptions o;
  o.force_elements.push_back(std::make_shared<Push>());
  const SimulationResult r = simulate(s, o);
  // Thrust decays from hover to 0 (impulse g tau/2 per unit mass up), the push cancels gravity.
  EXPECT_NEAR(r.trajectory.column("vz").back(), 9.81 * 0.0025, 1e-4);
}

TEST(Simulator, TooManyRotorsIsInputError) {
  Scene s = test::waypoint_scene("quad_x", {waypoint(0, 0, 0, 0)}, 1.0);
  s.airframe.rotors.resize(kMaxRotors + 1, s.airframe.rotors[0]);
  EXPECT_THROW(simulate(s), InputError);
}

}  // namespace
}  // namespace rotorlab
