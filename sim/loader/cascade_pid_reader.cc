// The `controller: {type: cascade_pid}` section read into its controller's config, once when the scene loads.
#include "sim/loader/controller_readers.h"

#include <Eigen/LU>
#include <memory>
#include <string>

#include "core/angles.h"
#include "core/yaml/yaml_fields.h"
#include "sim/control/cascade_pid_controller.h"
#include "sim/loader/scene_pid.h"
#include "sim/model/mixer.h"
#include "sim/spec/scene.h"

namespace rotorlab {

namespace {

constexpr double kDegToRad = kRadPerDeg;

}  // namespace

CascadePidConfig parse_cascade_pid_config(const YamlSection& controller) {
  controller.check_keys({"type", "position", "velocity", "attitude", "rate", "max_tilt_deg",
                         "max_speed_xy_m_s", "max_speed_z_m_s", "max_tilt_rate_rad_s",
                         "max_yaw_rate_rad_s", "fully_actuated", "landing"});
  CascadePidConfig c = default_cascade_pid_config();
  c.position = read_pid_gains(controller, "position", c.position);
  c.velocity = read_pid_gains(controller, "velocity", c.velocity);
  c.attitude = read_pid_gains(controller, "attitude", c.attitude);
  c.rate = read_pid_gains(controller, "rate", c.rate);
  const double tilt_deg = controller.positive("max_tilt_deg", c.max_tilt_rad / kDegToRad);
  if (tilt_deg >= 89.0) controller.fail("max_tilt_deg", "must be below 89 degrees");
  c.max_tilt_rad = tilt_deg * kDegToRad;
  c.max_speed_xy_m_s = controller.positive("max_speed_xy_m_s", c.max_speed_xy_m_s);
  c.max_speed_z_m_s = controller.positive("max_speed_z_m_s", c.max_speed_z_m_s);
  c.max_tilt_rate_rad_s = controller.positive("max_tilt_rate_rad_s", c.max_tilt_rate_rad_s);
  c.max_yaw_rate_rad_s = controller.positive("max_yaw_rate_rad_s", c.max_yaw_rate_rad_s);
  c.fully_actuated = controller.boolean("fully_actuated", c.fully_actuated);
  if (controller.has("landing")) {
    const YamlSection landing = controller.child("landing");
    landing.check_keys({"enabled", "detect_s", "spin_down_s"});
    c.landing_enabled = landing.boolean("enabled", c.landing_enabled);
    c.landing_detect_s = landing.positive("detect_s", c.landing_detect_s);
    c.landing_spin_down_s = landing.positive("spin_down_s", c.landing_spin_down_s);
  }
  return c;
}

// Registry reader (controller_registry.cc).
ControllerMaker read_cascade_pid_controller(const YamlSection& section, const Scene& scene) {
  const CascadePidConfig config = parse_cascade_pid_config(section);
  if (config.fully_actuated) {
    const Eigen::MatrixXd h = mixer_matrix(scene.airframe.rotors);
    const auto rank = Eigen::FullPivLU<Eigen::MatrixXd>(h).rank();
    if (rank < 6) {
      section.fail("fully_actuated", "needs an airframe whose mixer H has rank 6 (tilted rotors, e.g. "
                                              "scenes/tilted_hexa.yaml); this one has rank " +
                                                  std::to_string(rank));
    }
  }
  return [config](const Scene& s) { return std::make_unique<CascadePidController>(s.airframe, config); };
}

}  // namespace rotorlab
