#include "sim/sensors/gauss_markov.h"

#include <cmath>

namespace rotorlab {

double gauss_markov_step(const GaussMarkovConfig& c, double b, double dt_s, double w) {
  const double phi = std::exp(-dt_s / c.time_constant_s);
  // 1 - phi^2 as -expm1(-2 dt / tau): exact for the short steps of a fast sensor.
  return phi * b + c.sigma * std::sqrt(-std::expm1(-2.0 * dt_s / c.time_constant_s)) * w;
}

double GaussMarkovProcess::sample(double t_s, double w) {
  b_ = started_ ? gauss_markov_step(config_, b_, t_s - last_s_, w) : config_.sigma * w;
  started_ = true;
  last_s_ = t_s;
  return b_;
}

}  // namespace rotorlab
