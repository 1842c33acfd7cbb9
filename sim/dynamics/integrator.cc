#include "sim/dynamics/integrator.h"

namespace rotorlab {

std::string integrator_name(IntegratorKind kind) {
  return kind == IntegratorKind::kEuler ? "euler" : "rk4";
}

}  // namespace rotorlab
