#include "sim/run/arm_channels.h"

namespace rotorlab {

Eigen::Vector3d end_effector_m(const Multibody& tree, const MultibodyState& s, const Eigen::Vector3d& tool_offset_m) {
  const Multibody::Poses poses = tree.link_poses(s);
  return poses[static_cast<size_t>(tree.joint_count())] * tool_offset_m;
}

ArmChannels::ArmChannels(TrajectorySchema& schema, const ArmConfig& arm) : joints_(arm.joint_count()) {
  if (!arm.present()) return;
  first_ = schema.channels().size();
  for (const ArmLink& l : arm.links) {
    schema.add({"q_" + l.name, "rad", ChannelKind::kAngle, "arm", "joint angle"});
    schema.add({"dq_" + l.name, "rad/s", ChannelKind::kRate, "arm", "joint rate"});
    schema.add({"tau_" + l.name, "N m", ChannelKind::kTorque, "arm", "joint motor torque"});
    schema.add({"q_" + l.name + "_ref", "rad", ChannelKind::kAngle, "arm", "joint angle reference"});
  }
  end_effector_ = schema.channels().size();
  for (const char* axis : {"ee_x", "ee_y", "ee_z"}) {
    schema.add({axis, "m", ChannelKind::kPosition, "arm", "end effector position, world frame"});
  }
  tool_offset_m_ = arm.links.back().offset_m;
  payload_ = arm.payload.present();
  if (payload_) {
    payload_attached_ = schema.add({"payload_attached", "", ChannelKind::kOther, "arm", "1 from the pickup on, else 0"});
  }
}

void ArmChannels::write(const Multibody& tree, const MultibodyState& s, const JointVector& torque_N_m,
                        const ArmReferenceSample& reference, bool payload_attached, RowWriter& row) const {
  if (joints_ == 0) return;
  for (Eigen::Index j = 0; j < joints_; ++j) {
    const H h = first_ + static_cast<H>(4 * j);
    row.set(h, s.q_rad[j]);
    row.set(h + 1, s.qd_rad_s[j]);
    row.set(h + 2, torque_N_m[j]);
    row.set(h + 3, reference.q_rad[j]);
  }
  row.set_vector(end_effector_, end_effector_m(tree, s, tool_offset_m_));
  if (payload_) row.set(payload_attached_, payload_attached ? 1.0 : 0.0);
}

}  // namespace rotorlab
