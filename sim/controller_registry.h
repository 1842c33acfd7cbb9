#pragma once
// Controller registry: scene.controller.type -> a Controller.
//
// Adding a student controller:
//   1. Write sim/my_controller.cc with a class deriving from rotorlab::Controller (controller.h) and a
//      factory   std::unique_ptr<Controller> make_my_controller(const Scene& scene)
//      that reads its own keys from scene.controller (YamlSection; call check_keys with "type" + yours).
//   2. Add ONE line  X("my_controller", make_my_controller)  to ROTORLAB_CONTROLLERS in
//      sim/controller_registry.cc.
//   3. In the scene:  controller: {type: my_controller, ...your keys...}
// See sim/pd_hover_controller.cc and scenes/student_controller.yaml for a worked example.
#include <memory>
#include <string>
#include <vector>

#include "sim/controller.h"
#include "sim/scene.h"

namespace rotorlab {

// Reads scene.controller ("type" defaults to cascade_pid). Throws InputError naming file:line and the
// closest registered type for an unknown type, and for bad keys inside the section.
std::unique_ptr<Controller> make_controller(const Scene& scene);
std::vector<std::string> controller_types();

}  // namespace rotorlab
