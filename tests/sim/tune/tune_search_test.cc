// The tuner's 1-D search on functions with known answers.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "sim/tune/tune_search.h"

namespace rotorlab {
namespace {

Probe measured(double v) { return {Probe::kMeasured, v}; }

TEST(TuneSearch, IdealLoopIsHitInOneStep) {
  // t63 = 0.6 / x: the first secant step (slope -1) lands on x = 3 for target 0.2.
  const SearchResult r = search_scale([](double x) { return measured(0.6 / x); }, 0.2, 1.0);
  EXPECT_TRUE(r.converged);
  EXPECT_NEAR(r.x, 3.0, 3.0 * 0.02);
  EXPECT_EQ(r.evaluations, 2);
}

TEST(TuneSearch, CurvedResponseConverges) {
  // f = 0.05 + 1 / sqrt(x), target 0.3 -> x = 16.
  const SearchResult r = search_scale([](double x) { return measured(0.05 + 1.0 / std::sqrt(x)); }, 0.3, 1.0);
  EXPECT_TRUE(r.converged);
  EXPECT_NEAR(0.05 + 1.0 / std::sqrt(r.x), 0.3, 0.3 * 0.02);
  EXPECT_LE(r.evaluations, 8);
}

TEST(TuneSearch, UnmeasuredAndDivergedRegionsAreStepsAway) {
  // Below x = 0.5 nothing reaches 63 %; above 8 it diverges; in between f = 1/x. Target 0.25 -> x = 4.
  auto f = [](double x) {
    if (x < 0.5) return Probe{Probe::kTooSlow, 0.0};
    if (x > 8.0) return Probe{Probe::kTooFast, 0.0};
    return measured(1.0 / x);
  };
  for (double x0 : {0.01, 100.0}) {
    const SearchResult r = search_scale(f, 0.25, x0);
    EXPECT_TRUE(r.converged) << "from " << x0;
    EXPECT_NEAR(r.x, 4.0, 0.1) << "from " << x0;
  }
}

TEST(TuneSearch, UnreachableTargetReportsTheClosest) {
  // A saturating loop: never faster than 0.3 s.
  SearchOptions o;
  o.x_max = 30.0;
  const SearchResult r = search_scale([](double x) { return measured(std::max(1.0 / x, 0.3)); }, 0.2, 1.0, o);
  EXPECT_FALSE(r.converged);
  EXPECT_TRUE(r.measured);
  EXPECT_NEAR(r.value, 0.3, 1e-9);
  EXPECT_LE(r.evaluations, o.max_evaluations);
}

}  // namespace
}  // namespace rotorlab
