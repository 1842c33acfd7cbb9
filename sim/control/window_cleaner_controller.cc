#include "sim/control/window_cleaner_controller.h"


namespace rotorlab {

WindowCleanerController::WindowCleanerController(const Airframe& airframe, const WindowCleanerConfig& config)
    : config_(config), mass_kg_(airframe.mass_kg), cascade_(airframe, config.cascade) {
  config_.wall_normal.normalize();
}

ControlOutput WindowCleanerController::update(const State& s, const ReferenceSample& ref, double dt_s) {
  const bool pressing = s.t_s >= config_.press_from_s;
  ReferenceSample r = ref;
  if (pressing) {
    const Eigen::Vector3d& n = config_.wall_normal;
    const double v_n = s.velocity_m_s.dot(n);
    // No error along n for the position and velocity loops; the push as their feedforward.
    r.position_m += (s.position_m - ref.position_m).dot(n) * n;
    r.velocity_m_s += (v_n - ref.velocity_m_s.dot(n)) * n;
    const double a_n = (-config_.press_force_N - config_.damping_N_s_m * v_n) / mass_kg_;
    r.acceleration_m_s2 += (a_n - ref.acceleration_m_s2.dot(n)) * n;
  }
  ControlOutput out = cascade_.update(s, r, dt_s);
  out.logged.resize(1);
  out.logged[0] = pressing ? config_.press_force_N : 0.0;
  return out;
}

std::vector<Channel> WindowCleanerController::extra_channels() const {
  return {{"press_force_cmd", "N", ChannelKind::kForce, "contact"}};
}


}  // namespace rotorlab
