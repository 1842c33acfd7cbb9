#include "sim/rotor_forces.h"

namespace rotorlab {

void RotorForces::add_forces(const ForceInput& in, ForceAccumulator& acc) const {
  const RotorVector squared = in.model.layout().rotor_speeds(in.x).cwiseAbs2().cwiseProduct(acc.thrust_scale);
  const Wrench w = in.model.mixer_matrix() * squared;
  acc.force_body_N += w.head<3>();
  acc.torque_body_N_m += w.tail<3>();
}

}  // namespace rotorlab
