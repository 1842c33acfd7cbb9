// Gains shared by the tracking controllers' readers (cascade PID, geometric, backstepping).
#include "sim/loader/controller_readers.h"

#include "core/yaml/yaml_fields.h"

namespace rotorlab {

Eigen::Vector3d positive_gains3(const YamlSection& s, const std::string& key, const Eigen::Vector3d& fallback) {
  const Eigen::Vector3d k = s.vec3(key, fallback);
  if (!(k.minCoeff() > 0.0)) s.fail(key, "gains must be > 0 (one per axis: [x, y, z], SI units)");
  return k;
}

}  // namespace rotorlab
