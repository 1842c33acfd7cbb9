#include "sim/control/geometric_controller.h"

#include <algorithm>
#include <cmath>
#include <memory>

#include "core/angles.h"
#include "sim/control/tracking_limits.h"

namespace rotorlab {

Eigen::Matrix3d geometric_desired_rotation(const Eigen::Vector3d& force_N, double yaw_rad) {
  const Eigen::Vector3d b3 = force_N.normalized();
  const Eigen::Vector3d b1c(std::cos(yaw_rad), std::sin(yaw_rad), 0.0);
  const Eigen::Vector3d b2 = b3.cross(b1c).normalized();
  Eigen::Matrix3d r;
  r << b2.cross(b3), b2, b3;
  return r;
}

Eigen::Vector3d attitude_error(const Eigen::Matrix3d& r_d, const Eigen::Matrix3d& r) {
  return 0.5 * vee(r_d.transpose() * r - r.transpose() * r_d);  // the argument is skew already
}

GeometricController::GeometricController(const Airframe& airframe, const GeometricConfig& config)
    : config_(config),
      mass_kg_(airframe.mass_kg),
      gravity_m_s2_(airframe.gravity_m_s2),
      inertia_(airframe.inertia_kg_m2),
      inverse_mixer_(airframe.rotors) {}

std::vector<Channel> GeometricController::extra_channels() const {
  return {{"e_R_x", "", ChannelKind::kOther, "controller"},     {"e_R_y", "", ChannelKind::kOther, "controller"},
          {"e_R_z", "", ChannelKind::kOther, "controller"},     {"e_W_x", "rad/s", ChannelKind::kRate, "controller"},
          {"e_W_y", "rad/s", ChannelKind::kRate, "controller"}, {"e_W_z", "rad/s", ChannelKind::kRate, "controller"}};
}

Eigen::Vector3d GeometricController::desired_force(const State& s, const ReferenceSample& ref) const {
  const Eigen::Vector3d e_x = s.position_m - ref.position_m;
  const Eigen::Vector3d e_v = s.velocity_m_s - ref.velocity_m_s;
  const Eigen::Vector3d a = -config_.k_x_1_s2.cwiseProduct(e_x) - config_.k_v_1_s.cwiseProduct(e_v) +
                            Eigen::Vector3d(0.0, 0.0, gravity_m_s2_) + ref.acceleration_m_s2;
  return tilt_limited_force(mass_kg_ * a, mass_kg_ * gravity_m_s2_, config_.max_tilt_rad);
}

ControlOutput GeometricController::update(const State& s, const ReferenceSample& ref, double /*dt_s*/) {
  const Eigen::Matrix3d r = s.attitude.toRotationMatrix();
  const Eigen::Vector3d f_d = desired_force(s, ref);
  const Eigen::Matrix3d r_d = geometric_desired_rotation(f_d, ref.yaw_rad);
  const FlatAttitude flat = reference_attitude(ref, gravity_m_s2_);
  const Eigen::Matrix3d rt_rd = r.transpose() * r_d;
  const Eigen::Vector3d& w = s.body_rates_rad_s;
  const Eigen::Vector3d w_d_body = rt_rd * flat.body_rates_rad_s;  // R^T R_d W_d
  const Eigen::Vector3d e_r = attitude_error(r_d, r);
  const Eigen::Vector3d e_w = w - w_d_body;
  const Eigen::Vector3d alpha = -config_.k_R_1_s2.cwiseProduct(e_r) - config_.k_W_1_s.cwiseProduct(e_w) -
                                (hat(w) * w_d_body - rt_rd * flat.body_accel_rad_s2);
  ControlOutput out;
  // f = F_d . R e3 <= 0 upside down; a small floor keeps a collective from which the inverse mixer can
  // make the righting torque (rotors only push one way: with zero thrust there is no torque either).
  out.thrust_N = std::max(kMinThrustFraction * mass_kg_ * gravity_m_s2_, f_d.dot(r.col(2)));
  out.torque_N_m = inertia_ * alpha + w.cross(inertia_ * w);
  out.rotor_speed_cmd_rad_s = inverse_mixer_.speeds(out.thrust_N, out.torque_N_m);
  out.logged.resize(6);
  out.logged << e_r, e_w;
  return out;
}


}  // namespace rotorlab
