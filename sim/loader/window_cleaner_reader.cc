// The `controller: {type: window_cleaner}` section read into its controller's config, once when the scene loads.
#include "sim/loader/controller_readers.h"

#include <memory>

#include "core/yaml/yaml_fields.h"
#include "sim/control/window_cleaner_controller.h"
#include "sim/spec/scene.h"

namespace rotorlab {

// Registry reader (controller_registry.cc): `controller: {type: window_cleaner, wall_normal, press_force_N,
// damping_N_s_m, press_from_s, cascade: {the cascade_pid keys}}`.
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
