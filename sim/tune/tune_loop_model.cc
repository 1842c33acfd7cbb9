#include "sim/tune/tune_loop_model.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace rotorlab {
namespace {

// 1 - y(c) for poles 1 and ratio (time in units of 1/p).
double remaining(double c, double ratio) {
  if (ratio - 1.0 < 1e-9) return (1.0 + c) * std::exp(-c);
  return (ratio * std::exp(-c) - std::exp(-ratio * c)) / (ratio - 1.0);
}

}  // namespace

double two_pole_t63_per_pole(double ratio) {
  ratio = std::max(ratio, 1.0);
  // remaining() falls monotonically from 1 at c = 0; bisection to e^-1 (c lies in (0, 3) for ratio >= 1).
  double lo = 0.0, hi = 4.0;
  for (int i = 0; i < 100; ++i) {
    const double mid = 0.5 * (lo + hi);
    (remaining(mid, ratio) > std::exp(-1.0) ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

double pair_t63_s(double k_i, double k_o, double lag_s) {
  // Semi-implicit Euler of y' = v, v' = a, a' = (u - a)/lag, u = k_i (k_o (1 - y) - v), from rest.
  const double level = 1.0 - std::exp(-1.0);
  const double scale = 1.0 / std::max(k_i, 1e-9);
  const double dt = std::min(scale, lag_s > 0.0 ? lag_s : scale) / 400.0;
  double y = 0.0, v = 0.0, a = 0.0;
  for (double t = 0.0; t < 1e4 * scale; t += dt) {
    const double u = k_i * (k_o * (1.0 - y) - v);
    a = lag_s > 0.0 ? a + dt * (u - a) / lag_s : u;
    v += dt * a;
    const double y_next = y + dt * v;
    if (y_next >= level) return t + dt * (level - y) / (y_next - y);
    y = y_next;
  }
  return std::numeric_limits<double>::infinity();
}

double single_t63_s(double k, double lag_s) {
  if (!(lag_s > 0.0)) return 1.0 / k;
  const double level = 1.0 - std::exp(-1.0);
  const double dt = std::min(1.0 / k, lag_s) / 400.0;
  double y = 0.0, a = 0.0;
  for (double t = 0.0; t < 1e4 / k; t += dt) {
    a += dt * (k * (1.0 - y) - a) / lag_s;
    const double y_next = y + dt * a;
    if (y_next >= level) return t + dt * (level - y) / (y_next - y);
    y = y_next;
  }
  return std::numeric_limits<double>::infinity();
}

namespace {

// The scale s in (lo, hi) with t63(s) = tau, for t63 falling in s (bisection on log s).
template <typename F>
double solve_scale(F t63, double tau_s, double lo, double hi) {
  for (int i = 0; i < 50; ++i) {
    const double mid = std::sqrt(lo * hi);
    (t63(mid) > tau_s ? lo : hi) = mid;
  }
  return std::sqrt(lo * hi);
}

}  // namespace

PairGuess place_pair(double tau_s, double ratio, double lag_s) {
  PairGuess g;
  const double c = two_pole_t63_per_pole(ratio);
  g.slow_pole_rad_s = c / tau_s;
  if (lag_s > 0.0) {
    g.slow_pole_rad_s = solve_scale(
        [&](double p) { return pair_t63_s(p * (1.0 + ratio), ratio * p / (1.0 + ratio), lag_s); }, tau_s,
        0.01 * c / tau_s, 100.0 * c / tau_s);
  }
  g.fast_pole_rad_s = ratio * g.slow_pole_rad_s;
  g.inner_kp = g.slow_pole_rad_s * (1.0 + ratio);
  g.outer_kp = ratio * g.slow_pole_rad_s / (1.0 + ratio);
  return g;
}

double place_single(double tau_s, double lag_s) {
  if (!(lag_s > 0.0)) return 1.0 / tau_s;
  return solve_scale([&](double k) { return single_t63_s(k, lag_s); }, tau_s, 0.01 / tau_s, 100.0 / tau_s);
}

double actuator_lag_s(double motor_time_constant_s, double controller_period_s) {
  return motor_time_constant_s + 0.5 * controller_period_s;
}

}  // namespace rotorlab
