#include "sim/tune_loop_model.h"

#include <algorithm>
#include <cmath>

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

PairGuess place_pair(double tau_s, double ratio, double lag_s) {
  PairGuess g;
  g.slow_pole_rad_s = two_pole_t63_per_pole(ratio) / (tau_s - lag_s);
  g.fast_pole_rad_s = ratio * g.slow_pole_rad_s;
  g.inner_kp = g.slow_pole_rad_s * (1.0 + ratio);
  g.outer_kp = ratio * g.slow_pole_rad_s / (1.0 + ratio);
  return g;
}

double place_single(double tau_s, double lag_s) { return 1.0 / (tau_s - lag_s); }

double actuator_lag_s(double motor_time_constant_s, double controller_period_s) {
  return motor_time_constant_s + 0.5 * controller_period_s;
}

}  // namespace rotorlab
