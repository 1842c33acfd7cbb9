#include "sim/forces/arm_joint_forces.h"

namespace rotorlab {

double arm_joint_torque_N_m(const ArmConfig& arm, size_t joint, double q_rad, double qd_rad_s) {
  const ArmLink& l = arm.links[joint];
  double tau = -l.damping_N_m_s_rad * qd_rad_s;
  const double beyond = q_rad > l.upper_rad ? q_rad - l.upper_rad : q_rad < l.lower_rad ? q_rad - l.lower_rad : 0.0;
  if (beyond != 0.0) tau -= arm.limit_stiffness_N_m_rad * beyond + arm.limit_damping_N_m_s_rad * qd_rad_s;
  return tau;
}

void ArmJointForces::add_forces(const ForceInput& in, ForceAccumulator& acc) const {
  const StateLayout& layout = in.model.layout();
  const ArmConfig& arm = in.model.arm();
  for (Eigen::Index j = 0; j < layout.joint_count(); ++j) {
    acc.joint_torque_N_m[j] += arm_joint_torque_N_m(arm, static_cast<size_t>(j), layout.joint_q(in.x)[j], layout.joint_qd(in.x)[j]);
  }
}

}  // namespace rotorlab
