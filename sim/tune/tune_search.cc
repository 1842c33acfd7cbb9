#include "sim/tune/tune_search.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace rotorlab {
namespace {

// A point of log f against log x; f above the target means x must grow.
struct Point {
  double lx = 0.0, lf = 0.0;
};

}  // namespace

SearchResult search_scale(const std::function<Probe(double)>& f, double target, double x0, const SearchOptions& o) {
  SearchResult best;
  const double lt = std::log(target);
  double lo_x = std::log(o.x_min), hi_x = std::log(o.x_max);  // bracket: f(lo) > target > f(hi)
  bool have_lo = false, have_hi = false;
  Point lo_p, hi_p, last;
  bool have_last = false;
  double best_err = std::numeric_limits<double>::infinity();
  double lx = std::log(std::clamp(x0, o.x_min, o.x_max));
  for (int k = 0; k < o.max_evaluations; ++k) {
    const double x = std::exp(lx);
    const Probe p = f(x);
    ++best.evaluations;
    if (p.kind == Probe::kMeasured && p.value > 0.0) {
      const double lf = std::log(p.value), err = std::fabs(lf - lt);
      if (err < best_err) {
        best_err = err;
        best.x = x;
        best.value = p.value;
        best.measured = true;
      }
      if (std::fabs(p.value / target - 1.0) <= o.relative_tolerance) {
        best.converged = true;
        return best;
      }
      const Point here{lx, lf};
      if (lf > lt) {
        lo_x = lx, lo_p = here, have_lo = true;
      } else {
        hi_x = lx, hi_p = here, have_hi = true;
      }
      // Secant with the bracket's other end (or the last point), else the ideal slope -1.
      double slope = -1.0;
      const Point* other = have_lo && have_hi ? (lf > lt ? &hi_p : &lo_p) : (have_last ? &last : nullptr);
      if (other && std::fabs(other->lx - lx) > 1e-12) {
        const double s = (other->lf - lf) / (other->lx - lx);
        if (s < -1e-3) slope = s;
      }
      double next = lx + (lt - lf) / slope;
      if (!(have_lo && have_hi)) {
        const double step = std::log(o.max_step_factor);
        next = std::clamp(next, lx - step, lx + step);
      }
      last = here;
      have_last = true;
      lx = next;
    } else {
      const bool grow = p.kind == Probe::kTooSlow;
      (grow ? lo_x : hi_x) = lx;
      (grow ? have_lo : have_hi) = true;
      have_last = false;
      lx = have_lo && have_hi ? 0.5 * (lo_x + hi_x) : lx + (grow ? 1.0 : -1.0) * std::log(2.0);
    }
    if (have_lo && have_hi) {
      // Inside the bracket's middle 80 %, else bisect it (in log x).
      const double a = std::min(lo_x, hi_x), b = std::max(lo_x, hi_x), w = b - a;
      if (!(lx > a + 0.1 * w && lx < b - 0.1 * w)) lx = 0.5 * (a + b);
      if (w < 1e-6) break;
    }
    lx = std::clamp(lx, std::log(o.x_min), std::log(o.x_max));
  }
  return best;
}

}  // namespace rotorlab
