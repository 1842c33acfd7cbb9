#pragma once
// Command-line overrides of a scene's simulation section, shared by `simulate` and `run`:
//   --log-rate HZ   (> 0)   --duration S   (>= the scene's dynamics step)
#include <string>
#include <vector>

#include "sim/spec/scene.h"

namespace rotorlab {

void apply_simulation_overrides(const std::vector<std::string>& args, Scene& scene);

}  // namespace rotorlab
