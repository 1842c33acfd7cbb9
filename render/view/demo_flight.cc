#include "render/view/demo_flight.h"

#include <cmath>

#include "core/angles.h"

namespace rotorlab {

TrajectoryTable demo_flight_table(const DemoFlightOptions& o) {
  std::vector<std::string> columns = {"t", "x", "y", "z", "qw", "qx", "qy", "qz", "x_ref", "y_ref", "z_ref"};
  for (int i = 1; i <= o.rotor_count; ++i) columns.push_back("w" + std::to_string(i));
  if (!o.joint_column.empty()) columns.push_back(o.joint_column);
  TrajectoryTable table(columns);
  const int rows = static_cast<int>(o.duration_s * o.log_rate_hz) + 1;
  constexpr double kRadius_m = 2.0, kHeight_m = 1.5, kOmega_rad_s = 0.8, kTakeoff_s = 2.0;
  for (int k = 0; k < rows; ++k) {
    const double t = k / o.log_rate_hz;
    const double climb = std::min(1.0, t / kTakeoff_s);
    const double s = climb * climb * (3.0 - 2.0 * climb);  // smooth take-off
    const double phase = kOmega_rad_s * std::max(0.0, t - kTakeoff_s);
    const double x = kRadius_m * (std::cos(phase) - 1.0), y = kRadius_m * std::sin(phase), z = kHeight_m * s;
    // Bank into the turn: centripetal acceleration w^2 r towards the centre, yaw along the path.
    const double bank_rad = t > kTakeoff_s ? std::atan(kOmega_rad_s * kOmega_rad_s * kRadius_m / 9.81) : 0.0;
    const Eigen::Quaterniond q = Eigen::AngleAxisd(phase + kPi / 2, Eigen::Vector3d::UnitZ()) *
                                 Eigen::AngleAxisd(-bank_rad, Eigen::Vector3d::UnitX());
    const double step = std::floor(t / 2.5);
    std::vector<double> row = {t, x, y, z, q.w(), q.x(), q.y(), q.z(), -step, 0.5 * step, kHeight_m};
    for (int i = 0; i < o.rotor_count; ++i) row.push_back(o.rotor_speed_rad_s * (1.0 + 0.03 * std::sin(t + i)));
    if (!o.joint_column.empty()) row.push_back(0.8 * std::sin(1.5 * t));
    table.append(row);
  }
  return table;
}

TrajectoryTable hover_table(const Eigen::Vector3d& position_m, const Eigen::Vector3d& roll_pitch_yaw_rad,
                            int rotor_count, double rotor_speed_rad_s, double duration_s) {
  std::vector<std::string> columns = {"t", "x", "y", "z", "roll", "pitch", "yaw"};
  for (int i = 1; i <= rotor_count; ++i) columns.push_back("w" + std::to_string(i));
  TrajectoryTable table(columns);
  for (double t : {0.0, duration_s}) {
    std::vector<double> row = {t, position_m.x(), position_m.y(), position_m.z(),
                               roll_pitch_yaw_rad.x(), roll_pitch_yaw_rad.y(), roll_pitch_yaw_rad.z()};
    row.resize(columns.size(), rotor_speed_rad_s);
    table.append(row);
  }
  return table;
}

Airframe demo_airframe(const std::string& preset, double arm_length_m) {
  Airframe a;
  a.name = preset;
  a.mass_kg = 1.0;
  a.arm_length_m = arm_length_m;
  RotorDefaults d;
  d.thrust_factor_N_s2 = 1e-5;
  d.drag_factor_N_m_s2 = 1e-7;
  d.max_speed_rad_s = 1000.0;
  d.propeller_radius_m = 0.12;
  a.rotors = preset_rotors(preset, arm_length_m, d);
  return a;
}

}  // namespace rotorlab
