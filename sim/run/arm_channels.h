#pragma once
// The arm's trajectory channels, after the CSV contract's columns: per joint j (in arm order)
//   q_<j> [rad], dq_<j> [rad/s], tau_<j> [N m] (the arm controller's motor torque), q_<j>_ref [rad],
// then the end effector's world position ee_x, ee_y, ee_z [m], and with a payload (sim/dynamics/arm_payload.h)
// payload_attached (0 before the pickup, 1 from it on). Nothing without an arm.
#include "sim/dynamics/multibody.h"
#include "sim/model/arm.h"
#include "sim/reference/arm_reference.h"
#include "trajectory/trajectory_schema.h"

namespace rotorlab {

class ArmChannels {
 public:
  ArmChannels(TrajectorySchema& schema, const ArmConfig& arm);
  void write(const Multibody& tree, const MultibodyState& s, const JointVector& torque_N_m,
             const ArmReferenceSample& reference, bool payload_attached, RowWriter& row) const;

 private:
  using H = TrajectorySchema::Handle;
  Eigen::Index joints_ = 0;
  H first_ = 0;  // q_<1>; each joint has 4 channels
  H end_effector_ = 0;
  bool payload_ = false;
  H payload_attached_ = 0;
  Eigen::Vector3d tool_offset_m_ = Eigen::Vector3d::Zero();  // the end effector in the last link's frame
};

// World position of the end effector (the last link's offset from its joint).
Eigen::Vector3d end_effector_m(const Multibody& tree, const MultibodyState& s, const Eigen::Vector3d& tool_offset_m);

}  // namespace rotorlab
