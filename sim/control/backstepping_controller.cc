#include "sim/control/backstepping_controller.h"

#include <algorithm>
#include <cmath>
#include <memory>
#include <string>

#include "core/angles.h"
#include "sim/control/tracking_limits.h"
#include "sim/reference/flat_reference.h"

namespace rotorlab {
namespace {

// Euler kinematics (ZYX): w = W(eta) eta', and W' for the Euler rates eta'.
Eigen::Matrix3d euler_w(const Eigen::Vector3d& eta) {
  const double sr = std::sin(eta.x()), cr = std::cos(eta.x()), sp = std::sin(eta.y()), cp = std::cos(eta.y());
  Eigen::Matrix3d w;
  w << 1.0, 0.0, -sp, 0.0, cr, sr * cp, 0.0, -sr, cr * cp;
  return w;
}

Eigen::Matrix3d euler_w_dot(const Eigen::Vector3d& eta, const Eigen::Vector3d& eta_dot) {
  const double sr = std::sin(eta.x()), cr = std::cos(eta.x()), sp = std::sin(eta.y()), cp = std::cos(eta.y());
  const double dr = eta_dot.x(), dp = eta_dot.y();
  Eigen::Matrix3d w;
  w << 0.0, 0.0, -cp * dp, 0.0, -sr * dr, cr * cp * dr - sr * sp * dp, 0.0, -cr * dr, -sr * cp * dr - cr * sp * dp;
  return w;
}

}  // namespace

Eigen::Vector3d backstepping_law(const Eigen::Vector3d& z1, const Eigen::Vector3d& x2, const Eigen::Vector3d& x1_d_dot,
                                 const Eigen::Vector3d& x1_d_ddot, const Eigen::Vector3d& a1,
                                 const Eigen::Vector3d& a2) {
  const Eigen::Vector3d z2 = x2 - x1_d_dot - a1.cwiseProduct(z1);
  return z1 - a1.cwiseProduct(z2 + a1.cwiseProduct(z1)) - a2.cwiseProduct(z2) + x1_d_ddot;
}

BacksteppingController::BacksteppingController(const Airframe& airframe, const BacksteppingConfig& config)
    : config_(config),
      mass_kg_(airframe.mass_kg),
      gravity_m_s2_(airframe.gravity_m_s2),
      inertia_(airframe.inertia_kg_m2),
      inverse_mixer_(airframe.rotors) {}

std::vector<Channel> BacksteppingController::extra_channels() const {
  return {{"roll_d", "rad", ChannelKind::kAngle, "controller"}, {"pitch_d", "rad", ChannelKind::kAngle, "controller"}};
}

ControlOutput BacksteppingController::update(const State& s, const ReferenceSample& ref, double /*dt_s*/) {
  // Position channels: u is the acceleration (b = 1, f = -g e3 absorbed in F_d).
  const Eigen::Vector3d a_d = backstepping_law(ref.position_m - s.position_m, s.velocity_m_s, ref.velocity_m_s,
                                               ref.acceleration_m_s2, config_.position_a1_1_s, config_.position_a2_1_s);
  const double weight_N = mass_kg_ * gravity_m_s2_;
  const Eigen::Vector3d f_d = tilt_limited_force(mass_kg_ * a_d + Eigen::Vector3d(0.0, 0.0, weight_N), weight_N,
                                            config_.max_tilt_rad);
  const Eigen::Vector3d b = f_d.normalized();
  // Inverted with the MEASURED yaw: the translational dynamics x'' = (cos r sin p cos y + sin r sin y) U1/m, ...
  // hold the real yaw, so during a yaw step the tilt still points where the force is wanted.
  const double yaw = s.roll_pitch_yaw_rad.z(), cy = std::cos(yaw), sy = std::sin(yaw);
  const Eigen::Vector3d eta_d(std::asin(std::clamp(b.x() * sy - b.y() * cy, -1.0, 1.0)),
                              std::atan2(b.x() * cy + b.y() * sy, b.z()), ref.yaw_rad);
  // B&S's altitude law U1 = m (z'' + g) / (cos roll cos pitch); faded out past 60 degrees so an upside-down
  // vehicle does not push itself into the ground.
  const Eigen::Vector3d& eta = s.roll_pitch_yaw_rad;
  const double tilt_cos = std::cos(eta.x()) * std::cos(eta.y());
  const double thrust_N = tilt_cos >= 0.5 ? f_d.z() / tilt_cos : 4.0 * f_d.z() * std::max(tilt_cos, 0.0);
  // Attitude channels on the exact Euler kinematics w = W eta'. x1_d', x1_d'': the Euler rates of the
  // reference's own attitude (flat_reference.h), so a curved path is followed without lag.
  const FlatAttitude flat = reference_attitude(ref, gravity_m_s2_, Heading::kZyx);
  const Eigen::Vector3d eta_r(std::atan2(flat.rotation(2, 1), flat.rotation(2, 2)),
                              std::asin(std::clamp(-flat.rotation(2, 0), -1.0, 1.0)),
                              std::atan2(flat.rotation(1, 0), flat.rotation(0, 0)));
  const Eigen::Matrix3d w_r = euler_w(eta_r);
  const Eigen::Vector3d eta_r_dot = w_r.inverse() * flat.body_rates_rad_s;
  const Eigen::Vector3d eta_r_ddot =
      w_r.inverse() * (flat.body_accel_rad_s2 - euler_w_dot(eta_r, eta_r_dot) * eta_r_dot);
  const Eigen::Matrix3d w_of_eta = euler_w(eta);
  const Eigen::Vector3d& w = s.body_rates_rad_s;
  const Eigen::Vector3d eta_dot = w_of_eta.inverse() * w;
  Eigen::Vector3d z1 = eta_d - eta;
  for (int i = 0; i < 3; ++i) z1[i] = wrap_angle_rad(z1[i]);
  const Eigen::Vector3d eta_ddot = backstepping_law(z1, eta_dot, eta_r_dot, eta_r_ddot, config_.attitude_a1_1_s,
                                                    config_.attitude_a2_1_s);
  const Eigen::Vector3d w_accel = w_of_eta * eta_ddot + euler_w_dot(eta, eta_dot) * eta_dot;
  ControlOutput out;
  out.thrust_N = std::max(kMinThrustFraction * weight_N, thrust_N);  // torque needs some collective
  out.torque_N_m = inertia_ * w_accel + w.cross(inertia_ * w);
  out.rotor_speed_cmd_rad_s = inverse_mixer_.speeds(out.thrust_N, out.torque_N_m);
  out.logged.resize(2);
  out.logged << eta_d.x(), eta_d.y();
  return out;
}


}  // namespace rotorlab
