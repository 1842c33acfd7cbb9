// The Gauss-Markov step against the process's closed-form statistics (Brown and Hwang, section 2.9):
// steady-state variance sigma^2 and autocorrelation exp(-lag / tau), each within a bound computed from
// the sample size.
#include "sim/sensors/gauss_markov.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <vector>

#include "sim/forces/dryden.h"

namespace rotorlab {
namespace {

TEST(GaussMarkov, ALongSampleHasTheSteadyStateVarianceAndTheExponentialAutocorrelation) {
  const GaussMarkovConfig c{0.7, 2.0};
  const double dt = 0.2, phi = std::exp(-dt / c.time_constant_s);
  const int n = 400000, lag = 10;  // lag * dt = tau
  std::vector<double> b(n);
  b[0] = c.sigma * counter_normal(3, 0, 0);
  for (int k = 1; k < n; ++k) b[k] = gauss_markov_step(c, b[k - 1], dt, counter_normal(3, k, 0));
  double mean = 0.0;
  for (double x : b) mean += x / n;
  double var = 0.0, cov = 0.0;
  for (int k = 0; k < n; ++k) var += (b[k] - mean) * (b[k] - mean) / n;
  for (int k = 0; k + lag < n; ++k) cov += (b[k] - mean) * (b[k + lag] - mean) / (n - lag);
  // An AR(1) sample's variance has standard error sigma^2 sqrt(2 (1 + phi^2) / ((1 - phi^2) n)); the lag-L
  // autocorrelation Bartlett's ((1 + phi^2)(1 - phi^2L) / (1 - phi^2) - 2 L phi^2L) / n. Four of each.
  const double p2 = phi * phi, p2l = std::pow(phi, 2 * lag);
  const double se_var = c.sigma * c.sigma * std::sqrt(2.0 * (1.0 + p2) / ((1.0 - p2) * n));
  const double se_rho = std::sqrt(((1.0 + p2) * (1.0 - p2l) / (1.0 - p2) - 2.0 * lag * p2l) / n);
  EXPECT_NEAR(var, c.sigma * c.sigma, 4.0 * se_var);
  EXPECT_NEAR(cov / var, std::exp(-1.0), 4.0 * se_rho);
  RecordProperty("variance_relative_error", std::to_string(var / (c.sigma * c.sigma) - 1.0));
}

// The discretisation is exact: two half steps have the statistics of one whole step (in variance: the
// mean decays by phi, the added variance is sigma^2 (1 - phi^2)).
TEST(GaussMarkov, ZeroNoiseDecaysByExpOfMinusDtOverTau) {
  const GaussMarkovConfig c{1.0, 5.0};
  EXPECT_NEAR(gauss_markov_step(c, 2.0, 1.0, 0.0), 2.0 * std::exp(-0.2), 1e-15);
  EXPECT_NEAR(gauss_markov_step(c, 0.0, 1.0, 1.0), std::sqrt(1.0 - std::exp(-0.4)), 1e-15);
  EXPECT_EQ(gauss_markov_step(c, 1.5, 0.0, 1.0), 1.5);
}

// The process as the sensors sample it, at uneven times and from a start long after t = 0: across many
// independent processes its first sample already has the steady-state variance sigma^2 (the statistics do
// not depend on when a run starts), and two samples 2 s apart correlate by exp(-2 s / tau) whatever the
// steps between them. Standard errors: sigma^2 sqrt(2 / n) for a variance, (1 - rho^2) / sqrt(n) for a
// correlation of n normal pairs; four of each.
TEST(GaussMarkovProcess, SampledUnevenlyItIsStationaryFromItsFirstSample) {
  const GaussMarkovConfig c{1.5, 4.0};
  const int n = 100000;
  const double times_s[] = {37.0, 37.5, 39.0};  // steps of 0.5 s and 1.5 s: 2 s from the first to the last
  double sum_first2 = 0.0, sum_last2 = 0.0, sum_cross = 0.0;
  for (int run = 0; run < n; ++run) {
    GaussMarkovProcess p(c);
    double b[3];
    for (int k = 0; k < 3; ++k) b[k] = p.sample(times_s[k], counter_normal(static_cast<std::uint64_t>(run) + 1, k, 0));
    EXPECT_EQ(p.value(), b[2]);
    sum_first2 += b[0] * b[0];
    sum_last2 += b[2] * b[2];
    sum_cross += b[0] * b[2];
  }
  const double var = c.sigma * c.sigma, rho = std::exp(-2.0 / c.time_constant_s);
  EXPECT_NEAR(sum_first2 / n, var, 4.0 * var * std::sqrt(2.0 / n));
  EXPECT_NEAR(sum_last2 / n, var, 4.0 * var * std::sqrt(2.0 / n));
  EXPECT_NEAR(sum_cross / std::sqrt(sum_first2 * sum_last2), rho, 4.0 * (1.0 - rho * rho) / std::sqrt(n));
}

}  // namespace
}  // namespace rotorlab
