#include "sim/control/arm_controller.h"

#include <algorithm>
#include <cmath>

namespace rotorlab {

ArmController::ArmController(const ArmControllerConfig& config, const Multibody& tree) : config_(config), tree_(tree) {}

JointVector ArmController::gravity_torque_N_m(const MultibodyState& s) const {
  MultibodyState still = s;
  still.base_rates_rad_s.setZero();
  still.base_velocity_m_s.setZero();
  still.qd_rad_s.setZero();
  MultibodyAcceleration none;
  none.base.setZero();
  none.qdd_rad_s2 = JointVector::Zero(s.q_rad.size());
  SpatialVector base_wrench;
  JointVector tau;
  tree_.inverse_dynamics(still, none, base_wrench, tau);
  return tau;
}

JointVector ArmController::update(const MultibodyState& s, const ArmReferenceSample& ref, double dt_s,
                                  JointVector& integral) const {
  const JointVector error = ref.q_rad - s.q_rad;
  const JointVector rate_error = ref.qd_rad_s - s.qd_rad_s;
  JointVector tau = config_.kp_N_m_rad * error + config_.kd_N_m_s_rad * rate_error + config_.ki_N_m_rad_s * integral;
  if (config_.gravity_compensation) tau += gravity_torque_N_m(s);
  const double limit = config_.torque_limit_N_m;
  for (Eigen::Index j = 0; j < tau.size(); ++j) {
    const bool saturated = std::abs(tau[j]) >= limit;
    // Conditional integration: only while the output is not pushed further into its limit.
    if (!saturated || (tau[j] > 0.0) != (error[j] > 0.0)) integral[j] += error[j] * dt_s;
    tau[j] = std::clamp(tau[j], -limit, limit);
  }
  return tau;
}

SpatialVector ArmController::predicted_reaction(const MultibodyState& s, const ArmReferenceSample& ref) const {
  MultibodyState held = s;  // the vehicle's controller keeps the base still: no base acceleration
  held.qd_rad_s = ref.qd_rad_s;
  held.q_rad = ref.q_rad;
  MultibodyAcceleration acc;
  acc.base.setZero();
  acc.qdd_rad_s2 = ref.qdd_rad_s2;
  SpatialVector base_wrench, arm_on_base;
  JointVector tau;
  tree_.inverse_dynamics(held, acc, base_wrench, tau, &arm_on_base);
  return arm_on_base;
}

}  // namespace rotorlab
