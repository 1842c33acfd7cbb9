#pragma once
// Force elements (Drake's ForceElement, MuJoCo's passive forces and actuators): each one adds forces and
// torques on the bodies to an accumulator, given the model, the time and the whole state (rotor speeds
// and joints included). Rotor thrust and drag are the first element (rotor_forces.h); contact, ground
// effect, aerodynamics and arm actuation are others, each its own block with its own test.
//
// Evaluation, once per derivative call, in two passes over the list:
//   1. scale_rotors: elements that change what a rotor produces (ground effect: thrust near a surface)
//      multiply thrust_scale[i] (1 in free air);
//   2. add_forces: every element adds its forces, the rotor element reading thrust_scale.
// Elements keep no hidden mutable state: what they remember between steps belongs in the run's data.
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <memory>
#include <vector>

#include "sim/model.h"

namespace rotorlab {

// What every element sees: the model, the time and the plant state (read through model.layout()).
struct ForceInput {
  const Model& model;
  double t_s;
  const PlantVector& x;
};

// The sum of all elements' contributions on the base, in the frame each is naturally written in.
struct ForceAccumulator {
  Eigen::Vector3d force_body_N = Eigen::Vector3d::Zero();     // body frame (rotor thrust)
  Eigen::Vector3d torque_body_N_m = Eigen::Vector3d::Zero();  // about the CoG, body frame
  Eigen::Vector3d force_world_N = Eigen::Vector3d::Zero();    // world frame (contact, drag, pushes)
  RotorVector thrust_scale;                                   // per rotor; 1 in free air

  void reset(Eigen::Index rotor_count);
  // A world-frame force applied at a world point: the force, and its moment about the CoG in body frame.
  void add_world_force_at(const ForceInput& in, const Eigen::Vector3d& force_world_N,
                          const Eigen::Vector3d& point_world_m);
};

class ForceElement {
 public:
  virtual ~ForceElement() = default;
  // Short name for messages and the scene (e.g. "rotors", "ground_contact").
  virtual const char* name() const = 0;
  virtual void scale_rotors(const ForceInput& /*in*/, ForceAccumulator& /*acc*/) const {}
  virtual void add_forces(const ForceInput& in, ForceAccumulator& acc) const = 0;
};
using ForceElementList = std::vector<std::shared_ptr<const ForceElement>>;

// Both passes of every element, in list order, into a freshly reset accumulator.
void accumulate_forces(const ForceElementList& elements, const ForceInput& in, ForceAccumulator& acc);

}  // namespace rotorlab
