#include "sim/dynamics/multirotor_plant.h"

#include <memory>
#include <utility>

#include "sim/dynamics/arm_payload.h"
#include "sim/forces/rotor_forces.h"

namespace rotorlab {
namespace {

// accumulate_forces (force_element.h) for a plant's list, whose element 0 is always the rotors: the same
// passes in the same order (every scene element's scale_rotors, the rotors' wrench, every scene element's
// add_forces), with the rotors' wrench computed here rather than through a virtual call and the loop's
// bookkeeping, which a vehicle on its feet would otherwise pay for in each of the four RK4 evaluations of a
// step. RotorForces adds its wrench to the freshly reset sums first, as in accumulate_forces, so every bit is
// the same.
void rotor_and_scene_forces(const ForceElementList& elements, const ForceInput& in, const ElementStates& states,
                            ForceAccumulator& acc) {
  acc.reset(in.model.rotor_count());
  ForceInput own = in;
  for (size_t i = 1; i < elements.size(); ++i) {
    own.state = states.empty() ? nullptr : &states[i];
    elements[i]->scale_rotors(own, acc);
  }
  const Wrench w = rotor_wrench(in.model, in.x, acc.thrust_scale);
  acc.force_body_N += w.head<3>();
  acc.torque_body_N_m += w.tail<3>();
  for (size_t i = 1; i < elements.size(); ++i) {
    own.state = states.empty() ? nullptr : &states[i];
    elements[i]->add_forces(own, acc);
  }
}

}  // namespace

MultirotorPlant::MultirotorPlant(const Airframe& airframe, World world, ForceElementList extra, ArmConfig arm)
    : model_(airframe, std::move(world), std::move(arm)),
      body_(model_.base().mass_kg, model_.base().inertia_kg_m2, model_.gravity_m_s2()),
      tree_(model_.base().mass_kg, model_.base().inertia_kg_m2, arm_links(model_.arm()), model_.gravity_m_s2()),
      tree_with_payload_(model_.base().mass_kg, model_.base().inertia_kg_m2,
                         links_with_payload(arm_links(model_.arm()), model_.arm().payload), model_.gravity_m_s2()),
      motors_(model_.rotors(), model_.motor_time_constant_s()),
      elements_{std::make_shared<RotorForces>()},
      free_air_(RotorVector::Ones(model_.rotor_count())) {
  elements_.insert(elements_.end(), extra.begin(), extra.end());
}

PlantVector MultirotorPlant::initial_state(const InitialState& initial, double hover_speed_rad_s) const {
  RigidBodyState s;
  s.position_m = initial.position_m;
  s.velocity_m_s = initial.velocity_m_s;
  s.attitude = quaternion_from_roll_pitch_yaw(initial.roll_pitch_yaw_rad);
  s.body_rates_rad_s = initial.body_rates_rad_s;
  PlantVector x = PlantVector::Zero(layout().size());
  StateLayout::base(x) = pack(s);
  auto speeds = layout().rotor_speeds(x);
  for (Eigen::Index i = 0; i < rotor_count(); ++i) {
    const auto k = static_cast<size_t>(i);
    speeds[i] = initial.rotor_speeds_rad_s.empty() ? hover_speed_rad_s : initial.rotor_speeds_rad_s[k];
  }
  const std::vector<ArmLink>& links = model_.arm().links;
  for (size_t j = 0; j < links.size(); ++j) {
    const auto e = static_cast<Eigen::Index>(j);
    layout().joint_q(x)[e] = links[j].initial_q_rad;
    layout().joint_qd(x)[e] = links[j].initial_qd_rad_s;
  }
  return x;
}

void MultirotorPlant::derivative(double t_s, const PlantVector& x, const RotorVector& command_rad_s,
                                 const ElementStates& states, PlantVector& xdot) const {
  if (has_arm()) {  // the arm's motors off
    derivative(t_s, x, command_rad_s, JointVector::Zero(layout().joint_count()), states, xdot);
    return;
  }
  if (elements_.size() == 1) {
    // The rotors alone (the plain vehicle): their wrench without the element loop's virtual calls and
    // accumulator, summed into zero as the accumulator does, so that every bit is the same.
    const Wrench w = rotor_wrench(model_, x, free_air_);
    Eigen::Vector3d force_body_N = Eigen::Vector3d::Zero(), torque_body_N_m = Eigen::Vector3d::Zero();
    force_body_N += w.head<3>();
    torque_body_N_m += w.tail<3>();
    body_.derivative(StateLayout::base(x), force_body_N, torque_body_N_m, ExternalLoad{}, StateLayout::base(xdot));
  } else {
    ForceAccumulator acc;
    rotor_and_scene_forces(elements_, ForceInput{model_, t_s, x}, states, acc);
    body_.derivative(StateLayout::base(x), acc.force_body_N, acc.torque_body_N_m,
                     ExternalLoad{acc.force_world_N, Eigen::Vector3d::Zero()}, StateLayout::base(xdot));
  }
  auto speeds_dot = layout().rotor_speeds(xdot);
  if (motors_.ideal()) {
    speeds_dot.setZero();
  } else {
    speeds_dot = motors_.derivative(layout().rotor_speeds(x), command_rad_s);
  }
}

void MultirotorPlant::derivative(double t_s, const PlantVector& x, const RotorVector& command_rad_s,
                                 const JointVector& joint_torque_N_m, const ElementStates& states,
                                 PlantVector& xdot, bool payload_attached) const {
  if (!has_arm()) {
    derivative(t_s, x, command_rad_s, states, xdot);
    return;
  }
  ForceAccumulator acc;
  accumulate_forces(elements_, ForceInput{model_, t_s, x}, states, acc);
  SpatialVector wrench;  // on the base, base coordinates: [torque about the CoG; force]
  wrench << acc.torque_body_N_m, acc.force_body_N + StateLayout::quaternion(x).conjugate() * acc.force_world_N;
  multibody(payload_attached).derivative(layout(), x, wrench, joint_torque_N_m + acc.joint_torque_N_m, xdot);
  auto speeds_dot = layout().rotor_speeds(xdot);
  if (motors_.ideal()) {
    speeds_dot.setZero();
  } else {
    speeds_dot = motors_.derivative(layout().rotor_speeds(x), command_rad_s);
  }
}

void MultirotorPlant::attach_payload(PlantVector& x) const {
  MultibodyState s = multibody_state(layout(), x);
  rotorlab::attach_payload(tree_, tree_with_payload_, model_.arm().payload, s);
  StateLayout::body_rates(x) = s.base_rates_rad_s;
  StateLayout::velocity(x) = s.attitude * s.base_velocity_m_s;
  layout().joint_qd(x) = s.qd_rad_s;
}

void MultirotorPlant::normalize(PlantVector& x) { StateLayout::quaternion_coeffs(x).normalize(); }

void MultirotorPlant::settle_ideal_motors(PlantVector& x, const RotorVector& command_rad_s) const {
  if (motors_.ideal()) layout().rotor_speeds(x) = command_rad_s;
}

}  // namespace rotorlab
