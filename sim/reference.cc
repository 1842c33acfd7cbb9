#include "sim/reference.h"

#include <cmath>
#include <utility>

#include "sim/input_error.h"

namespace rotorlab {

Reference::Reference(ReferenceConfig config) : config_(std::move(config)) {
  if (config_.waypoints.empty()) throw InputError("reference: at least one waypoint is required");
  double yaw = config_.waypoints[0].yaw_rad;
  for (size_t i = 0; i < config_.waypoints.size(); ++i) {
    if (i > 0) yaw += wrap_angle_rad(config_.waypoints[i].yaw_rad - config_.waypoints[i - 1].yaw_rad);
    unwrapped_yaw_rad_.push_back(yaw);
  }
}

ReferenceSample Reference::at(double t_s) const {
  const auto& w = config_.waypoints;
  ReferenceSample out;
  // Segment i: [t_i, t_{i+1}). Linear search is fine: a handful of waypoints.
  size_t i = 0;
  while (i + 1 < w.size() && t_s >= w[i + 1].t_s) ++i;
  const bool holding = (i + 1 == w.size()) || t_s < w[0].t_s ||
                       config_.interpolation == Interpolation::kStep;
  if (holding) {
    out.position_m = w[i].position_m;
    out.yaw_rad = wrap_angle_rad(unwrapped_yaw_rad_[i]);
    return out;
  }
  const double duration_s = w[i + 1].t_s - w[i].t_s;
  const double tau = (t_s - w[i].t_s) / duration_s;
  double s = tau, ds = 1.0 / duration_s, dds = 0.0, d3s = 0.0, d4s = 0.0;
  if (config_.interpolation == Interpolation::kMinimumJerk) {
    const double t2 = tau * tau, t3 = t2 * tau;
    s = t3 * (10.0 - 15.0 * tau + 6.0 * t2);
    ds = 30.0 * t2 * (1.0 - 2.0 * tau + t2) / duration_s;
    dds = 60.0 * tau * (1.0 - 3.0 * tau + 2.0 * t2) / (duration_s * duration_s);
    d3s = 60.0 * (1.0 - 6.0 * tau + 6.0 * t2) / (duration_s * duration_s * duration_s);
    d4s = 360.0 * (2.0 * tau - 1.0) / (duration_s * duration_s * duration_s * duration_s);
  }
  const Eigen::Vector3d dp = w[i + 1].position_m - w[i].position_m;
  const double dyaw = unwrapped_yaw_rad_[i + 1] - unwrapped_yaw_rad_[i];
  out.position_m = w[i].position_m + s * dp;
  out.velocity_m_s = ds * dp;
  out.acceleration_m_s2 = dds * dp;
  out.jerk_m_s3 = d3s * dp;
  out.snap_m_s4 = d4s * dp;
  out.yaw_rad = wrap_angle_rad(unwrapped_yaw_rad_[i] + s * dyaw);
  out.yaw_rate_rad_s = ds * dyaw;
  out.yaw_acceleration_rad_s2 = dds * dyaw;
  return out;
}

}  // namespace rotorlab
