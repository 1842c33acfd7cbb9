// The flight checks reach the HUD: each finding a row from the time it happens, labelled by its rule.
#include "app/render_setup.h"

#include <gtest/gtest.h>

namespace rotorlab {
namespace {

TEST(RenderSetup, FlightCheckFindingsBecomeHudWarningsFromTheirTime) {
  // Falls from 1 m and touches the floor at 3 s at 7.07 m/s (faster than the 2 m/s crash rule), after a
  // gentle touch at 1 s at 0.3 m/s (no finding).
  TrajectoryTable t({"t", "x", "y", "z", "touchdown_speed"});
  t.append({0.0, 0, 0, 1.0, 0.0});
  t.append({1.0, 0, 0, 0.06, 0.3});
  t.append({3.0, 0, 0, 0.06, 7.07});
  t.append({4.0, 0, 0, 0.06, 7.07});
  Scene scene;
  const std::vector<HudWarning> rows = hud_warnings(&scene, t);
  ASSERT_EQ(rows.size(), 1u);
  EXPECT_DOUBLE_EQ(rows[0].t_s, 3.0);
  EXPECT_EQ(rows[0].label, "crashed");
  EXPECT_EQ(rows[0].value, "7.1 m/s");
  // Under the floor (z = -0.12 m at 2 s, beyond the 5 cm tolerance) without contact columns.
  TrajectoryTable sunk({"t", "x", "y", "z"});
  sunk.append({0.0, 0, 0, 1.0});
  sunk.append({2.0, 0, 0, -0.12});
  const std::vector<HudWarning> below = hud_warnings(&scene, sunk);
  ASSERT_EQ(below.size(), 1u);
  EXPECT_DOUBLE_EQ(below[0].t_s, 2.0);
  EXPECT_EQ(below[0].label, "below floor");
  EXPECT_EQ(below[0].value, "-0.12 m");
  EXPECT_TRUE(hud_warnings(nullptr, t).empty()) << "no scene: nothing to check against";
}

}  // namespace
}  // namespace rotorlab
