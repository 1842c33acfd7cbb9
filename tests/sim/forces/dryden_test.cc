// Tests sim/forces/dryden.{h,cc}: the samples' variance and correlation against MIL-F-8785C's spectra, within
// the sampling error (estimated from independent batches of one long run), at a coarse and a fine step.
#include "sim/forces/dryden.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace rotorlab {
namespace {

DrydenConfig config(double length_factor = 1.0) {
  DrydenConfig c;
  c.enabled = true;
  c.sigma_m_s = {1.5, 1.0, 0.7};
  c.length_scale_m = Eigen::Vector3d(6.0, 4.0, 2.0) * length_factor;
  c.airspeed_m_s = 2.0;  // T = L / V = 3, 2, 1 s
  c.seed = 7;
  return c;
}

// Normalised autocorrelations of the spectra at lag tau (xi = V tau, T = L / V):
//   u: exp(-tau / T)    v, w: (1 - tau / (2 T)) exp(-tau / T)
double rho_u(double tau, double T) { return std::exp(-tau / T); }
double rho_vw(double tau, double T) { return (1.0 - tau / (2.0 * T)) * std::exp(-tau / T); }

struct Estimate {
  double mean, standard_error;
};

// E[y_i y_(i+lag)] / sigma^2 (the process has zero mean) in each of `batches` batches: mean and error.
Estimate correlation(const std::vector<double>& y, size_t lag, double sigma, int batches) {
  const size_t n = y.size() / static_cast<size_t>(batches);
  std::vector<double> per_batch;
  for (int b = 0; b < batches; ++b) {
    double sum = 0.0;
    const size_t first = static_cast<size_t>(b) * n;
    for (size_t i = first; i + lag < first + n; ++i) sum += y[i] * y[i + lag];
    per_batch.push_back(sum / static_cast<double>(n - lag) / (sigma * sigma));
  }
  double mean = 0.0, var = 0.0;
  for (double v : per_batch) mean += v / batches;
  for (double v : per_batch) var += (v - mean) * (v - mean) / (batches - 1);
  return {mean, std::sqrt(var / batches)};
}

void expect_spectra(const DrydenConfig& c, double h_s, size_t steps) {
  const DrydenTurbulence turbulence(c);
  Eigen::VectorXd x(DrydenTurbulence::kStateSize);
  turbulence.init(x);
  std::vector<double> u, v, w;
  for (size_t k = 0; k < steps; ++k) {
    turbulence.step(h_s, x);
    const Eigen::Vector3d g = turbulence.velocity_m_s(x);
    u.push_back(g.x());
    v.push_back(g.y());
    w.push_back(g.z());
  }
  const Eigen::Vector3d T = c.length_scale_m / c.airspeed_m_s;
  const int batches = 40;
  const auto check = [&](const std::vector<double>& y, double sigma, double tau, double expected, const char* what) {
    const size_t lag = static_cast<size_t>(std::lround(tau / h_s));
    const Estimate e = correlation(y, lag, sigma, batches);
    EXPECT_LT(e.standard_error, 0.015) << what;  // the run is long enough for the check to mean something
    EXPECT_NEAR(e.mean, expected, 4.0 * e.standard_error) << what << " at h = " << h_s << ", tau = " << tau;
  };
  check(u, c.sigma_m_s[0], 0.0, 1.0, "u variance / sigma_u^2");
  check(v, c.sigma_m_s[1], 0.0, 1.0, "v variance / sigma_v^2");
  check(w, c.sigma_m_s[2], 0.0, 1.0, "w variance / sigma_w^2");
  // At one scale length of travel (tau = T): e^-1 for u, e^-1 / 2 for v and w; v crosses zero at 2 T.
  check(u, c.sigma_m_s[0], T[0], rho_u(T[0], T[0]), "u correlation at L_u");
  check(v, c.sigma_m_s[1], T[1], rho_vw(T[1], T[1]), "v correlation at L_v");
  check(w, c.sigma_m_s[2], T[2], rho_vw(T[2], T[2]), "w correlation at L_w");
  check(v, c.sigma_m_s[1], 2 * T[1], 0.0, "v correlation at 2 L_v");
  check(u, c.sigma_m_s[0], 0.5 * T[0], rho_u(0.5 * T[0], T[0]), "u correlation at L_u / 2");
  check(w, c.sigma_m_s[2], 0.5 * T[2], rho_vw(0.5 * T[2], T[2]), "w correlation at L_w / 2");
}

// T = 3, 2, 1 s sampled every 0.1 s (the exact discretisation holds at any step), 40000 T_u in all.
TEST(Dryden, VarianceAndCorrelationMatchTheSpectraAtACoarseStep) { expect_spectra(config(), 0.1, 1'200'000); }

// T = 0.3, 0.2, 0.1 s sampled every 2 ms, 13000 T_u in all.
TEST(Dryden, VarianceAndCorrelationMatchTheSpectraAtAFineStep) { expect_spectra(config(0.1), 0.002, 2'000'000); }

TEST(Dryden, TheSeedGivesTheSameGustsAndTheStateIsAllThereIs) {
  const DrydenTurbulence a(config());
  Eigen::VectorXd x(DrydenTurbulence::kStateSize), y(DrydenTurbulence::kStateSize);
  a.init(x);
  for (int k = 0; k < 1000; ++k) a.step(0.001, x);
  y = x;  // a snapshot
  for (int k = 0; k < 500; ++k) a.step(0.001, x);
  for (int k = 0; k < 500; ++k) a.step(0.001, y);
  EXPECT_EQ(x, y);
  DrydenConfig other = config();
  other.seed = 8;
  Eigen::VectorXd z(DrydenTurbulence::kStateSize);
  DrydenTurbulence(other).init(z);
  Eigen::VectorXd x0(DrydenTurbulence::kStateSize);
  a.init(x0);
  EXPECT_NE(x0.tail<5>(), z.tail<5>());
}

TEST(Dryden, TheKeptStepCoefficientsAreTheComputedOnes) {
  // Built for the dynamics step (coefficients kept) or not (computed each step): the same numbers.
  const DrydenTurbulence kept(config(), 0.001), computed(config());
  Eigen::VectorXd x(DrydenTurbulence::kStateSize), y(DrydenTurbulence::kStateSize);
  kept.init(x);
  computed.init(y);
  for (int k = 0; k < 200; ++k) {
    kept.step(0.001, x);
    computed.step(0.001, y);
  }
  EXPECT_EQ(x, y);
  kept.step(0.004, x);  // another step size still works
  computed.step(0.004, y);
  EXPECT_EQ(x, y);
}

TEST(Dryden, CounterNormalIsStandard) {
  // Mean 0, variance 1 and kurtosis 3 over 400k draws (standard errors 0.0016, 0.0022, 0.0077).
  double m1 = 0, m2 = 0, m4 = 0;
  const int n = 400000;
  for (int k = 0; k < n; ++k) {
    const double z = counter_normal(3, static_cast<std::uint64_t>(k / 5), static_cast<unsigned>(k % 5));
    m1 += z / n;
    m2 += z * z / n;
    m4 += z * z * z * z / n;
  }
  EXPECT_NEAR(m1, 0.0, 0.007);
  EXPECT_NEAR(m2, 1.0, 0.009);
  EXPECT_NEAR(m4, 3.0, 0.04);
}

}  // namespace
}  // namespace rotorlab
