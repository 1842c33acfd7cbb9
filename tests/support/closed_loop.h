#pragma once
// A closed loop outside the simulator for tests that need a reference the scene format cannot express
// (an analytic circle): plant (multirotor_plant.h) + RK4 + a controller at every dynamics step.
#include <cmath>
#include <functional>

#include "sim/control/controller.h"
#include "sim/dynamics/integrator.h"
#include "sim/dynamics/multirotor_plant.h"
#include "sim/dynamics/rigid_body.h"
#include "sim/run/multirotor_run.h"

namespace rotorlab::test {

using ReferenceFunction = std::function<ReferenceSample(double t_s)>;

// Runs from `initial` for duration_s with step h_s, calling `each(state, reference)` after every step.
inline void fly(const Airframe& airframe, Controller& controller, const ReferenceFunction& reference,
                const InitialState& initial, double duration_s, double h_s,
                const std::function<void(const State&, const ReferenceSample&)>& each) {
  const MultirotorPlant plant(airframe, World{}, {});
  PlantVector x = plant.initial_state(initial, hover_speed_rad_s(airframe));
  controller.reset(measured_state(plant.layout(), x, 0.0));
  const long long steps = static_cast<long long>(duration_s / h_s + 0.5);
  for (long long k = 0; k < steps; ++k) {
    const double t_s = static_cast<double>(k) * h_s;
    const ReferenceSample ref = reference(t_s);
    const RotorVector cmd = plant.motors().saturate(controller.update(measured_state(plant.layout(), x, t_s), ref, h_s).rotor_speed_cmd_rad_s);
    plant.settle_ideal_motors(x, cmd);
    const auto f = [&](double t, const PlantVector& xi, PlantVector& xdot) { plant.derivative(t, xi, cmd, xdot); };
    rk4_step(f, t_s, h_s, x);
    MultirotorPlant::normalize(x);
    each(measured_state(plant.layout(), x, t_s + h_s), reference(t_s + h_s));
  }
}

// Horizontal circle of radius r at height z, angular rate w, yaw held at 0 (analytic derivatives).
inline ReferenceSample circle(double t_s, double r_m, double w_rad_s, double z_m) {
  const double c = std::cos(w_rad_s * t_s), s = std::sin(w_rad_s * t_s);
  ReferenceSample ref;
  const Eigen::Vector3d radial(c, s, 0.0), tangent(-s, c, 0.0);
  ref.position_m = r_m * radial + Eigen::Vector3d(0.0, 0.0, z_m);
  ref.velocity_m_s = r_m * w_rad_s * tangent;
  ref.acceleration_m_s2 = -r_m * w_rad_s * w_rad_s * radial;
  ref.jerk_m_s3 = -r_m * std::pow(w_rad_s, 3) * tangent;
  ref.snap_m_s4 = r_m * std::pow(w_rad_s, 4) * radial;
  return ref;
}

}  // namespace rotorlab::test
