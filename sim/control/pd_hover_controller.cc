#include "sim/control/pd_hover_controller.h"

#include <algorithm>
#include <cmath>

#include "core/angles.h"

namespace rotorlab {

ControlOutput PdHoverController::update(const State& s, const ReferenceSample& ref, double /*dt_s*/) {
  const double g = airframe_.gravity_m_s2;
  // Desired acceleration (world) from a PD law on position.
  const Eigen::Vector3d a = gains_.kp_position * (ref.position_m - s.position_m) +
                            gains_.kd_position * (ref.velocity_m_s - s.velocity_m_s) +
                            ref.acceleration_m_s2;
  // Small-angle inversion: pitch tilts thrust to +x_body, negative roll to +y_body.
  const double yaw = s.roll_pitch_yaw_rad.z();
  const double ax_body = std::cos(yaw) * a.x() + std::sin(yaw) * a.y();
  const double ay_body = -std::sin(yaw) * a.x() + std::cos(yaw) * a.y();
  const double tilt = gains_.max_tilt_rad;
  const Eigen::Vector3d attitude_d(std::clamp(-ay_body / g, -tilt, tilt),
                                   std::clamp(ax_body / g, -tilt, tilt), ref.yaw_rad);
  Eigen::Vector3d error = attitude_d - s.roll_pitch_yaw_rad;
  error.z() = wrap_angle_rad(error.z());
  const Eigen::Vector3d alpha = gains_.kp_attitude * error - gains_.kd_attitude * s.body_rates_rad_s;
  ControlOutput out;
  const double tilt_cos = std::max(0.5, std::cos(s.roll_pitch_yaw_rad.x()) * std::cos(s.roll_pitch_yaw_rad.y()));
  out.thrust_N = std::max(0.0, airframe_.mass_kg * (g + a.z()) / tilt_cos);
  out.torque_N_m = airframe_.inertia_kg_m2 * alpha;
  out.rotor_speed_cmd_rad_s = inverse_mixer_.speeds(out.thrust_N, out.torque_N_m);
  out.logged = attitude_d.head<2>();
  return out;
}

}  // namespace rotorlab
