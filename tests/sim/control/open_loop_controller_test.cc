#include "sim/control/open_loop_controller.h"

#include <gtest/gtest.h>

#include <cmath>

#include "core/input_error.h"
#include "sim/run/simulator.h"
#include "tests/support/test_scenes.h"

namespace rotorlab {
namespace {

Scene open_loop_scene(const std::string& schedule_yaml, double duration_s) {
  Scene s = test::waypoint_scene("quad_x", {test::waypoint(0, 0, 0, 0)}, duration_s);
  s.initial.position_m = Eigen::Vector3d(0, 0, 10);
  s.controller = test::controller_spec("type: open_loop\nschedule:\n" + schedule_yaml, s);
  return s;
}

TEST(OpenLoop, HoverThrustHoldsThenZeroThrustFallsFreely) {
  // 0-1 s: thrust m g (hover); from 1 s: no thrust. Motors start at hover speed and decay with
  // tau_M = 5 ms, so the fall is free fall delayed by ~tau_M/2 in the thrust integral.
  const Scene s = open_loop_scene("  - {t: 0, thrust: 4.905, torque: [0, 0, 0]}\n  - {t: 1, thrust: 0}\n", 2.0);
  const SimulationResult r = simulate(s);
  ASSERT_FALSE(r.diverged) << r.message;
  const TrajectoryTable& t = r.trajectory;
  EXPECT_NEAR(t.column("z")[100], 10.0, 1e-9);  // t = 1 s
  EXPECT_NEAR(t.column("thrust")[100], 0.0, 1e-12);
  EXPECT_NEAR(t.column("thrust")[99], 4.905, 1e-12);
  // Thrust decays as e^{-2t/tau}: its impulse per unit mass is g tau/2, so v(2) = -g (1 - tau/2).
  EXPECT_NEAR(t.column("vz")[200], -9.81 * (1.0 - 0.0025), 1e-4);
  EXPECT_NEAR(t.column("x")[200], 0.0, 1e-9);
}

TEST(OpenLoop, RotorSpeedScheduleRollsTheQuad) {
  // quad_x: rotors 1, 2 on +y, 3, 4 on -y. Faster 1, 2 -> positive roll torque.
  const Scene s = open_loop_scene("  - {t: 0, rotor_speeds: [480, 480, 460, 460]}\n", 0.2);
  const SimulationResult r = simulate(s);
  const TrajectoryTable& t = r.trajectory;
  const size_t last = t.rows() - 1;
  EXPECT_GT(t.column("tau_x")[last], 0.0);
  EXPECT_GT(t.column("roll")[last], 0.0);
  EXPECT_EQ(t.column("w1_cmd")[last], 480.0);
  EXPECT_EQ(t.column("w4_cmd")[last], 460.0);
  // Logged torque is what H gives for these speeds: C_T L/sqrt2 * (2*480^2 - 2*460^2).
  EXPECT_NEAR(t.column("tau_x")[last], 5.57e-6 * 0.17 / std::sqrt(2.0) * 2 * (480.0 * 480 - 460.0 * 460), 1e-12);
}

TEST(OpenLoop, BadSchedulesAreInputErrors) {
  const auto make = [](const std::string& yaml) { return simulate(open_loop_scene(yaml, 0.1)); };
  EXPECT_THROW(make("  - {t: 0, rotor_speeds: [1, 2, 3]}\n"), InputError);          // 3 of 4
  EXPECT_THROW(make("  - {t: 1, thrust: 1}\n  - {t: 0.5, thrust: 2}\n"), InputError);  // times
  EXPECT_THROW(make("  - {t: 0, thrust: 1, rotor_speeds: [1, 1, 1, 1]}\n"), InputError);
  try {
    make("  - {t: 0, thrus: 1}\n");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("did you mean 'thrust'"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace rotorlab
