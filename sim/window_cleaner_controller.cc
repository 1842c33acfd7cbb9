#include "sim/window_cleaner_controller.h"

#include "sim/controller_spec.h"
#include "sim/scene.h"
#include "sim/yaml_fields.h"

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

// Registry reader (controller_registry.cc).
ControllerMaker read_window_cleaner_controller(const YamlSection& c, const Scene& /*scene*/) {
  c.check_keys({"type", "wall_normal", "press_force_N", "damping_N_s_m", "press_from_s", "cascade"});
  WindowCleanerConfig config;
  if (c.has("cascade")) config.cascade = parse_cascade_pid_config(c.child("cascade"));
  config.wall_normal = c.vec3("wall_normal", config.wall_normal);
  if (!(config.wall_normal.norm() > 1e-9)) c.fail("wall_normal", "must not be zero; allowed: the wall's outward normal, e.g. [-1, 0, 0]");
  config.press_force_N = c.positive("press_force_N", config.press_force_N);
  config.damping_N_s_m = c.positive("damping_N_s_m", config.damping_N_s_m);
  config.press_from_s = c.number("press_from_s", config.press_from_s);
  if (config.press_from_s < 0.0) c.fail("press_from_s", "must be >= 0 s");
  return [config](const Scene& s) { return std::make_unique<WindowCleanerController>(s.airframe, config); };
}

}  // namespace rotorlab
