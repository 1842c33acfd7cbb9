#include "sim/forces/dryden.h"

#include <algorithm>
#include <cmath>

namespace rotorlab {
namespace {

constexpr double kPi = 3.14159265358979323846;

std::uint64_t splitmix64(std::uint64_t z) {
  z += 0x9E3779B97F4A7C15ull;
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

// Uniform in (0, 1), never 0 (Box-Muller takes its log).
double counter_uniform(std::uint64_t seed, std::uint64_t counter, unsigned index) {
  const std::uint64_t h = splitmix64(splitmix64(seed) ^ splitmix64(counter * 16u + index));
  return (static_cast<double>(h >> 11) + 0.5) * 0x1.0p-53;
}

// e^x - 1 - x - x^2/2 without the cancellation of the direct formula for small x.
double exp_tail3(double x) {
  if (x > 0.5) return std::expm1(x) - x - 0.5 * x * x;
  double term = x * x * x / 6.0, sum = 0.0;
  for (int k = 4; term > 1e-18 * sum; ++k) {
    sum += term;
    term *= x / k;
  }
  return sum;
}

// The second-order filter (double pole -1/T, zero -1/(sqrt(3) T)) in coordinates where its stationary
// covariance is I: Phi = e^-a [[1 + a, a], [-a, 1 - a]] with a = h / T, and noise covariance
// Q = I - Phi Phi^T, whose entries are written without cancellation (x = 2a):
//   q11 = e^-x (e^x - 1 - x - x^2/2),  q22 = q11 + 2 x e^-x,  q12 = 2 a^2 e^-x;
// chol is Q's lower Cholesky factor.
void second_order(double a, Eigen::Matrix2d& phi, Eigen::Matrix2d& chol) {
  const double e = std::exp(-a), ex = e * e, x = 2.0 * a;
  phi << e * (1.0 + a), e * a, -e * a, e * (1.0 - a);
  const double q11 = ex * exp_tail3(x), q22 = q11 + 2.0 * x * ex, q12 = 2.0 * a * a * ex;
  const double l11 = std::sqrt(q11), l21 = l11 > 0.0 ? q12 / l11 : 0.0;
  chol << l11, 0.0, l21, std::sqrt(std::max(q22 - l21 * l21, 0.0));
}

}  // namespace

// Box-Muller: draws 2 pair and 2 pair + 1 of the stream from one pair of uniforms.
void counter_normal_pair(std::uint64_t seed, std::uint64_t counter, unsigned pair, double& even, double& odd) {
  const double radius = std::sqrt(-2.0 * std::log(counter_uniform(seed, counter, 2u * pair)));
  const double angle = 2.0 * kPi * counter_uniform(seed, counter, 2u * pair + 1u);
  even = radius * std::cos(angle);
  odd = radius * std::sin(angle);
}

double counter_normal(std::uint64_t seed, std::uint64_t counter, unsigned index) {
  double even = 0.0, odd = 0.0;
  counter_normal_pair(seed, counter, index / 2u, even, odd);
  return index % 2u == 0u ? even : odd;
}

DrydenTurbulence::DrydenTurbulence(const DrydenConfig& config, double step_s)
    : config_(config), time_constant_s_(config.length_scale_m / config.airspeed_m_s), step_s_(step_s) {
  if (step_s_ > 0.0) at_step_ = coefficients(step_s_);
}

DrydenTurbulence::Coefficients DrydenTurbulence::coefficients(double h_s) const {
  Coefficients c;
  const double a_u = h_s / time_constant_s_[0];
  c.u_decay = std::exp(-a_u);  // u: first order, exactly x <- e^-a x + sqrt(1 - e^-2a) n
  c.u_gain = std::sqrt(-std::expm1(-2.0 * a_u));
  second_order(h_s / time_constant_s_[1], c.phi[0], c.chol[0]);
  second_order(h_s / time_constant_s_[2], c.phi[1], c.chol[1]);
  return c;
}

void DrydenTurbulence::init(Eigen::Ref<Eigen::VectorXd> state) const {
  state[0] = 0.0;
  for (unsigned i = 0; i < 5; ++i) state[1 + i] = counter_normal(config_.seed, 0, i);
}

void DrydenTurbulence::step(double h_s, Eigen::Ref<Eigen::VectorXd> state) const {
  const Coefficients c = h_s == step_s_ ? at_step_ : coefficients(h_s);
  const double counter = state[0] + 1.0;
  state[0] = counter;
  const auto k = static_cast<std::uint64_t>(counter);
  double n[6];
  for (unsigned pair = 0; pair < 3; ++pair) counter_normal_pair(config_.seed, k, pair, n[2 * pair], n[2 * pair + 1]);
  state[1] = c.u_decay * state[1] + c.u_gain * n[0];
  for (int i = 0; i < 2; ++i) {
    auto x = state.segment<2>(2 + 2 * i);
    x = c.phi[i] * Eigen::Vector2d(x) + c.chol[i] * Eigen::Vector2d(n[1 + 2 * i], n[2 + 2 * i]);
  }
}

Eigen::Vector3d DrydenTurbulence::velocity_m_s(const Eigen::Ref<const Eigen::VectorXd>& state) const {
  // Output of the second-order filters: sigma (x1 / 2 + sqrt(3)/2 x2), unit variance in these coordinates.
  const double half_root3 = 0.5 * std::sqrt(3.0);
  return {config_.sigma_m_s[0] * state[1], config_.sigma_m_s[1] * (0.5 * state[2] + half_root3 * state[3]),
          config_.sigma_m_s[2] * (0.5 * state[4] + half_root3 * state[5])};
}

}  // namespace rotorlab
