#pragma once
// ControllerSpec: the scene's controller section as read once at load. The registry entry of its type
// (sim/loader/controller_registry.h) parses the section into that controller's own typed config and returns a
// maker that holds it, so nothing after loading reads YAML and every run gets a fresh controller.
#include <functional>
#include <memory>
#include <string>

#include "sim/control/controller.h"

namespace rotorlab {

struct Scene;

using ControllerMaker = std::function<std::unique_ptr<Controller>(const Scene& scene)>;

struct ControllerSpec {
  std::string type = "cascade_pid";
  ControllerMaker make;  // empty: cascade_pid with its default gains (a scene built in code)
};

// A fresh controller for a run of `scene` (its spec's maker; cascade_pid defaults when it has none).
std::unique_ptr<Controller> make_controller(const Scene& scene);

}  // namespace rotorlab
