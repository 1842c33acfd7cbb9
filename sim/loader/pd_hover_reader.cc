// The `controller: {type: pd_hover}` section read into PdHoverGains, once when the scene loads.
#include <memory>

#include "core/yaml/yaml_fields.h"
#include "sim/control/pd_hover_controller.h"
#include "sim/loader/controller_readers.h"
#include "sim/spec/scene.h"

namespace rotorlab {

// Registry reader (controller_registry.cc): the section's keys into PdHoverGains, once at load.
ControllerMaker read_pd_hover_controller(const YamlSection& c, const Scene& /*scene*/) {
  c.check_keys({"type", "kp_position", "kd_position", "kp_attitude", "kd_attitude", "max_tilt_rad"});
  PdHoverGains g;
  g.kp_position = c.positive("kp_position", g.kp_position);
  g.kd_position = c.positive("kd_position", g.kd_position);
  g.kp_attitude = c.positive("kp_attitude", g.kp_attitude);
  g.kd_attitude = c.positive("kd_attitude", g.kd_attitude);
  g.max_tilt_rad = c.positive("max_tilt_rad", g.max_tilt_rad);
  return [g](const Scene& scene) { return std::make_unique<PdHoverController>(scene.airframe, g); };
}

}  // namespace rotorlab
