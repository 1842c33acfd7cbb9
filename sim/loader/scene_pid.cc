#include "sim/loader/scene_pid.h"

#include <vector>

namespace rotorlab {
namespace {

Eigen::Vector3d read_gain(const YamlSection& s, const std::string& key, const Eigen::Vector3d& fallback, int axes) {
  if (axes == 3) return s.vec3(key, fallback);
  return Eigen::Vector3d(s.number(key, fallback.x()), 0.0, 0.0);
}

}  // namespace

PidGains read_pid_gains(const YamlSection& parent, const std::string& key, const PidGains& fallback,
                        const PidSectionShape& shape) {
  if (!parent.has(key)) return fallback;
  const YamlSection s = parent.child(key);
  std::vector<std::string> keys{"kp", "ki", "integral_limit"};
  if (shape.derivative) keys.emplace_back("kd");
  if (shape.derivative_filter) keys.emplace_back("derivative_filter_s");
  s.check_keys(keys);
  PidGains g = fallback;
  g.kp = read_gain(s, "kp", fallback.kp, shape.axes);
  g.ki = read_gain(s, "ki", fallback.ki, shape.axes);
  g.kd = read_gain(s, "kd", fallback.kd, shape.axes);
  g.integral_limit = read_gain(s, "integral_limit", fallback.integral_limit, shape.axes);
  g.derivative_filter_s = s.number("derivative_filter_s", fallback.derivative_filter_s);
  for (int i = 0; i < shape.axes; ++i) {
    if (g.kp[i] < 0.0 || g.ki[i] < 0.0 || g.kd[i] < 0.0) s.fail("", "gains must be >= 0");
    if (!(g.integral_limit[i] >= 0.0)) s.fail("integral_limit", "must be >= 0");
  }
  if (g.derivative_filter_s < 0.0) s.fail("derivative_filter_s", "must be >= 0 (0: no filter)");
  return g;
}

}  // namespace rotorlab
