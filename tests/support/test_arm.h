#pragma once
// A vehicle with the paper's kind of 2-DoF arm, shared by the multibody, MuJoCo and plant tests:
// asymmetric inertias (products of inertia, CoMs off the link axes), a tilted mount and two different
// joint axes, so that every term of the coupled dynamics is exercised.
#include <Eigen/Core>

#include "sim/dynamics/multibody.h"
#include "sim/model/arm.h"

namespace rotorlab::test {

inline Eigen::Matrix3d test_inertia(double a, double b, double c, double ab, double ac, double bc) {
  Eigen::Matrix3d I;
  I << a, ab, ac, ab, b, bc, ac, bc, c;
  return I;
}

inline ArmConfig two_link_arm() {
  ArmConfig arm;
  arm.mount_position_m = Eigen::Vector3d(0.03, -0.01, -0.06);
  arm.mount_roll_pitch_yaw_rad = Eigen::Vector3d(0.1, -0.2, 0.3);
  ArmLink shoulder;
  shoulder.name = "shoulder";
  shoulder.axis = Eigen::Vector3d(0.0, 1.0, 0.0);
  shoulder.mass_kg = 0.12;
  shoulder.com_m = Eigen::Vector3d(0.09, 0.004, -0.003);
  shoulder.inertia_kg_m2 = test_inertia(2.0e-5, 3.3e-4, 3.4e-4, 1.0e-6, -2.0e-6, 0.5e-6);
  shoulder.offset_m = Eigen::Vector3d(0.18, 0.0, 0.0);
  shoulder.lower_rad = -3.0;
  shoulder.upper_rad = 3.0;
  ArmLink elbow;
  elbow.name = "elbow";
  elbow.axis = Eigen::Vector3d(0.0, 0.6, 0.8);
  elbow.mass_kg = 0.08;
  elbow.com_m = Eigen::Vector3d(0.07, -0.002, 0.005);
  elbow.inertia_kg_m2 = test_inertia(1.5e-5, 1.4e-4, 1.45e-4, -0.8e-6, 1.0e-6, 0.3e-6);
  elbow.offset_m = Eigen::Vector3d(0.15, 0.0, 0.0);
  elbow.lower_rad = -3.0;
  elbow.upper_rad = 3.0;
  arm.links = {shoulder, elbow};
  return arm;
}

// A tumbling, translating vehicle with both joints of two_link_arm() swinging (the payload tests' moment
// of pickup).
inline MultibodyState moving_arm_state() {
  MultibodyState s;
  s.position_m = Eigen::Vector3d(0.5, -0.2, 1.0);
  s.attitude = Eigen::Quaterniond(Eigen::AngleAxisd(0.4, Eigen::Vector3d(0.3, -0.5, 0.8).normalized()));
  s.base_rates_rad_s = Eigen::Vector3d(0.15, -0.6, 0.25);
  s.base_velocity_m_s = Eigen::Vector3d(0.3, 0.2, -0.4);
  s.q_rad = JointVector(2);
  s.q_rad << 0.4, -0.7;
  s.qd_rad_s = JointVector(2);
  s.qd_rad_s << 1.5, -0.9;
  return s;
}

// A payload off the elbow's axis, caught while it moves.
inline ArmPayload moving_payload() {
  ArmPayload p;
  p.mass_kg = 0.15;
  p.offset_m = Eigen::Vector3d(0.16, 0.01, -0.02);
  p.velocity_m_s = Eigen::Vector3d(0.4, -0.2, 0.9);
  return p;
}

constexpr double kTestBaseMassKg = 1.2;
inline Eigen::Matrix3d test_base_inertia() { return test_inertia(1.1e-2, 1.3e-2, 2.0e-2, 4.0e-4, -2.0e-4, 3.0e-4); }

}  // namespace rotorlab::test
