#pragma once
// Controller registry: scene.controller.type -> a Controller.
//
// Adding a student controller:
//   1. Write sim/my_controller.cc with a class deriving from rotorlab::Controller (controller.h), a plain
//      config struct for its gains, and a reader
//        ControllerMaker read_my_controller(const YamlSection& section, const Scene& scene)
//      that checks its keys (check_keys with "type" + yours), reads them into the config and returns
//        [config](const Scene& s) { return std::make_unique<MyController>(s.airframe, config); }
//      The reader runs once when the scene loads, so a bad key fails every command at load with file:line.
//   2. Add ONE line  X("my_controller", read_my_controller)  to ROTORLAB_CONTROLLERS in
//      sim/controller_registry.cc.
//   3. In the scene:  controller: {type: my_controller, ...your keys...}
// See sim/pd_hover_controller.cc and scenes/student_controller.yaml for a worked example.
#include <memory>
#include <string>
#include <vector>

#include "sim/controller.h"
#include "sim/controller_spec.h"
#include "sim/scene.h"

namespace rotorlab {

class YamlSection;

// Reads a controller section ("type" defaults to cascade_pid; the rest of `scene` is already read).
// Throws InputError naming file:line and the closest registered type for an unknown type, and for bad
// keys inside the section.
ControllerSpec read_controller(const YamlSection& section, const Scene& scene);
// A fresh controller for a run of `scene` (its spec's maker; cascade_pid defaults when it has none).
std::unique_ptr<Controller> make_controller(const Scene& scene);
std::vector<std::string> controller_types();

}  // namespace rotorlab
