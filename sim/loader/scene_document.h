#pragma once
// The YAML document a Scene was read from, for the scene layers of render/ and plot/ (their sections,
// with file:line for messages). Blocks never include this: they get typed configs.
#include "core/yaml/yaml_fields.h"
#include "sim/spec/scene.h"

namespace rotorlab {

struct SceneDocument {
  YamlSection root;  // the whole file
};

// The document's root section; an empty map for a scene built in code.
YamlSection scene_root(const Scene& scene);

}  // namespace rotorlab
