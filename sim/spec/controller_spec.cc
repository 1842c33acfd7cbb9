#include "sim/spec/controller_spec.h"

#include "sim/control/cascade_pid_controller.h"
#include "sim/spec/scene.h"

namespace rotorlab {

std::unique_ptr<Controller> make_controller(const Scene& scene) {
  if (!scene.controller.make) return std::make_unique<CascadePidController>(scene.airframe, default_cascade_pid_config());
  return scene.controller.make(scene);
}

}  // namespace rotorlab
