#pragma once
// Scenes built in C++ for the sim tests: RotorPy's Hummingbird-like airframe values
// (m 0.5 kg, I diag(3.65e-3, 3.68e-3, 7.03e-3) kg m^2, L 0.17 m, C_T 5.57e-6 N/(rad/s)^2,
// C_D 1.36e-7 N m/(rad/s)^2, w_max 1500 rad/s, tau_M 0.005 s).
#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include <Eigen/Geometry>

#include "core/yaml/yaml_fields.h"
#include "sim/loader/controller_registry.h"
#include "sim/model/airframe.h"
#include "sim/spec/scene.h"

namespace rotorlab::test {

inline constexpr double kMass = 0.5;
inline constexpr double kArm = 0.17;
inline constexpr double kThrustFactor = 5.57e-6;
inline constexpr double kDragFactor = 1.36e-7;
inline constexpr double kMaxSpeed = 1500.0;
inline constexpr double kMotorTau = 0.005;
inline constexpr double kGravity = 9.81;

inline Airframe hummingbird(const std::string& preset) {
  Airframe a;
  a.name = preset;
  a.mass_kg = kMass;
  a.inertia_kg_m2 = Eigen::Vector3d(3.65e-3, 3.68e-3, 7.03e-3).asDiagonal();
  a.arm_length_m = kArm;
  a.motor_time_constant_s = kMotorTau;
  a.gravity_m_s2 = kGravity;
  RotorDefaults d;
  d.thrust_factor_N_s2 = kThrustFactor;
  d.drag_factor_N_m_s2 = kDragFactor;
  d.min_speed_rad_s = 0.0;
  d.max_speed_rad_s = kMaxSpeed;
  a.rotors = preset_rotors(preset, kArm, d);
  return a;
}

// Hexa with each rotor tilted 20 degrees about its arm, alternately (fully actuated: H has rank 6).
inline std::vector<Rotor> tilted_hexa_rotors() {
  std::vector<Rotor> rotors = hummingbird("hexa_plus").rotors;
  for (size_t i = 0; i < rotors.size(); ++i) {
    const Eigen::Vector3d radial = rotors[i].position_m.normalized();
    const Eigen::Vector3d tangent = Eigen::Vector3d::UnitZ().cross(radial);
    const double tilt = (i % 2 == 0 ? 1.0 : -1.0) * 20.0 * M_PI / 180.0;
    rotors[i].axis = (std::cos(tilt) * Eigen::Vector3d::UnitZ() + std::sin(tilt) * tangent).normalized();
  }
  return rotors;
}

// A closed-loop scene with the default cascade PID and the given waypoints.
inline Scene waypoint_scene(const std::string& preset, std::vector<Waypoint> waypoints, double duration_s,
                            Interpolation interpolation = Interpolation::kStep) {
  Scene s;
  s.file = "test";
  s.airframe = hummingbird(preset);
  s.reference.waypoints = std::move(waypoints);
  s.reference.interpolation = interpolation;
  s.simulation.duration_s = duration_s;
  s.simulation.dynamics_step_s = 0.001;
  s.simulation.controller_period_s = 0.001;
  s.simulation.log_period_s = 0.01;
  return s;
}

inline Waypoint waypoint(double t_s, double x, double y, double z, double yaw_rad = 0.0) {
  Waypoint w;
  w.t_s = t_s;
  w.position_m = Eigen::Vector3d(x, y, z);
  w.yaw_rad = yaw_rad;
  return w;
}

// YamlSection from inline YAML text (for controller / planar sections).
inline YamlSection yaml_section(const std::string& text, const std::string& path) {
  return YamlSection(YAML::Load(text), "test.yaml", path);
}

// A controller section from inline YAML, read for `scene` as load_scene reads it.
inline ControllerSpec controller_spec(const std::string& text, const Scene& scene) {
  return read_controller(yaml_section(text, "controller"), scene);
}

// The scene's force element of that config type: turned on with its defaults if it is not there yet.
template <class Config>
Config& force_element(Scene& scene) {
  if (const Config* c = find_force_element<Config>(scene)) return const_cast<Config&>(*c);
  return set_force_element(scene, Config{});
}

// The scene's force element of that config type, which it must have.
template <class Config>
const Config& force_element(const Scene& scene) {
  const Config* c = find_force_element<Config>(scene);
  if (!c) throw std::logic_error("the test scene has no such force element");
  return *c;
}

// Turns the element of that config type off.
template <class Config>
void remove_force_element(Scene& scene) {
  auto& list = scene.force_elements;
  list.erase(std::remove_if(list.begin(), list.end(),
                            [](const ForceElementSpec& e) { return std::any_cast<Config>(&e.config) != nullptr; }),
             list.end());
}

}  // namespace rotorlab::test
