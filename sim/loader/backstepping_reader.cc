// The `controller: {type: backstepping}` section read into its controller's config, once when the scene loads.
#include "sim/loader/controller_readers.h"

#include <memory>
#include <string>

#include "core/angles.h"
#include "core/yaml/yaml_fields.h"
#include "sim/control/backstepping_controller.h"
#include "sim/spec/scene.h"

namespace rotorlab {

namespace {

void parse_pair(const YamlSection& c, const std::string& key, Eigen::Vector3d& a1, Eigen::Vector3d& a2) {
  if (!c.has(key)) return;
  const YamlSection s = c.child(key);
  s.check_keys({"a1", "a2"});
  a1 = positive_gains3(s, "a1", a1);
  a2 = positive_gains3(s, "a2", a2);
}

}  // namespace

BacksteppingConfig parse_backstepping_config(const YamlSection& c) {
  c.check_keys({"type", "position", "attitude", "max_tilt_deg"});
  BacksteppingConfig g;
  parse_pair(c, "position", g.position_a1_1_s, g.position_a2_1_s);
  parse_pair(c, "attitude", g.attitude_a1_1_s, g.attitude_a2_1_s);
  const double tilt_deg = c.positive("max_tilt_deg", g.max_tilt_rad * kDegPerRad);
  if (tilt_deg >= 89.0) c.fail("max_tilt_deg", "must be below 89 degrees");
  g.max_tilt_rad = tilt_deg * kRadPerDeg;
  return g;
}

// Registry factory (controller_registry.cc).
ControllerMaker read_backstepping_controller(const YamlSection& section, const Scene& /*scene*/) {
  const auto config = parse_backstepping_config(section);
  return [config](const Scene& s) { return std::make_unique<BacksteppingController>(s.airframe, config); };
}

}  // namespace rotorlab
