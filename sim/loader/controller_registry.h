#pragma once
// Controller registry: scene.controller.type -> a Controller.
//
// Adding a student controller:
//   1. Write sim/control/my_controller.{h,cc}: a class deriving from rotorlab::Controller
//      (sim/control/controller.h) and a plain config struct for its gains. No YAML there.
//   2. Write sim/loader/my_controller_reader.cc with the reader, declared in controller_readers.h:
//        ControllerMaker read_my_controller(const YamlSection& section, const Scene& scene)
//      that checks its keys (check_keys with "type" + yours), reads them into the config and returns
//        [config](const Scene& s) { return std::make_unique<MyController>(s.airframe, config); }
//      The reader runs once when the scene loads, so a bad key fails every command at load with file:line.
//   3. Add ONE line  X("my_controller", read_my_controller) \  to ROTORLAB_CONTROLLERS in
//      sim/loader/controller_registry.cc (every line of that list but the last ends in a backslash).
//   4. In the scene:  controller: {type: my_controller, ...your keys...}
// See sim/control/pd_hover_controller.h, sim/loader/pd_hover_reader.cc and scenes/student_controller.yaml
// for a worked example.
#include <memory>
#include <string>
#include <vector>

#include "sim/control/controller.h"
#include "sim/spec/controller_spec.h"
#include "sim/spec/scene.h"

namespace rotorlab {

class YamlSection;

// Reads a controller section ("type" defaults to cascade_pid; the rest of `scene` is already read).
// Throws InputError naming file:line and the closest registered type for an unknown type, and for bad
// keys inside the section.
ControllerSpec read_controller(const YamlSection& section, const Scene& scene);
std::vector<std::string> controller_types();

}  // namespace rotorlab
