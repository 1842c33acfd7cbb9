#pragma once
// References block: waypoints {t, position, yaw} -> position, velocity, acceleration, yaw and yaw rate.
//   step:          waypoint i is the target on [t_i, t_{i+1}) (the classroom's default), zero derivatives;
//   linear:        straight line from waypoint i (at t_i) to waypoint i+1 (at t_{i+1}), constant velocity;
//   minimum_jerk:  p = p_i + (p_{i+1} - p_i) s(tau), s = 10 tau^3 - 15 tau^4 + 6 tau^5, tau = (t - t_i)/T,
//                  so velocity and acceleration are zero at every waypoint; jerk and snap are the analytic
//                  derivatives of s (the geometric controller's feed-forward of body rates and their rates).
// Step and linear references have zero acceleration, jerk and snap (their jumps are not differentiated).
// Before the first waypoint the first one is held, after the last one the last one.
// Yaw is joined the short way round (the step between waypoints wrapped to (-pi, pi]) and reported
// wrapped to (-pi, pi].
#include <Eigen/Core>
#include <vector>

#include "core/angles.h"
#include "core/interpolation.h"

namespace rotorlab {

struct Waypoint {
  double t_s = 0.0;                                  // time at which this waypoint becomes the target
  Eigen::Vector3d position_m = Eigen::Vector3d::Zero();
  double yaw_rad = 0.0;
};

struct ReferenceConfig {
  std::vector<Waypoint> waypoints;  // times strictly increasing
  Interpolation interpolation = Interpolation::kStep;
};

struct ReferenceSample {
  Eigen::Vector3d position_m = Eigen::Vector3d::Zero();
  Eigen::Vector3d velocity_m_s = Eigen::Vector3d::Zero();
  Eigen::Vector3d acceleration_m_s2 = Eigen::Vector3d::Zero();
  Eigen::Vector3d jerk_m_s3 = Eigen::Vector3d::Zero();
  Eigen::Vector3d snap_m_s4 = Eigen::Vector3d::Zero();
  double yaw_rad = 0.0;
  double yaw_rate_rad_s = 0.0;
  double yaw_acceleration_rad_s2 = 0.0;
};


class Reference {
 public:
  // Needs at least one waypoint (times strictly increasing, checked by the scene loader).
  explicit Reference(ReferenceConfig config);
  ReferenceSample at(double t_s) const;

 private:
  ReferenceConfig config_;
  std::vector<double> unwrapped_yaw_rad_;  // waypoint yaws made continuous (short way round)
};

}  // namespace rotorlab
