#pragma once
// The "System Dynamics" block (fig. 6) as one continuous-time system: motors (eq. 6) -> mixer (eq. 8)
// -> rigid body (eq. 9) plus external wrenches. Its state is the packed vector
//   x = [p(3) v(3) q(w x y z)(4) w_body(3) rotor speeds(N)]
// and its input the saturated rotor speed commands, held over each integration step.
#include <Eigen/Core>

#include "sim/airframe.h"
#include "sim/mixer.h"
#include "sim/motor.h"
#include "sim/rigid_body.h"
#include "sim/scene.h"

namespace rotorlab {

constexpr int kRigidBodyStates = 13;
using PlantVector = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kRigidBodyStates + kMaxRotors, 1>;

class MultirotorPlant {
 public:
  MultirotorPlant(const Airframe& airframe, ExternalWrenchList external);

  Eigen::Index rotor_count() const { return mixer_.rotor_count(); }
  const MotorBank& motors() const { return motors_; }
  const Mixer& mixer() const { return mixer_; }

  // Initial state; empty initial rotor speeds mean "hover speed" for every rotor.
  PlantVector initial_state(const InitialState& initial, double hover_speed_rad_s) const;

  // dx/dt for saturated commands (rad/s). With an ideal motor (tau_M = 0) the rotor speeds are the
  // command itself and their derivative is 0 (call settle_ideal_motors after the step).
  void derivative(double t_s, const PlantVector& x, const RotorVector& command_rad_s, PlantVector& xdot) const;
  // Unit-norm quaternion after a step (integration drifts it off the unit sphere).
  static void normalize(PlantVector& x);
  void settle_ideal_motors(PlantVector& x, const RotorVector& command_rad_s) const;

 private:
  RigidBody body_;
  MotorBank motors_;
  Mixer mixer_;
  ExternalWrenchList external_;
};

}  // namespace rotorlab
