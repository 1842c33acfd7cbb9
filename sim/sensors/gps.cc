#include "sim/sensors/gps.h"

#include "sim/forces/dryden.h"
#include "sim/sensors/gauss_markov.h"

namespace rotorlab {
namespace {

constexpr unsigned kStream = 100;  // draw indices 100..108: apart from the IMU's 0..11 under the same seed

}  // namespace

GpsConfig neo_m8n_gps() {
  GpsConfig c;
  c.rate_hz = 10.0;
  c.horizontal_noise_m = 0.7;
  c.vertical_noise_m = 1.05;
  c.velocity_noise_m_s = 0.05;
  c.horizontal_bias_sigma_m = 2.0;
  c.vertical_bias_sigma_m = 3.0;
  c.bias_time_constant_s = 60.0;
  return c;
}

bool Gps::update(const State& truth) {
  if (fixes_.due(truth.t_s)) {
    const std::uint64_t k = fixes_.taken();
    double w[9];
    for (unsigned i = 0; i < 9; ++i) w[i] = counter_normal(config_.seed, k, kStream + i);
    GpsFix fix{truth.t_s, truth.position_m, truth.velocity_m_s};
    for (int i = 0; i < 3; ++i) {
      const bool z = i == 2;
      bias_m_[i] = bias_[i].sample(truth.t_s, w[6 + i]);
      fix.position_m[i] += bias_m_[i] + (z ? config_.vertical_noise_m : config_.horizontal_noise_m) * w[i];
      fix.velocity_m_s[i] += config_.velocity_noise_m_s * w[3 + i];
    }
    fixes_.take(fix);
  }
  return fixes_.deliver(truth.t_s);
}

}  // namespace rotorlab
