#include "sim/loader/controller_registry.h"
#include "sim/run/multirotor_run.h"

#include <gtest/gtest.h>

#include <map>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "tests/support/test_scenes.h"

namespace rotorlab {
namespace {

using test::waypoint;

// Runs to the end, returning the rows logged from here on.
TrajectoryTable finish(MultirotorRun& run) {
  SimulationResult r;
  r.trajectory = run.empty_trajectory();
  while (run.advance(r)) {
  }
  EXPECT_FALSE(r.diverged) << r.message;
  return r.trajectory;
}

Scene step_scene() {
  // Steps 2 s apart: the PID integrators and the motor lag carry state across the snapshot.
  return test::waypoint_scene("hexa_x", {waypoint(0, 0, 0, 1), waypoint(2, 1, 0.5, 1.5), waypoint(4, -1, 1, 1)}, 6.0);
}

TEST(MultirotorRun, SteppingItIsExactlyTheSimulator) {
  const Scene s = step_scene();
  MultirotorRun run(s, {});
  const TrajectoryTable stepped = finish(run);
  const TrajectoryTable whole = simulate(s).trajectory;
  ASSERT_EQ(stepped.rows(), whole.rows());
  for (size_t c = 0; c < whole.columns().size(); ++c) EXPECT_EQ(stepped.column(c), whole.column(c)) << whole.columns()[c];
}

TEST(MultirotorRun, ARestoredSnapshotReplaysTheSameFlightBitForBit) {
  const Scene s = step_scene();
  MultirotorRun run(s, {});
  SimulationResult ignored;
  ignored.trajectory = run.empty_trajectory();
  while (run.time_s() < 2.5 - 1e-9) ASSERT_TRUE(run.advance(ignored));  // mid-manoeuvre, integrators wound up
  const MultirotorRun::Snapshot at_2_5 = run.snapshot();
  const TrajectoryTable first = finish(run);
  run.restore(at_2_5);
  EXPECT_EQ(run.time_s(), static_cast<double>(at_2_5.data.step) * s.simulation.dynamics_step_s);
  const TrajectoryTable second = finish(run);
  ASSERT_EQ(first.rows(), second.rows());
  ASSERT_GT(first.rows(), 300u);
  for (size_t c = 0; c < first.columns().size(); ++c) EXPECT_EQ(first.column(c), second.column(c)) << first.columns()[c];
  // And the restored run is the tail of the uninterrupted one (the controller's memory came back too).
  const TrajectoryTable whole = simulate(s).trajectory;
  const size_t offset = whole.rows() - first.rows();
  for (size_t i = 0; i < first.rows(); i += 50) EXPECT_EQ(first.column("x")[i], whole.column("x")[offset + i]);
}

// Every registered controller type, with the least section it loads from: a snapshot copies it, and the
// restored run flies on exactly as the original.
TEST(MultirotorRun, EveryRegisteredControllerCanBeSnapshotted) {
  const std::map<std::string, std::string> sections = {
      {"open_loop", "{type: open_loop, schedule: [{t: 0, thrust: 4.9}]}"}};
  for (const std::string& type : controller_types()) {
    Scene s = test::waypoint_scene("quad_x", {waypoint(0, 0, 0, 1), waypoint(0.05, 0.2, 0, 1)}, 0.1);
    s.initial.position_m = Eigen::Vector3d(0, 0, 1);
    const auto section = sections.find(type);
    s.controller = test::controller_spec(section != sections.end() ? section->second : "{type: " + type + "}", s);
    MultirotorRun run(s, {});
    SimulationResult ignored;
    ignored.trajectory = run.empty_trajectory();
    for (int k = 0; k < 30; ++k) run.advance(ignored);
    MultirotorRun::Snapshot snap;
    ASSERT_NO_THROW(snap = run.snapshot()) << type;
    for (int k = 0; k < 40; ++k) run.advance(ignored);
    const PlantVector after = run.data().x;
    run.restore(snap);
    for (int k = 0; k < 40; ++k) run.advance(ignored);
    EXPECT_EQ(run.data().x, after) << type;
  }
}

TEST(MultirotorRun, AControllersOwnSignalsAreLoggedAfterTheContractColumns) {
  // pd_hover logs its desired roll and pitch. With step waypoints (no reference velocity or acceleration)
  // and yaw 0, its law gives pitch_d = clamp((kp (x_ref - x) - kd vx) / g, +-max_tilt): computed here
  // from the logged state of the same tick.
  Scene s = test::waypoint_scene("quad_x", {waypoint(0, 0, 0, 1), waypoint(1, 0.3, 0, 1)}, 3.0);
  s.controller = test::controller_spec("{type: pd_hover}", s);
  const TrajectoryTable t = simulate(s).trajectory;
  const std::vector<std::string> contract = trajectory_columns(4);
  ASSERT_EQ(t.columns().size(), contract.size() + 2);
  EXPECT_TRUE(std::equal(contract.begin(), contract.end(), t.columns().begin()));
  EXPECT_EQ(t.columns()[contract.size()], "roll_d");
  EXPECT_EQ(t.columns()[contract.size() + 1], "pitch_d");
  double largest_rad = 0.0;
  for (size_t i = 0; i < t.rows(); ++i) {
    const double ax = 2.0 * (t.column("x_ref")[i] - t.column("x")[i]) - 2.5 * t.column("vx")[i];
    const double yaw = t.column("yaw")[i];
    const double ay = 2.0 * (t.column("y_ref")[i] - t.column("y")[i]) - 2.5 * t.column("vy")[i];
    const double expected = std::clamp((std::cos(yaw) * ax + std::sin(yaw) * ay) / 9.81, -0.4, 0.4);
    ASSERT_NEAR(t.column("pitch_d")[i], expected, 1e-9) << "t = " << t.column("t")[i];
    largest_rad = std::max(largest_rad, std::abs(expected));
  }
  EXPECT_GT(largest_rad, 0.05);  // the step really asked for a tilt
}

// A force element with a discrete state (the time it has been stepped, advanced by update_discrete) and a
// channel logging it: the run keeps the state in its data, logs it after the contract's columns and before
// the controller's own, and a snapshot carries it.
struct SteppedTime final : ForceElement {
  const char* name() const override { return "stepped_time"; }
  void add_forces(const ForceInput&, ForceAccumulator&) const override {}
  Eigen::Index discrete_state_size() const override { return 1; }
  void init_discrete(const ForceInput& in, Eigen::VectorXd& state) const override { state[0] = in.t_s; }
  void update_discrete(const ForceInput&, double h_s, Eigen::VectorXd& state) const override { state[0] += h_s; }
  std::vector<Channel> channels() const override { return {Channel{"stepped_s", "s", ChannelKind::kOther, "test"}}; }
  void log(const ForceInput& in, Eigen::Ref<Eigen::VectorXd> values) const override { values[0] = (*in.state)[0]; }
};

TEST(MultirotorRun, AForceElementsStateIsSteppedLoggedAndSnapshotted) {
  Scene s = test::waypoint_scene("quad_x", {waypoint(0, 0, 0, 1), waypoint(1, 0.3, 0, 1)}, 2.0);
  s.controller = test::controller_spec("{type: pd_hover}", s);
  SimulateOptions options;
  options.force_elements.push_back(std::make_shared<SteppedTime>());
  MultirotorRun run(s, options);
  SimulationResult r;
  r.trajectory = run.empty_trajectory();
  const std::vector<std::string> contract = trajectory_columns(4);
  ASSERT_EQ(r.trajectory.columns().size(), contract.size() + 3);
  EXPECT_EQ(r.trajectory.columns()[contract.size()], "stepped_s");
  EXPECT_EQ(r.trajectory.columns()[contract.size() + 1], "roll_d");
  while (run.time_s() < 1.0 - 1e-9) ASSERT_TRUE(run.advance(r));
  const MultirotorRun::Snapshot at_1 = run.snapshot();
  EXPECT_NEAR(at_1.data.element_states.back()[0], 1.0, 1e-12);
  while (run.advance(r)) {
  }
  const std::vector<double>& t = r.trajectory.column("t");
  const std::vector<double>& stepped = r.trajectory.column("stepped_s");
  ASSERT_GT(t.size(), 150u);
  for (size_t i = 0; i < t.size(); ++i) ASSERT_NEAR(stepped[i], t[i], 1e-9) << i;  // 2000 sums of 1 ms
  run.restore(at_1);
  EXPECT_NEAR(run.data().element_states.back()[0], 1.0, 1e-12);
}

}  // namespace
}  // namespace rotorlab
