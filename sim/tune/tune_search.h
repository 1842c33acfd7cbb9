#pragma once
// The gain tuner's 1-D search: a gain scale x > 0 such that a measured time constant f(x) hits a target,
// for f falling as x grows (a faster loop for a larger gain). Secant steps on log f against log x (exact in
// one step when f ~ 1/x, as an ideal loop's t63), kept inside the bracket once one is known (log bisection
// when the secant would leave its middle 80 %). f may fail to measure:
//   kTooSlow  the response never reached 63 % (x must grow),
//   kTooFast  the run diverged (x must shrink).
#include <functional>

namespace rotorlab {

struct Probe {
  enum Kind { kMeasured, kTooSlow, kTooFast } kind = kMeasured;
  double value = 0.0;  // kMeasured only
};

struct SearchOptions {
  double relative_tolerance = 0.02;  // stop when |f/target - 1| <= this
  int max_evaluations = 24;
  double x_min = 1e-3, x_max = 1e3;  // the scale's range
  double max_step_factor = 4.0;      // largest change of x per step before a bracket is known
};

struct SearchResult {
  bool converged = false;
  double x = 1.0;             // the best scale found (closest |log(f/target)|)
  double value = 0.0;         // f(x) there (0 if nothing was measured)
  bool measured = false;      // some evaluation measured a value
  int evaluations = 0;
};

SearchResult search_scale(const std::function<Probe(double)>& f, double target, double x0,
                          const SearchOptions& options = {});

}  // namespace rotorlab
