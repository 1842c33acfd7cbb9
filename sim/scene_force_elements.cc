#include "sim/scene_force_elements.h"

namespace rotorlab {

ForceElementList scene_force_elements(const Scene& /*scene*/) {
  ForceElementList elements;
  // Each element the scene turns on is appended here, in the order its forces are summed.
  return elements;
}

}  // namespace rotorlab
