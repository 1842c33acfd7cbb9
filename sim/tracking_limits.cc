#include "sim/tracking_limits.h"

#include <algorithm>
#include <cmath>

#include "sim/yaml_fields.h"

namespace rotorlab {

Eigen::Vector3d tilt_limited_force(Eigen::Vector3d f, double weight_N, double max_tilt_rad) {
  f.z() = std::max(f.z(), 0.2 * weight_N);
  const double horizontal_max = f.z() * std::tan(max_tilt_rad);
  const double horizontal = f.head<2>().norm();
  if (horizontal > horizontal_max) f.head<2>() *= horizontal_max / horizontal;
  return f;
}

Eigen::Vector3d positive_gains3(const YamlSection& s, const std::string& key, const Eigen::Vector3d& fallback) {
  const Eigen::Vector3d k = s.vec3(key, fallback);
  if (!(k.minCoeff() > 0.0)) s.fail(key, "gains must be > 0 (one per axis: [x, y, z], SI units)");
  return k;
}

}  // namespace rotorlab
