#pragma once
// A first-order Gauss-Markov process, the exponentially correlated error of a GNSS receiver's position or
// a barometer's drift (Brown and Hwang, "Introduction to Random Signals and Applied Kalman Filtering",
// 4th ed., section 2.9): sampled dt apart,
//   b[k+1] = phi b[k] + sigma sqrt(1 - phi^2) w[k],   phi = exp(-dt / tau),   w[k] ~ N(0, 1),
// which is the exact discretisation of db/dt = -b / tau + white noise. Its steady-state variance is sigma^2
// and its autocorrelation sigma^2 exp(-|lag| / tau) for any sampling. The sensors start it in the steady
// state, b[0] = sigma w[0], so its statistics do not depend on when a run starts.
namespace rotorlab {

struct GaussMarkovConfig {
  double sigma = 0.0;            // steady-state standard deviation, >= 0
  double time_constant_s = 1.0;  // tau > 0: the correlation time
};

// b one step of dt_s >= 0 later, given the standard normal draw w.
double gauss_markov_step(const GaussMarkovConfig& c, double b, double dt_s, double w);

// The process sampled when a sensor takes a reading, at any times: the first sample is drawn from the steady
// state, each later one is stepped over the time since the one before.
class GaussMarkovProcess {
 public:
  explicit GaussMarkovProcess(const GaussMarkovConfig& config = {}) : config_(config) {}
  // The value at t_s (not before the previous sample's time) given a fresh standard normal draw w.
  double sample(double t_s, double w);
  double value() const { return b_; }

 private:
  GaussMarkovConfig config_;
  double b_ = 0.0;
  double last_s_ = 0.0;
  bool started_ = false;
};

}  // namespace rotorlab
