#include "sim/controller_registry.h"

#include "sim/input_error.h"

// The list of controllers: X(type name used in scenes, factory function).
// A new controller is one more line here (its factory lives in its own file).
#define ROTORLAB_CONTROLLERS(X)                    \
  X("cascade_pid", make_cascade_pid_controller)    \
  X("open_loop", make_open_loop_controller)        \
  X("pd_hover", make_pd_hover_controller)          \
  X("window_cleaner", make_window_cleaner_controller)

namespace rotorlab {

#define ROTORLAB_DECLARE_FACTORY(type, factory) std::unique_ptr<Controller> factory(const Scene& scene);
ROTORLAB_CONTROLLERS(ROTORLAB_DECLARE_FACTORY)
#undef ROTORLAB_DECLARE_FACTORY

namespace {

struct Entry {
  const char* type;
  std::unique_ptr<Controller> (*make)(const Scene&);
};

#define ROTORLAB_ENTRY(type, factory) Entry{type, &factory},
const Entry kEntries[] = {ROTORLAB_CONTROLLERS(ROTORLAB_ENTRY)};
#undef ROTORLAB_ENTRY

}  // namespace

std::vector<std::string> controller_types() {
  std::vector<std::string> out;
  for (const Entry& e : kEntries) out.emplace_back(e.type);
  return out;
}

std::unique_ptr<Controller> make_controller(const Scene& scene) {
  const std::string type = scene.controller.choice("type", controller_types(), "cascade_pid");
  for (const Entry& e : kEntries) {
    if (type == e.type) return e.make(scene);
  }
  throw InputError("unreachable: controller type " + type);
}

}  // namespace rotorlab
