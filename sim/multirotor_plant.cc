#include "sim/multirotor_plant.h"

#include <utility>

namespace rotorlab {

MultirotorPlant::MultirotorPlant(const Airframe& airframe, ExternalWrenchList external)
    : body_(airframe.mass_kg, airframe.inertia_kg_m2, airframe.gravity_m_s2),
      motors_(airframe.rotors, airframe.motor_time_constant_s),
      mixer_(airframe.rotors),
      external_(std::move(external)) {}

PlantVector MultirotorPlant::initial_state(const InitialState& initial, double hover_speed_rad_s) const {
  RigidBodyState s;
  s.position_m = initial.position_m;
  s.velocity_m_s = initial.velocity_m_s;
  s.attitude = quaternion_from_roll_pitch_yaw(initial.roll_pitch_yaw_rad);
  s.body_rates_rad_s = initial.body_rates_rad_s;
  PlantVector x(kRigidBodyStates + rotor_count());
  x.head<kRigidBodyStates>() = pack(s);
  for (Eigen::Index i = 0; i < rotor_count(); ++i) {
    const auto k = static_cast<size_t>(i);
    x[kRigidBodyStates + i] =
        initial.rotor_speeds_rad_s.empty() ? hover_speed_rad_s : initial.rotor_speeds_rad_s[k];
  }
  return x;
}

void MultirotorPlant::derivative(double t_s, const PlantVector& x, const RotorVector& command_rad_s,
                                 PlantVector& xdot) const {
  const Eigen::Index n = rotor_count();
  const bool ideal = motors_.ideal();
  const Wrench w = ideal ? mixer_.wrench(command_rad_s)
                         : Wrench(mixer_.matrix() * x.tail(n).cwiseAbs2());
  ExternalLoad load;
  for (const auto& e : external_) {
    // Only reached when hooks are installed; unpacking costs nothing otherwise.
    const ExternalLoad l = e->at(t_s, unpack(x.head<kRigidBodyStates>()));
    load.force_world_N += l.force_world_N;
    load.torque_body_N_m += l.torque_body_N_m;
  }
  body_.derivative(x.head<kRigidBodyStates>(), w.head<3>(), w.tail<3>(), load,
                   xdot.head<kRigidBodyStates>());
  if (ideal) {
    xdot.tail(n).setZero();
  } else {
    xdot.tail(n) = motors_.derivative(x.tail(n), command_rad_s);
  }
}

void MultirotorPlant::normalize(PlantVector& x) { x.segment<4>(6).normalize(); }

void MultirotorPlant::settle_ideal_motors(PlantVector& x, const RotorVector& command_rad_s) const {
  if (motors_.ideal()) x.tail(rotor_count()) = command_rad_s;
}

}  // namespace rotorlab
