#pragma once
// The force-element registry of the loader: scene section name -> reader. Each reader reads its section
// (absent: the element stays off) into its element's config and, when the scene turns the element on,
// adds the element's spec to scene.force_elements (sim/spec/force_element_spec.h says how to add a kind).
#include <string>
#include <vector>

#include "sim/spec/scene.h"

namespace rotorlab {

class YamlSection;

// Reads every registered element's section of `root` into `scene` (airframe, simulation and world
// already read). Throws InputError naming file:line and the field.
void read_force_elements(const YamlSection& root, Scene& scene);

// The registered sections, in the order they are read.
std::vector<std::string> force_element_sections();

}  // namespace rotorlab
