// The closed-loop hot loop must not allocate: with logging off, a 10x longer run makes exactly as many
// heap allocations as a short one (all of them are set-up: controller, mixer, table header).
// Replacing the global operator new/delete pair with malloc/free is legal; GCC's heuristic does not see
// that the replacements belong together.
#pragma GCC diagnostic ignored "-Wmismatched-new-delete"
#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <new>

#include "sim/run/simulator.h"
#include "tests/support/test_scenes.h"

namespace {
std::atomic<long> g_allocations{0};
}  // namespace

void* operator new(std::size_t size) {
  ++g_allocations;
  if (void* p = std::malloc(size == 0 ? 1 : size)) return p;
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }

namespace rotorlab {
namespace {

long allocations_for(const std::string& preset, double duration_s) {
  using test::waypoint;
  const Scene s = test::waypoint_scene(preset, {waypoint(0, 0, 0, 0), waypoint(0.2, 1, -1, 1, 2.0)}, duration_s,
                                       Interpolation::kMinimumJerk);
  SimulateOptions o;
  o.log = false;
  const long before = g_allocations.load();
  const SimulationResult r = simulate(s, o);
  EXPECT_FALSE(r.diverged);
  return g_allocations.load() - before;
}

TEST(SimulatorAllocation, HotLoopDoesNotAllocate) {
  for (const std::string preset : {"quad_x", "hexa_plus", "octo_x"}) {
    const long short_run = allocations_for(preset, 0.5);
    EXPECT_GT(short_run, 0) << "the counter counts set-up allocations";
    EXPECT_EQ(short_run, allocations_for(preset, 5.0)) << preset;
  }
}

}  // namespace
}  // namespace rotorlab
