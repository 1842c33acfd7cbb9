// The `controller: {type: open_loop}` section read into its controller's config, once when the scene loads.
#include "sim/loader/controller_readers.h"

#include <memory>
#include <string>

#include "core/yaml/yaml_fields.h"
#include "sim/control/open_loop_controller.h"
#include "sim/spec/scene.h"

namespace rotorlab {

std::vector<OpenLoopEntry> parse_open_loop_schedule(const YamlSection& c, const Scene& scene) {
  c.check_keys({"type", "schedule"});
  const auto n = static_cast<Eigen::Index>(scene.airframe.rotors.size());
  std::vector<OpenLoopEntry> out;
  for (const YamlSection& e : c.items("schedule")) {
    e.check_keys({"t", "rotor_speeds", "thrust", "torque"});
    OpenLoopEntry entry;
    entry.t_s = e.number("t");
    if (!out.empty() && !(entry.t_s > out.back().t_s)) {
      e.fail("t", "times must increase strictly from one entry to the next");
    }
    entry.by_rotor_speeds = e.has("rotor_speeds");
    if (entry.by_rotor_speeds == (e.has("thrust") || e.has("torque"))) {
      e.fail("", "give either rotor_speeds [rad/s, one per rotor] or thrust [N] and torque [N m]");
    }
    if (entry.by_rotor_speeds) {
      const std::vector<double> w = e.numbers("rotor_speeds");
      if (static_cast<Eigen::Index>(w.size()) != n) {
        e.fail("rotor_speeds", "has " + std::to_string(w.size()) + " values; the airframe has " +
                                   std::to_string(n) + " rotors");
      }
      entry.rotor_speeds_rad_s = Eigen::Map<const Eigen::VectorXd>(w.data(), n);
      if (entry.rotor_speeds_rad_s.minCoeff() < 0.0) e.fail("rotor_speeds", "must be >= 0 rad/s");
    } else {
      entry.thrust_N = e.number("thrust", 0.0);
      entry.torque_N_m = e.vec3("torque", Eigen::Vector3d::Zero());
    }
    out.push_back(entry);
  }
  if (out.empty()) c.fail("schedule", "needs at least one entry");
  return out;
}

// Registry reader (controller_registry.cc).
ControllerMaker read_open_loop_controller(const YamlSection& section, const Scene& scene) {
  const std::vector<OpenLoopEntry> schedule = parse_open_loop_schedule(section, scene);
  return [schedule](const Scene& s) { return std::make_unique<OpenLoopController>(s.airframe, schedule); };
}

}  // namespace rotorlab
