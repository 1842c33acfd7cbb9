#include "sim/loader/controller_registry.h"

#include "core/input_error.h"
#include "core/yaml/yaml_fields.h"
#include "sim/loader/controller_readers.h"

// The list of controllers: X(type name used in scenes, reader function).
// A new controller is one more line here (its reader lives in its own file, declared in
// controller_readers.h). Every line but the last ends in a backslash.
#define ROTORLAB_CONTROLLERS(X)                    \
  X("cascade_pid", read_cascade_pid_controller)    \
  X("geometric", read_geometric_controller)        \
  X("backstepping", read_backstepping_controller)  \
  X("open_loop", read_open_loop_controller)        \
  X("pd_hover", read_pd_hover_controller)          \
  X("window_cleaner", read_window_cleaner_controller)

namespace rotorlab {

namespace {

struct Entry {
  const char* type;
  ControllerMaker (*read)(const YamlSection&, const Scene&);
};

#define ROTORLAB_ENTRY(type, reader) Entry{type, &reader},
const Entry kEntries[] = {ROTORLAB_CONTROLLERS(ROTORLAB_ENTRY)};
#undef ROTORLAB_ENTRY

}  // namespace

std::vector<std::string> controller_types() {
  std::vector<std::string> out;
  for (const Entry& e : kEntries) out.emplace_back(e.type);
  return out;
}

ControllerSpec read_controller(const YamlSection& section, const Scene& scene) {
  ControllerSpec spec;
  spec.type = section.choice("type", controller_types(), "cascade_pid");
  for (const Entry& e : kEntries) {
    if (spec.type == e.type) spec.make = e.read(section, scene);
  }
  return spec;
}

}  // namespace rotorlab
