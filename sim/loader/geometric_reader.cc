// The `controller: {type: geometric}` section read into its controller's config, once when the scene loads.
#include "sim/loader/controller_readers.h"

#include <memory>

#include "core/angles.h"
#include "core/yaml/yaml_fields.h"
#include "sim/control/geometric_controller.h"
#include "sim/spec/scene.h"

namespace rotorlab {

GeometricConfig parse_geometric_config(const YamlSection& c) {
  c.check_keys({"type", "k_x", "k_v", "k_R", "k_W", "max_tilt_deg"});
  GeometricConfig g;
  g.k_x_1_s2 = positive_gains3(c, "k_x", g.k_x_1_s2);
  g.k_v_1_s = positive_gains3(c, "k_v", g.k_v_1_s);
  g.k_R_1_s2 = positive_gains3(c, "k_R", g.k_R_1_s2);
  g.k_W_1_s = positive_gains3(c, "k_W", g.k_W_1_s);
  const double tilt_deg = c.positive("max_tilt_deg", g.max_tilt_rad * kDegPerRad);
  if (tilt_deg >= 89.0) c.fail("max_tilt_deg", "must be below 89 degrees");
  g.max_tilt_rad = tilt_deg * kRadPerDeg;
  return g;
}

// Registry factory (controller_registry.cc).
ControllerMaker read_geometric_controller(const YamlSection& section, const Scene& /*scene*/) {
  const auto config = parse_geometric_config(section);
  return [config](const Scene& s) { return std::make_unique<GeometricController>(s.airframe, config); };
}

}  // namespace rotorlab
