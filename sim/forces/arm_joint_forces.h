#pragma once
// ArmJointForces: the arm's passive joint torques, as one force element (MuJoCo's passive forces):
//   viscous damping       tau_j = -b_j qd_j
//   soft limits           tau_j = -k (q_j - upper_j) - d qd_j   above the upper limit (and likewise below
//                         the lower one; nothing in between), a stiff spring and damper rather than a
//                         constraint, so RK4 and Euler integrate it like any other force.
// The constants come from the model's arm (sim/model/arm.h); without an arm it adds nothing.
#include "sim/forces/force_element.h"

namespace rotorlab {

class ArmJointForces final : public ForceElement {
 public:
  const char* name() const override { return "arm_joints"; }
  void add_forces(const ForceInput& in, ForceAccumulator& acc) const override;
};

// The torque of one joint's damping and soft limits at angle q and rate qd.
double arm_joint_torque_N_m(const ArmConfig& arm, size_t joint, double q_rad, double qd_rad_s);

}  // namespace rotorlab
