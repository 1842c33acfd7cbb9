#pragma once
// Scene: everything a simulation run needs, read from a YAML scene file (sections airframe,
// controller, reference, initial, simulation; the render and panels sections belong to render/ and plot/).
#include <Eigen/Core>
#include <string>
#include <vector>

#include "sim/airframe.h"
#include "sim/arm.h"
#include "sim/interpolation.h"
#include "sim/world.h"
#include "sim/yaml_fields.h"

namespace rotorlab {

struct Waypoint {
  double t_s = 0.0;                                  // time at which this waypoint becomes the target
  Eigen::Vector3d position_m = Eigen::Vector3d::Zero();
  double yaw_rad = 0.0;
};


struct ReferenceConfig {
  std::vector<Waypoint> waypoints;  // times strictly increasing
  Interpolation interpolation = Interpolation::kStep;
};

struct InitialState {
  Eigen::Vector3d position_m = Eigen::Vector3d::Zero();
  Eigen::Vector3d velocity_m_s = Eigen::Vector3d::Zero();           // world frame
  Eigen::Vector3d roll_pitch_yaw_rad = Eigen::Vector3d::Zero();     // ZYX Euler angles
  Eigen::Vector3d body_rates_rad_s = Eigen::Vector3d::Zero();       // p, q, r
  std::vector<double> rotor_speeds_rad_s;  // empty: start at hover speed
};

enum class IntegratorKind { kRk4, kEuler };

struct SimulationConfig {
  double duration_s = 10.0;
  double dynamics_step_s = 0.001;
  double controller_period_s = 0.001;  // controller output is held between its ticks
  double log_period_s = 0.01;          // 0: log every dynamics step
  IntegratorKind integrator = IntegratorKind::kRk4;
};

// Which model the scene simulates: the full 6-DoF multirotor, or the planar 3-DoF (x, z, pitch) lab model.
enum class ModelKind { kMultirotor, kPlanar };

struct Scene {
  std::string file;                 // path the scene was read from (for messages)
  ModelKind model = ModelKind::kMultirotor;
  Airframe airframe;
  YamlSection controller{YAML::Node(), "", "controller"};  // parsed by the controller registry
  YamlSection planar{YAML::Node(), "", "planar"};          // planar model section (ModelKind::kPlanar)
  ReferenceConfig reference;
  InitialState initial;
  SimulationConfig simulation;
  ArmConfig arm;                    // `arm:` (no links: no arm)
  World world;                      // `world.objects` (or the older `render.world`), drawn and simulated
  YAML::Node root;                  // the whole document (render/ and plot/ read their sections)
};

// Reads and validates a scene file. Throws InputError ("FILE:LINE: field '...': ...") on bad input:
// unknown keys (with the closest valid name), wrong types, mass <= 0, inertia not positive definite,
// max rotor speed below hover speed, waypoint times not increasing, ...
Scene load_scene(const std::string& path);

// An inertia tensor under `key` of s ([Ixx, Iyy, Izz] or a 3x3 list of lists), or `fallback` if absent.
// Throws InputError (file:line) unless symmetric positive definite with each principal moment at most the
// sum of the other two (a rigid body's triangle inequality). Airframe and arm links use it.
Eigen::Matrix3d read_inertia_tensor(const YamlSection& s, const std::string& key, const Eigen::Matrix3d& fallback);

}  // namespace rotorlab
