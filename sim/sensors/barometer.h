#pragma once
// A barometric altimeter: the height z (world, z up, from the scene's z = 0, where the altimeter was
// zeroed) at rate_hz, delivered latency_s after it was taken, reading
//   altitude = z + drift + white
// with white noise of standard deviation altitude_noise_m per sample and a drift that wanders as a
// first-order Gauss-Markov process (gauss_markov.h: steady-state standard deviation drift_sigma_m,
// correlation time drift_time_constant_s): the slow pressure change of the weather and the sensor's
// temperature, which no filter averages away. The pressure error of prop wash and ground effect is not
// modelled. Noise is counter-based (sample k of a seed), on streams apart from the IMU's and the GPS's.
#include <cstdint>

#include "sim/control/controller.h"
#include "sim/sensors/delayed_samples.h"
#include "sim/sensors/gauss_markov.h"

namespace rotorlab {

struct BarometerConfig {
  double rate_hz = 50.0;   // > 0
  double latency_s = 0.0;  // >= 0
  double altitude_noise_m = 0.0;  // white, standard deviation
  double drift_sigma_m = 0.0;     // Gauss-Markov steady state
  double drift_time_constant_s = 100.0;  // > 0
  std::uint64_t seed = 1;
};

// TE Connectivity MS5611-01BA03 (data sheet): pressure resolution 0.012 mbar RMS at oversampling 4096,
// "10 cm" altitude resolution (1.2 Pa over rho g = 12.0 Pa/m at sea level), 8.22 ms per conversion, so
// about 50 Hz for a pressure and a temperature reading. The drift is not on the data sheet (its
// long-term stability, 1 mbar a year, is far slower than a flight): the preset takes 0.5 m with
// tau = 100 s, a typical in-flight wander from the air's and the board's temperature.
BarometerConfig ms5611_barometer();

struct AltitudeSample {
  double stamp_s = 0.0;
  double altitude_m = 0.0;
};

class Barometer {
 public:
  explicit Barometer(const BarometerConfig& config)
      : config_(config),
        samples_(config.rate_hz, config.latency_s),
        drift_({config.drift_sigma_m, config.drift_time_constant_s}) {}
  // Takes a sample if one is due at truth.t_s; true if a sample not delivered before is now latest().
  bool update(const State& truth);
  const AltitudeSample& latest() const { return samples_.latest(); }
  double drift_m() const { return drift_.value(); }  // of the last sample taken
  const BarometerConfig& config() const { return config_; }

 private:
  BarometerConfig config_;
  DelayedSamples<AltitudeSample> samples_;
  GaussMarkovProcess drift_;
};

}  // namespace rotorlab
