#include "sim/forces/rotor_forces.h"

namespace rotorlab {

void RotorForces::add_forces(const ForceInput& in, ForceAccumulator& acc) const {
  const Wrench w = rotor_wrench(in.model, in.x, acc.thrust_scale);
  acc.force_body_N += w.head<3>();
  acc.torque_body_N_m += w.tail<3>();
}

}  // namespace rotorlab
