#include "sim/run/multirotor_run.h"

#include <algorithm>
#include <stdexcept>
#include <string>

#include "sim/dynamics/arm_payload.h"
#include "sim/dynamics/integrator.h"
#include "sim/run/scene_force_elements.h"
#include "sim/spec/controller_spec.h"

namespace rotorlab {
namespace {

// Registers the controller's extra channels; refuses more than it can log without allocating.
TrajectorySchema::Handle add_extra_channels(TrajectorySchema& schema, const Controller& controller) {
  const std::vector<Channel> extra = controller.extra_channels();
  if (extra.size() > static_cast<size_t>(kMaxLoggedSignals)) {
    throw std::logic_error("the controller declares " + std::to_string(extra.size()) +
                           " extra channels; at most " + std::to_string(kMaxLoggedSignals));
  }
  const TrajectorySchema::Handle first = schema.channels().size();
  for (const Channel& c : extra) schema.add(c);
  return first;
}

ForceElementList run_elements(const Scene& scene, const SimulateOptions& options) {
  ForceElementList elements = scene_force_elements(scene);
  elements.insert(elements.end(), options.force_elements.begin(), options.force_elements.end());
  return elements;
}

// What the vehicle's controller is told about the vehicle: with an arm, the airframe's mass plus the
// links' (what the student weighs: the vehicle carries its arm), so that hover thrust is right and the
// arm's motion, not its weight, is what the decoupled controller has to reject. Without an arm, the scene.
Scene controller_scene(const Scene& scene) {
  Scene s = scene;
  for (const ArmLink& l : scene.arm.links) s.airframe.mass_kg += l.mass_kg;
  return s;
}

}  // namespace

State measured_state(const StateLayout& layout, const PlantVector& x, double t_s) {
  State s;
  s.t_s = t_s;
  s.position_m = StateLayout::position(x);
  s.velocity_m_s = StateLayout::velocity(x);
  s.attitude = StateLayout::quaternion(x);
  s.roll_pitch_yaw_rad = roll_pitch_yaw(s.attitude);
  s.body_rates_rad_s = StateLayout::body_rates(x);
  s.rotor_speeds_rad_s = layout.rotor_speeds(x);
  return s;
}

namespace {

// The landing gear's switch (State::on_ground) from the plant's elements (sim/forces/contact.h), each with its
// discrete state (updated at x: contact keeps the switch there).
bool on_ground(const MultirotorPlant& plant, const PlantVector& x, double t_s, const ElementStates& states) {
  const ForceElementList& elements = plant.force_elements();
  ForceInput in{plant.model(), t_s, x};
  for (size_t i = 0; i < elements.size(); ++i) {
    in.state = states[i].size() > 0 ? &states[i] : nullptr;
    if (elements[i]->supports_vehicle(in)) return true;
  }
  return false;
}

}  // namespace

MultirotorRun::MultirotorRun(const Scene& scene, const SimulateOptions& options)
    : plant_(scene.airframe, scene.world, run_elements(scene, options), scene.arm),
      reference_(scene.reference),
      sensor_(scene.sensing.make_sensor ? scene.sensing.make_sensor() : std::make_unique<PerfectStateSensor>()),
      estimator_(scene.sensing.make_estimator ? scene.sensing.make_estimator()
                                              : std::make_unique<PassThroughEstimator>()),
      controller_(make_controller(scene.arm.present() ? controller_scene(scene) : scene)),
      integrator_(scene.simulation.integrator),
      grid_(step_grid(scene.simulation)),
      step_s_(scene.simulation.dynamics_step_s),
      log_(options.log),
      channels_(schema_, plant_.rotor_count()),
      arm_channels_(schema_, scene.arm),
      arm_reference_(scene.arm.reference, plant_.initial_state(scene.initial, 0.0).segment(
                                              plant_.layout().joint_q_index(0), plant_.layout().joint_count())),
      arm_controller_(scene.arm.controller, plant_.multibody()),
      pickup_(pickup_step(scene.arm.payload, scene.simulation.dynamics_step_s)),
      inverse_mixer_(scene.airframe.rotors),
      first_extra_((register_element_channels(), add_extra_channels(schema_, *controller_))),
      extra_count_(static_cast<Eigen::Index>(schema_.channels().size() - first_extra_)),
      first_sensing_(register_sensing_channels()),
      row_(schema_) {
  const Airframe& a = scene.arm.present() ? controller_scene(scene).airframe : scene.airframe;  // hover with the arm
  data_.x = plant_.initial_state(scene.initial, std::min(hover_speed_rad_s(a), a.rotors[0].max_speed_rad_s));
  data_.command_rad_s = plant_.layout().rotor_speeds(data_.x);  // held until the first tick (the initial reading's)
  data_.element_states = initial_element_states(plant_.force_elements(), ForceInput{plant_.model(), 0.0, data_.x});
  for (const Eigen::VectorXd& state : data_.element_states) has_discrete_states_ |= state.size() > 0;
  data_.joint_torque_N_m = JointVector::Zero(plant_.layout().joint_count());
  data_.arm_integral = JointVector::Zero(plant_.layout().joint_count());
  data_.arm_reference = arm_reference_.at(0.0);
  State initial = measured_state(plant_.layout(), data_.x, 0.0);
  initial.on_ground = on_ground(plant_, data_.x, 0.0, data_.element_states);
  if (sensor_->needs_specific_force()) add_inertial_truth(0.0, initial);
  const SensorReading first_reading = sensor_->measure(initial);
  estimator_->reset(first_reading);
  controller_->reset(first_reading.state);
  if (log_) check_log_memory(scene.simulation, grid_, schema_.channels().size());
}

bool MultirotorRun::advance(SimulationResult& result) {
  const long long k = data_.step;
  const double t_s = time_s();
  const bool control_tick = (k % grid_.control_every) == 0;
  const bool log_tick = log_ && (k % grid_.log_every) == 0;
  if (pickup_in_step(k) && pickup_.into_s == 0.0) pick_up_payload();  // on the step boundary: the tick and row see it
  if (control_tick || log_tick || k >= grid_.total_steps) {
    State s = measured_state(plant_.layout(), data_.x, t_s);
    const std::string why = divergence_reason(s.position_m, s.velocity_m_s, s.body_rates_rad_s, data_.x.allFinite());
    if (!why.empty()) {
      mark_diverged(result, t_s, why);
      return false;
    }
    if (control_tick) {
      s.on_ground = on_ground(plant_, data_.x, t_s, data_.element_states);
      data_.reference = reference_.at(t_s);
      const double tick_s = static_cast<double>(grid_.control_every) * step_s_;
      if (sensor_->needs_specific_force()) add_inertial_truth(t_s, s);
      data_.control = controller_->update(estimator_->update(sensor_->measure(s), tick_s), data_.reference, tick_s);
      if (plant_.has_arm()) control_arm(s, tick_s);
      const ForceElementList& elements = plant_.force_elements();
      if (elements.size() > 1) {  // element 0, the rotors, adjusts nothing: only the scene's elements can
        RotorVector asked = data_.control.rotor_speed_cmd_rad_s;
        const ForceInput in{plant_.model(), t_s, data_.x};
        for (size_t i = 1; i < elements.size(); ++i) elements[i]->adjust_commands(in, asked);
        data_.command_rad_s = plant_.motors().saturate(asked);
      } else {
        data_.command_rad_s = plant_.motors().saturate(data_.control.rotor_speed_cmd_rad_s);
      }
      plant_.settle_ideal_motors(data_.x, data_.command_rad_s);
      s.rotor_speeds_rad_s = plant_.layout().rotor_speeds(data_.x);  // ideal motors jump to the command
    }
    if (log_tick) {
      channels_.write(s, data_.command_rad_s, data_.reference, data_.control, row_);
      if (data_.control.logged.size() != extra_count_) {
        throw std::logic_error("the controller logged " + std::to_string(data_.control.logged.size()) +
                               " values for its " + std::to_string(extra_count_) + " extra channels");
      }
      row_.set_vector(first_extra_, data_.control.logged);
      log_sensing();
      if (plant_.has_arm()) {
        arm_channels_.write(plant_.multibody(data_.payload_attached), multibody_state(plant_.layout(), data_.x),
                            data_.joint_torque_N_m, data_.arm_reference, data_.payload_attached, row_);
      }
      log_elements(t_s);
      result.trajectory.append(row_.row());
    }
  }
  if (k >= grid_.total_steps) return false;
  if (pickup_in_step(k)) {  // inside the step: integrate up to the pickup, attach, integrate the rest
    integrate(t_s, pickup_.into_s);
    pick_up_payload();
    integrate(t_s + pickup_.into_s, step_s_ - pickup_.into_s);
  } else {
    integrate(t_s, step_s_);
  }
  ++data_.step;
  if (has_discrete_states_) {
    update_element_states(plant_.force_elements(), ForceInput{plant_.model(), time_s(), data_.x}, step_s_,
                          data_.element_states);
  }
  return true;
}

bool MultirotorRun::pickup_in_step(long long k) const { return k == pickup_.step && !data_.payload_attached; }

void MultirotorRun::pick_up_payload() {
  plant_.attach_payload(data_.x);
  data_.payload_attached = true;
}

// One step of h_s, split into the substeps the force elements' rates need (a touchdown's damper, a stiff
// contact spring; one substep in free flight), the commands held across all of them.
void MultirotorRun::integrate(double t_s, double h_s) {
  int n = 1;
  if (has_discrete_states_ || plant_.force_elements().size() > 1) {
    const StepRates r = step_rates(plant_.force_elements(), ForceInput{plant_.model(), t_s, data_.x}, data_.element_states, h_s);
    n = substeps_for(integrator_, h_s, r.oscillation_rad_s, r.decay_per_s);
  }
  const double sub_s = h_s / static_cast<double>(n);
  for (int i = 0; i < n; ++i) {
    const double at_s = i == 0 ? t_s : t_s + static_cast<double>(i) * sub_s;
    if (plant_.has_arm()) {
      const auto f = [this](double t, const PlantVector& xs, PlantVector& xdot) {
        plant_.derivative(t, xs, data_.command_rad_s, data_.joint_torque_N_m, data_.element_states, xdot,
                          data_.payload_attached);
      };
      integrate_step(integrator_, f, at_s, sub_s, data_.x);
    } else {
      const auto f = [this](double t, const PlantVector& xs, PlantVector& xdot) {
        plant_.derivative(t, xs, data_.command_rad_s, data_.element_states, xdot);
      };
      integrate_step(integrator_, f, at_s, sub_s, data_.x);
    }
    MultirotorPlant::normalize(data_.x);
  }
}

// The arm's tick, after the vehicle's: its joint torques, and with compensate_arm the vehicle's thrust and
// torques plus the arm's predicted reaction, cancelled (-W: the rotors push back what the arm pulls), then
// allocated again by the inverse mixer. The vehicle's controller already holds the arm's weight as if it
// were at the CoG (controller_scene), so that part is taken out of W: what is fed forward is the moment
// of the weight about the CoG and everything the arm's motion adds. The body-frame sideways force cannot
// be cancelled by thrust along z, so it is left to the position loop.
void MultirotorRun::control_arm(const State& s, double dt_s) {
  const MultibodyState ms = multibody_state(plant_.layout(), data_.x);
  data_.arm_reference = arm_reference_.at(s.t_s);
  data_.joint_torque_N_m = arm_controller_.update(ms, data_.arm_reference, dt_s, data_.arm_integral);
  if (!arm_controller_.config().compensate_arm) return;
  SpatialVector reaction = arm_controller_.predicted_reaction(ms, data_.arm_reference);
  const double arm_mass_kg = plant_.multibody().total_mass_kg() - plant_.model().base().mass_kg;
  reaction.tail<3>() -= ms.attitude.conjugate() * Eigen::Vector3d(0.0, 0.0, -arm_mass_kg * plant_.model().gravity_m_s2());
  data_.control.thrust_N -= reaction[5];
  data_.control.torque_N_m -= reaction.head<3>();
  data_.control.rotor_speed_cmd_rad_s = inverse_mixer_.speeds(data_.control.thrust_N, data_.control.torque_N_m);
}

void MultirotorRun::register_element_channels() {
  const ForceElementList& elements = plant_.force_elements();
  Eigen::Index widest = 0;
  for (size_t i = 0; i < elements.size(); ++i) {
    const std::vector<Channel> channels = elements[i]->channels();
    if (channels.empty()) continue;
    const TrajectorySchema::Handle first = schema_.channels().size();
    for (const Channel& c : channels) schema_.add(c);
    const auto count = static_cast<Eigen::Index>(channels.size());
    element_logs_.push_back(ElementLog{i, first, count});
    widest = std::max(widest, count);
  }
  element_values_ = Eigen::VectorXd::Zero(widest);
}

void MultirotorRun::log_elements(double t_s) {
  const ForceElementList& elements = plant_.force_elements();
  for (const ElementLog& e : element_logs_) {
    const Eigen::VectorXd& own = data_.element_states[e.element];
    const ForceInput in{plant_.model(), t_s, data_.x, own.size() > 0 ? &own : nullptr};
    auto values = element_values_.head(e.count);
    values.setZero();
    elements[e.element]->log(in, values);
    row_.set_vector(e.first, values);
  }
}

TrajectorySchema::Handle MultirotorRun::register_sensing_channels() {
  const TrajectorySchema::Handle first = schema_.channels().size();
  const std::vector<Channel> sensor = sensor_->channels(), estimator = estimator_->channels();
  for (const Channel& c : sensor) schema_.add(c);
  for (const Channel& c : estimator) schema_.add(c);
  sensor_count_ = static_cast<Eigen::Index>(sensor.size());
  estimator_count_ = static_cast<Eigen::Index>(estimator.size());
  sensing_values_ = Eigen::VectorXd::Zero(std::max(sensor_count_, estimator_count_));
  return first;
}

// The last reading's and estimate's values (those of the latest controller tick).
void MultirotorRun::log_sensing() {
  if (sensor_count_ > 0) {
    sensor_->logged(sensing_values_.head(sensor_count_));
    row_.set_vector(first_sensing_, sensing_values_.head(sensor_count_));
  }
  if (estimator_count_ > 0) {
    estimator_->logged(sensing_values_.head(estimator_count_));
    row_.set_vector(first_sensing_ + static_cast<TrajectorySchema::Handle>(sensor_count_),
                    sensing_values_.head(estimator_count_));
  }
}

// f = R^T (a - g_vec) with g_vec = (0, 0, -g): the plant's acceleration under the commands held now, less
// gravity, in the body frame; and the body rates' derivative (the IMU's lever arm needs both).
void MultirotorRun::add_inertial_truth(double t_s, State& s) const {
  PlantVector xdot = data_.x;
  if (plant_.has_arm()) {
    plant_.derivative(t_s, data_.x, data_.command_rad_s, data_.joint_torque_N_m, data_.element_states, xdot,
                      data_.payload_attached);
  } else {
    plant_.derivative(t_s, data_.x, data_.command_rad_s, data_.element_states, xdot);
  }
  const Eigen::Vector3d a = StateLayout::velocity(xdot);
  const Eigen::Vector3d g(0.0, 0.0, -plant_.model().gravity_m_s2());
  s.specific_force_m_s2 = StateLayout::quaternion(data_.x).conjugate() * (a - g);
  s.angular_acceleration_rad_s2 = StateLayout::body_rates(xdot);
}

MultirotorRun::Snapshot MultirotorRun::snapshot() const {
  std::shared_ptr<const Controller> copy = controller_->clone();
  if (!copy) throw std::logic_error("this controller cannot be snapshotted: it does not implement Controller::clone");
  return Snapshot{data_, std::move(copy), sensor_->clone(), estimator_->clone()};
}

void MultirotorRun::restore(const Snapshot& snapshot) {
  data_ = snapshot.data;
  controller_ = snapshot.controller->clone();
  sensor_ = snapshot.sensor->clone();
  estimator_ = snapshot.estimator->clone();
}

}  // namespace rotorlab
