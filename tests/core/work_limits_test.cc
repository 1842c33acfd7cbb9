// Work limits (core/work_limits.h) as step_grid applies them: counts worked out by hand from the config.
#include "core/work_limits.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>

#include "core/input_error.h"
#include "sim/run/simulator.h"

namespace rotorlab {
namespace {

SimulationConfig config(double duration_s, double step_s, double log_period_s) {
  SimulationConfig c;
  c.duration_s = duration_s;
  c.dynamics_step_s = step_s;
  c.controller_period_s = step_s;
  c.log_period_s = log_period_s;
  return c;
}

std::string error_of(const SimulationConfig& c) {
  try {
    step_grid(c, "S:3");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(WorkLimits, StepsRowsAndOneRowRunsAreRefusedNamingTheCountAndTheLimit) {
  restore_default_work_limits();
  // 200 s / 1 us = 2e8 steps > 1e8.
  EXPECT_EQ(error_of(config(200, 1e-6, 0.01)).rfind("S:3: 200000000 dynamics steps", 0), 0u) << error_of(config(200, 1e-6, 0.01));
  EXPECT_NE(error_of(config(200, 1e-6, 0.01)).find("limit of 1e+08"), std::string::npos);
  // 50 s / 1 us = 5e7 steps, every one logged: 5e7 + 1 rows > 1e7.
  EXPECT_NE(error_of(config(50, 1e-6, 0)).find("50000001 logged rows"), std::string::npos) << error_of(config(50, 1e-6, 0));
  EXPECT_NE(error_of(config(1, 1e-3, 2)).find("only the row at t = 0"), std::string::npos);
  EXPECT_NE(error_of(config(1, 1e-300, 0.01)).find("dynamics steps"), std::string::npos);
  EXPECT_EQ(error_of(config(1, 1e-3, 0.01)), "");
  const StepGrid g = step_grid(config(1, 1e-3, 0.01));
  EXPECT_EQ(g.total_steps, 1000);
  EXPECT_EQ(g.log_every, 10);
}

TEST(WorkLimits, NoLimitsLiftsThemButNotPastWhatACountHolds) {
  lift_work_limits();
  const StepGrid g = step_grid(config(200, 1e-6, 0.01));  // only the grid: nothing is simulated
  EXPECT_EQ(g.total_steps, 200000000);
  // 1 s / 1e-300 s = 1e300 steps: no integer holds it, limits or not.
  EXPECT_NE(error_of(config(1, 1e-300, 0.01)).find("exceed the limit of"), std::string::npos);
  EXPECT_THROW(checked_count("x", std::numeric_limits<double>::quiet_NaN(), kMaxCount, "things"), InputError);
  EXPECT_THROW(checked_count("x", std::numeric_limits<double>::infinity(), kMaxCount, "things"), InputError);
  EXPECT_THROW(checked_count("x", -1.0, kMaxCount, "things"), InputError);
  restore_default_work_limits();
}

}  // namespace
}  // namespace rotorlab
