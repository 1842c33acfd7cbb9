#pragma once
// RotorForces: the mixer (eq. 8) as the first force element. Each rotor i pushes along its axis with
// thrust_scale_i C_T,i w_i^2 and reacts with its drag torque, so the body wrench is
//   [F; tau] = H * (thrust_scale o w^2)
// with w the real (lagged) rotor speeds of the state. In free air (scale 1) this is exactly Mixer::wrench.
// The scale multiplies the whole column (thrust and its moment, and the drag torque, which ground effect
// barely changes: kept together so the column stays that of one rotor).
#include "sim/forces/force_element.h"

namespace rotorlab {

// The rotors' body wrench [F; tau] = H (thrust_scale o w^2) at the state's rotor speeds: what add_forces
// sums, and what the plant computes directly when the rotors are its only element (multirotor_plant.cc).
inline Wrench rotor_wrench(const Model& model, const PlantVector& x, const RotorVector& thrust_scale) {
  const RotorVector squared = model.layout().rotor_speeds(x).cwiseAbs2().cwiseProduct(thrust_scale);
  return model.mixer_matrix() * squared;
}

// Adjusts no commands (MultirotorRun skips it there).
class RotorForces final : public ForceElement {
 public:
  const char* name() const override { return "rotors"; }
  void add_forces(const ForceInput& in, ForceAccumulator& acc) const override;
};

}  // namespace rotorlab
