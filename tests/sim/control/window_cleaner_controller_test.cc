// Tests the window-cleaner controller (sim/control/window_cleaner_controller.h) on the shipped scene: once the
// roller touches the glass it stays on it, the normal force holds within 10 % of the command while the
// vehicle sweeps at 0.3 m/s, and the roller turns with the contact speed (angle = distance / radius).
#include "sim/control/window_cleaner_controller.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "sim/loader/load_scene.h"
#include "sim/run/simulator.h"

namespace rotorlab {
namespace {

TEST(WindowCleaner, PressesTheRollerWithTheCommandedForceWhileSweeping) {
  const Scene s = load_scene(std::string(ROTORLAB_SOURCE_DIR) + "/scenes/window_cleaner.yaml");
  const SimulationResult r = simulate(s);
  ASSERT_FALSE(r.diverged) << r.message;
  const TrajectoryTable& t = r.trajectory;
  const auto& time = t.column("t");
  const auto& on = t.column("c_roller_on");
  const auto& fn = t.column("c_roller_fn");
  const auto& command = t.column("press_force_cmd");
  const auto& y_ref = t.column("y_ref");
  const auto& z_ref = t.column("z_ref");
  double lo = 1e9, hi = -1e9;
  size_t sweeping = 0;
  for (size_t i = 1; i + 1 < t.rows(); ++i) {
    if (time[i] < 4.5) continue;  // pressing from 3 s; in contact from about 3.9 s
    ASSERT_EQ(on[i], 1.0) << "lost the glass at t = " << time[i];
    // Sweeping: the reference moves along y (0.3 m/s) and not in z (the raster's steps up are not sweeps).
    const bool sweep = std::abs(y_ref[i + 1] - y_ref[i - 1]) > 0.005 && z_ref[i + 1] == z_ref[i - 1];
    if (!sweep) continue;
    ++sweeping;
    lo = std::min(lo, fn[i] / command[i]);
    hi = std::max(hi, fn[i] / command[i]);
  }
  EXPECT_GT(sweeping, 1500u);  // three sweeps of 6.7 s at 100 rows/s
  EXPECT_GT(lo, 0.9);
  EXPECT_LT(hi, 1.1);
  std::printf("normal force while sweeping: %.3f .. %.3f of the command\n", lo, hi);
}

TEST(WindowCleaner, TheRollerTurnsWithTheContactSpeed) {
  const Scene s = load_scene(std::string(ROTORLAB_SOURCE_DIR) + "/scenes/window_cleaner.yaml");
  const SimulationResult r = simulate(s);
  const TrajectoryTable& t = r.trajectory;
  // The first sweep, t = 5 s .. 11 s, along +y on the glass (normal -x): rolling without slip turns the
  // roller about its (vertical) axis by -distance / radius (v = r w (axis x n) = r w (z x -x) = -r w y).
  const size_t a = 500, b = 1100;
  const double distance = t.column("y")[b] - t.column("y")[a];
  const double turned = t.column("c_roller_roll")[b] - t.column("c_roller_roll")[a];
  ASSERT_GT(distance, 1.5);
  EXPECT_NEAR(turned, -distance / 0.025, 0.01 * distance / 0.025);
}

}  // namespace
}  // namespace rotorlab
