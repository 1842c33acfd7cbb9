#include "sim/planar/planar_controller.h"

#include <algorithm>
#include <cmath>

namespace rotorlab {
namespace {

// PID with derivative on the measurement's known rate.
double run(Pid3& pid, double error, double measurement_rate, double dt_s) {
  return pid.update_with_rate(Eigen::Vector3d(error, 0.0, 0.0), Eigen::Vector3d(measurement_rate, 0.0, 0.0),
                              dt_s)
      .x();
}

}  // namespace

PlanarController::PlanarController(const PlanarParameters& parameters, PlanarMode mode,
                                   const PlanarGains& gains)
    : p_(parameters),
      mode_(mode),
      gains_(gains),
      pitch_(gains.pitch),
      pitch_rate_(gains.pitch_rate),
      x_(gains.x),
      vx_(gains.vx),
      height_(gains.height),
      vz_(gains.vz) {}

PlanarInput PlanarController::update(const PlanarState& s, const PlanarReference& ref, double dt_s,
                                     double& theta_ref_rad) {
  const double g = p_.gravity_m_s2;
  const double vmax = gains_.max_speed_m_s;
  theta_ref_rad = ref.theta_rad;
  if (mode_ == PlanarMode::kPosition || mode_ == PlanarMode::kFull) {
    const double vx_d = std::clamp(run(x_, ref.x_m - s[0], s[3], dt_s), -vmax, vmax);
    const double ax_d = run(vx_, vx_d - s[3], 0.0, dt_s);
    theta_ref_rad = std::clamp(std::atan(ax_d / g), -gains_.max_pitch_rad, gains_.max_pitch_rad);
  }
  // Pitch cascade: angle -> rate -> angular acceleration.
  const double q_d = run(pitch_, theta_ref_rad - s[2], s[5], dt_s);
  const double alpha_d = run(pitch_rate_, q_d - s[5], 0.0, dt_s);
  PlanarInput u;
  u.torque_N_m = p_.inertia_yy_kg_m2 * alpha_d;
  const double cos_theta = std::max(0.1, std::cos(s[2]));
  double up_accel = 0.0;  // height acceleration asked for (0: hold height, eq. 11)
  if (mode_ == PlanarMode::kHeight || mode_ == PlanarMode::kFull) {
    const double height = -s[1], height_rate = -s[4];
    const double vh_d = std::clamp(run(height_, ref.height_m - height, height_rate, dt_s), -vmax, vmax);
    up_accel = std::max(-0.8 * g, run(vz_, vh_d - height_rate, 0.0, dt_s));
  }
  u.thrust_N = p_.mass_kg * (g + up_accel) / cos_theta;
  return u;
}

}  // namespace rotorlab
