#pragma once
// InitialState: the vehicle's state at t = 0 as a scene gives it (the plant turns it into its state vector).
#include <Eigen/Core>
#include <vector>

namespace rotorlab {

struct InitialState {
  Eigen::Vector3d position_m = Eigen::Vector3d::Zero();
  Eigen::Vector3d velocity_m_s = Eigen::Vector3d::Zero();           // world frame
  Eigen::Vector3d roll_pitch_yaw_rad = Eigen::Vector3d::Zero();     // ZYX Euler angles
  Eigen::Vector3d body_rates_rad_s = Eigen::Vector3d::Zero();       // p, q, r
  std::vector<double> rotor_speeds_rad_s;  // empty: start at hover speed
};

}  // namespace rotorlab
