#include "sim/force_element.h"

namespace rotorlab {

void ForceAccumulator::reset(Eigen::Index rotor_count) {
  force_body_N.setZero();
  torque_body_N_m.setZero();
  force_world_N.setZero();
  thrust_scale.setOnes(rotor_count);
}

void ForceAccumulator::add_world_force_at(const ForceInput& in, const Eigen::Vector3d& force_world_N_in,
                                          const Eigen::Vector3d& point_world_m) {
  const Eigen::Quaterniond q = StateLayout::quaternion(in.x);
  const Eigen::Vector3d lever_world_m = point_world_m - StateLayout::position(in.x);
  force_world_N += force_world_N_in;
  torque_body_N_m += q.conjugate() * lever_world_m.cross(force_world_N_in);
}

void accumulate_forces(const ForceElementList& elements, const ForceInput& in, ForceAccumulator& acc) {
  acc.reset(in.model.rotor_count());
  for (const auto& e : elements) e->scale_rotors(in, acc);
  for (const auto& e : elements) e->add_forces(in, acc);
}

}  // namespace rotorlab
