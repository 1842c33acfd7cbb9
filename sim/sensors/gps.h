#pragma once
// A GNSS receiver's position and velocity fix, world frame (z up), at rate_hz and delivered latency_s
// after it was taken (the timing of delayed_samples.h). Each fix reads
//   position = truth + bias + white,   velocity = truth + white
// with white noise independent per fix and axis (standard deviations horizontal_noise_m for x and y,
// vertical_noise_m for z, velocity_noise_m_s) and a bias that drifts as a first-order Gauss-Markov
// process per axis (gauss_markov.h: steady-state standard deviations horizontal_bias_sigma_m and
// vertical_bias_sigma_m, correlation time bias_time_constant_s), stepped over the time between fixes.
// The bias is the slow wander of a real fix (atmosphere, multipath, the satellites' geometry) that a
// filter cannot average away. Noise is counter-based (fix k of a seed), on streams apart from the IMU's.
#include <Eigen/Core>
#include <cstdint>

#include "sim/control/controller.h"
#include "sim/sensors/delayed_samples.h"
#include "sim/sensors/gauss_markov.h"

namespace rotorlab {

struct GpsConfig {
  double rate_hz = 5.0;    // > 0
  double latency_s = 0.0;  // >= 0
  double horizontal_noise_m = 0.0, vertical_noise_m = 0.0;  // white, standard deviation per axis
  double velocity_noise_m_s = 0.0;                          // white, per axis
  double horizontal_bias_sigma_m = 0.0, vertical_bias_sigma_m = 0.0;  // Gauss-Markov steady state
  double bias_time_constant_s = 60.0;                                 // > 0
  std::uint64_t seed = 1;
};

// u-blox NEO-M8 (data sheet UBX-15031086): horizontal position accuracy 2.5 m CEP, velocity accuracy
// 0.05 m/s, navigation update rate up to 10 Hz with concurrent GNSS. A CEP is 1.1774 standard deviations
// per axis, so 2.12 m per horizontal axis, which the preset splits into a Gauss-Markov bias of 2.0 m and
// white noise of 0.7 m (sqrt(2.0^2 + 0.7^2) = 2.12). The data sheet gives no vertical accuracy, no split
// and no correlation time: the preset takes the vertical as 1.5 times the horizontal (the usual ratio of
// vertical to horizontal dilution of precision) and tau = 60 s. No latency: set latency_s for the link.
GpsConfig neo_m8n_gps();

struct GpsFix {
  double stamp_s = 0.0;  // when it was taken
  Eigen::Vector3d position_m = Eigen::Vector3d::Zero();
  Eigen::Vector3d velocity_m_s = Eigen::Vector3d::Zero();
};

class Gps {
 public:
  explicit Gps(const GpsConfig& config)
      : config_(config),
        fixes_(config.rate_hz, config.latency_s),
        bias_{GaussMarkovProcess({config.horizontal_bias_sigma_m, config.bias_time_constant_s}),
              GaussMarkovProcess({config.horizontal_bias_sigma_m, config.bias_time_constant_s}),
              GaussMarkovProcess({config.vertical_bias_sigma_m, config.bias_time_constant_s})} {}
  // Takes a fix if one is due at truth.t_s; true if a fix not delivered before is now latest().
  bool update(const State& truth);
  const GpsFix& latest() const { return fixes_.latest(); }
  const Eigen::Vector3d& bias_m() const { return bias_m_; }  // of the last fix taken
  const GpsConfig& config() const { return config_; }

 private:
  GpsConfig config_;
  DelayedSamples<GpsFix> fixes_;
  GaussMarkovProcess bias_[3];  // x, y, z
  Eigen::Vector3d bias_m_ = Eigen::Vector3d::Zero();
};

}  // namespace rotorlab
