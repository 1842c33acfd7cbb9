#include "sim/sensors/barometer.h"

#include "sim/forces/dryden.h"
#include "sim/sensors/gauss_markov.h"

namespace rotorlab {
namespace {

constexpr unsigned kStream = 200;  // draw indices 200, 201: apart from the IMU's and the GPS's

}  // namespace

BarometerConfig ms5611_barometer() {
  BarometerConfig c;
  c.rate_hz = 50.0;
  c.altitude_noise_m = 0.10;
  c.drift_sigma_m = 0.5;
  c.drift_time_constant_s = 100.0;
  return c;
}

bool Barometer::update(const State& truth) {
  if (samples_.due(truth.t_s)) {
    const std::uint64_t k = samples_.taken();
    const double drift_m = drift_.sample(truth.t_s, counter_normal(config_.seed, k, kStream + 1));
    const double white = config_.altitude_noise_m * counter_normal(config_.seed, k, kStream);
    samples_.take({truth.t_s, truth.position_m.z() + drift_m + white});
  }
  return samples_.deliver(truth.t_s);
}

}  // namespace rotorlab
