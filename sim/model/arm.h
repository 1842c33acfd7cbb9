#pragma once
// The aerial manipulator's description as the scene gives it (`arm:` section, read by sim/loader/scene_arm.cc):
// a serial chain of revolute joints mounted on the airframe. Frames, as MuJoCo's MJCF body tree:
//   joint 1's frame = the base frame moved to mount.position_m and turned by mount.roll_pitch_yaw;
//   link j's frame  = joint j's frame turned by q_j about axis_j (in joint j's frame);
//   joint j+1's frame = link j's frame moved by offset_m of link j (no extra rotation);
//   the end effector's frame = the last link's frame moved by its offset_m.
// Plain data, no yaml-cpp: the multibody block (sim/dynamics/multibody.h) and the arm controller read it.
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <string>
#include <vector>

#include "core/interpolation.h"

namespace rotorlab {

constexpr int kMaxJoints = 8;
using JointVector = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kMaxJoints, 1>;  // one per joint, no allocation

struct ArmLink {
  std::string name;                                       // the joint's name: CSV channels q_<name>, ...
  Eigen::Vector3d axis = Eigen::Vector3d::UnitY();        // unit joint axis in the joint frame
  double lower_rad = -3.14159265358979;                   // soft limits, lower < upper
  double upper_rad = 3.14159265358979;
  double damping_N_m_s_rad = 0.0;                         // viscous joint damping
  double initial_q_rad = 0.0;
  double initial_qd_rad_s = 0.0;
  double mass_kg = 0.1;
  Eigen::Vector3d com_m = Eigen::Vector3d::Zero();        // centre of mass in the link frame
  Eigen::Matrix3d inertia_kg_m2 = Eigen::Matrix3d::Identity() * 1e-4;  // about the CoM, link frame axes
  Eigen::Vector3d offset_m = Eigen::Vector3d::Zero();     // to the next joint (or the end effector)
  std::string mesh;                                       // what the renderer draws ("" = a box along offset)
};

// Joint PID with gravity compensation and a torque limit, per joint (sim/control/arm_controller.h).
struct ArmControllerConfig {
  double kp_N_m_rad = 2.0;
  double ki_N_m_rad_s = 0.0;
  double kd_N_m_s_rad = 0.2;
  double torque_limit_N_m = 2.0;
  bool gravity_compensation = true;
  bool compensate_arm = false;  // feed the arm's predicted reaction wrench forward to the vehicle's controller
};

struct JointWaypoint {
  double t_s = 0.0;
  std::vector<double> q_rad;  // one per joint
};

struct ArmReferenceConfig {
  std::vector<JointWaypoint> waypoints;  // times strictly increasing; empty: hold the initial angles
  Interpolation interpolation = Interpolation::kStep;
};

// A payload the arm picks up (`arm.payload`, sim/dynamics/arm_payload.h): a point mass that joins the last link at
// offset_m (in that link's frame) at time pickup_s, in a perfectly inelastic, impulsive attach. Before,
// it rests on a support in the world (velocity_m_s: the support's constant world velocity, 0 = a shelf).
// Neither the arm's nor the vehicle's controller knows about it: it is the disturbance they must reject.
struct ArmPayload {
  double mass_kg = 0.0;  // 0: no payload
  Eigen::Vector3d offset_m = Eigen::Vector3d::Zero();
  double pickup_s = 0.0;
  Eigen::Vector3d velocity_m_s = Eigen::Vector3d::Zero();

  bool present() const { return mass_kg > 0.0; }
};

struct ArmConfig {
  Eigen::Vector3d mount_position_m = Eigen::Vector3d::Zero();  // joint 1 in the base frame (base CoG origin)
  Eigen::Vector3d mount_roll_pitch_yaw_rad = Eigen::Vector3d::Zero();
  std::vector<ArmLink> links;                 // empty: no arm (the vehicle alone, today's rigid body)
  double limit_stiffness_N_m_rad = 20.0;      // soft limits: a spring and damper beyond each limit
  double limit_damping_N_m_s_rad = 0.5;
  ArmControllerConfig controller;
  ArmReferenceConfig reference;
  ArmPayload payload;

  bool present() const { return !links.empty(); }
  Eigen::Index joint_count() const { return static_cast<Eigen::Index>(links.size()); }
};

}  // namespace rotorlab
