#include "sim/control/tracking_limits.h"

#include <algorithm>
#include <cmath>


namespace rotorlab {

Eigen::Vector3d tilt_limited_force(Eigen::Vector3d f, double weight_N, double max_tilt_rad) {
  f.z() = std::max(f.z(), 0.2 * weight_N);
  const double horizontal_max = f.z() * std::tan(max_tilt_rad);
  const double horizontal = f.head<2>().norm();
  if (horizontal > horizontal_max) f.head<2>() *= horizontal_max / horizontal;
  return f;
}

}  // namespace rotorlab
