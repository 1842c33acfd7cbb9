#include "sim/loader/controller_registry.h"

#include <gtest/gtest.h>

#include <algorithm>

#include "core/input_error.h"
#include "sim/control/cascade_pid_controller.h"
#include "sim/run/simulator.h"
#include "tests/support/test_scenes.h"

namespace rotorlab {
namespace {

TEST(ControllerRegistry, ListsTheShippedControllers) {
  const auto types = controller_types();
  EXPECT_EQ(types.front(), "cascade_pid");
  EXPECT_NE(std::find(types.begin(), types.end(), "open_loop"), types.end());
  EXPECT_NE(std::find(types.begin(), types.end(), "pd_hover"), types.end());
}

TEST(ControllerRegistry, DefaultIsCascadePid) {
  const Scene s = test::waypoint_scene("quad_x", {test::waypoint(0, 0, 0, 1)}, 1.0);
  EXPECT_NE(dynamic_cast<CascadePidController*>(make_controller(s).get()), nullptr);
}

TEST(ControllerRegistry, UnknownTypeSuggestsClosest) {
  Scene s = test::waypoint_scene("quad_x", {test::waypoint(0, 0, 0, 1)}, 1.0);
  try {
    test::controller_spec("type: cascade_pdi\n", s);
    FAIL();
  } catch (const InputError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("test.yaml:1: field 'controller.type'"), std::string::npos) << m;
    EXPECT_NE(m.find("did you mean 'cascade_pid'"), std::string::npos) << m;
  }
}

TEST(ControllerRegistry, ExampleStudentControllerHovers) {
  Scene s = test::waypoint_scene("quad_x", {test::waypoint(0, 0, 0, 1), test::waypoint(1, 1, -1, 2, 0.5)}, 9.0);
  s.controller = test::controller_spec("{type: pd_hover, kp_position: 2.0}", s);
  const SimulationResult r = simulate(s);
  ASSERT_FALSE(r.diverged) << r.message;
  const TrajectoryTable& t = r.trajectory;
  const size_t last = t.rows() - 1;
  EXPECT_NEAR(t.column("x")[last], 1.0, 0.05);
  EXPECT_NEAR(t.column("y")[last], -1.0, 0.05);
  EXPECT_NEAR(t.column("z")[last], 2.0, 0.05);
  EXPECT_NEAR(t.column("yaw")[last], 0.5, 0.05);
  EXPECT_THROW(test::controller_spec("{type: pd_hover, kp_postion: 2.0}", s), InputError);
}

}  // namespace
}  // namespace rotorlab
