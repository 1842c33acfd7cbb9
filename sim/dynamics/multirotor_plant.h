#pragma once
// The "System Dynamics" block (fig. 6) as one continuous-time system: motors (eq. 6) -> force elements
// (the rotors' mixer wrench, eq. 8, first; then the scene's others) -> rigid body (eq. 9). Its state is the
// model's StateLayout (base pose and twist, rotor speeds) and its input the saturated rotor speed
// commands, held over each integration step.
// With an arm (Model::arm() has links) the rigid body is replaced by the floating-base tree of
// sim/dynamics/multibody.h: the elements' base wrench acts on the base, their joint torques (damping, soft limits)
// and the arm controller's on the joints. Without one the rigid-body path is untouched. With a payload
// (sim/dynamics/arm_payload.h) there are two trees, the arm before and after the pickup; which one moves the state
// is the run's discrete state (RunData::payload_attached), passed in.
#include <Eigen/Core>

#include "sim/dynamics/motor.h"
#include "sim/dynamics/multibody.h"
#include "sim/dynamics/rigid_body.h"
#include "sim/forces/force_element.h"
#include "sim/model/initial_state.h"
#include "sim/model/model.h"

namespace rotorlab {

class MultirotorPlant {
 public:
  // `extra` elements act after the rotors (contact, aerodynamics, pushes from tests).
  MultirotorPlant(const Airframe& airframe, World world, ForceElementList extra, ArmConfig arm = {});

  const Model& model() const { return model_; }
  const StateLayout& layout() const { return model_.layout(); }
  Eigen::Index rotor_count() const { return model_.rotor_count(); }
  const MotorBank& motors() const { return motors_; }
  const ForceElementList& force_elements() const { return elements_; }
  const Multibody& multibody() const { return tree_; }  // the base alone when there is no arm
  // The tree before or after the payload's pickup (the same tree without a payload).
  const Multibody& multibody(bool payload_attached) const { return payload_attached ? tree_with_payload_ : tree_; }
  bool has_arm() const { return layout().joint_count() > 0; }

  // Initial state; empty initial rotor speeds mean "hover speed" for every rotor; the arm's joints start
  // at their initial angles and rates.
  PlantVector initial_state(const InitialState& initial, double hover_speed_rad_s) const;

  // dx/dt for saturated commands (rad/s). With an ideal motor (tau_M = 0) the rotor speeds are the
  // command itself and their derivative is 0 (call settle_ideal_motors after each controller tick).
  // `states`: the elements' discrete states (RunData::element_states); the overload without them is for
  // element lists that keep none.
  void derivative(double t_s, const PlantVector& x, const RotorVector& command_rad_s, const ElementStates& states,
                  PlantVector& xdot) const;
  void derivative(double t_s, const PlantVector& x, const RotorVector& command_rad_s, PlantVector& xdot) const {
    derivative(t_s, x, command_rad_s, ElementStates{}, xdot);
  }
  // The same with the arm's joint motor torques (held like the rotor commands; one per joint), moved by
  // the tree after the payload's pickup if `payload_attached`.
  void derivative(double t_s, const PlantVector& x, const RotorVector& command_rad_s, const JointVector& joint_torque_N_m,
                  const ElementStates& states, PlantVector& xdot, bool payload_attached = false) const;
  // The pickup's jump of the base twist and joint rates in x (sim/dynamics/arm_payload.h); x's pose is unchanged.
  void attach_payload(PlantVector& x) const;
  // Unit-norm quaternion after a step (integration drifts it off the unit sphere).
  static void normalize(PlantVector& x);
  void settle_ideal_motors(PlantVector& x, const RotorVector& command_rad_s) const;

 private:
  Model model_;  // first: it validates the airframe before anything is sized by it
  RigidBody body_;
  Multibody tree_;
  Multibody tree_with_payload_;  // tree_ with the payload merged into the last link
  MotorBank motors_;
  ForceElementList elements_;
  RotorVector free_air_;  // thrust scale 1 for every rotor
};

}  // namespace rotorlab
