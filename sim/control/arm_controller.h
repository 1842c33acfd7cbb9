#pragma once
// Arm controller block (the paper's student-designed, decoupled arm controller): per joint
//   tau = clamp(kp e + ki int(e) + kd de/dt + tau_gravity, -tau_max, tau_max),   e = q_ref - q,
// with de/dt = qd_ref - qd and tau_gravity the torque that holds the arm still against gravity at the
// base's current attitude (inverse dynamics of sim/dynamics/multibody.h at zero rates and accelerations). The
// integrator stops growing while the output saturates (conditional integration, no wind-up).
// It also predicts the wrench the arm puts on the base while it follows the reference (inverse dynamics
// with the base held still at the reference's joint accelerations): compensate_arm feeds that forward to
// the multirotor controller's output.
#include "sim/dynamics/multibody.h"
#include "sim/model/arm.h"
#include "sim/reference/arm_reference.h"

namespace rotorlab {

class ArmController {
 public:
  ArmController(const ArmControllerConfig& config, const Multibody& tree);

  // Joint torques for state s and reference ref; `integral` is the PID's integrator (the run's data, so a
  // run can be snapshotted), one per joint, updated over dt_s.
  JointVector update(const MultibodyState& s, const ArmReferenceSample& ref, double dt_s, JointVector& integral) const;
  // The arm's predicted wrench on the base, [torque about the CoG; force], base coordinates.
  SpatialVector predicted_reaction(const MultibodyState& s, const ArmReferenceSample& ref) const;
  // Gravity torque of each joint at s (what gravity compensation adds).
  JointVector gravity_torque_N_m(const MultibodyState& s) const;
  const ArmControllerConfig& config() const { return config_; }

 private:
  ArmControllerConfig config_;
  Multibody tree_;
};

}  // namespace rotorlab
