#pragma once
// Scene: everything a simulation run needs, read from a YAML scene file (sections airframe,
// controller, reference, initial, simulation; the render and panels sections belong to render/ and plot/).
#include <Eigen/Core>
#include <memory>
#include <string>
#include <vector>

#include "sim/aerodynamics_config.h"
#include "sim/airframe.h"
#include "sim/arm.h"
#include "sim/contact_config.h"
#include "sim/controller_spec.h"
#include "sim/ground_effect_config.h"
#include "sim/integrator.h"
#include "sim/planar_setup.h"
#include "sim/reference.h"
#include "sim/wind.h"
#include "sim/world.h"

namespace rotorlab {

struct InitialState {
  Eigen::Vector3d position_m = Eigen::Vector3d::Zero();
  Eigen::Vector3d velocity_m_s = Eigen::Vector3d::Zero();           // world frame
  Eigen::Vector3d roll_pitch_yaw_rad = Eigen::Vector3d::Zero();     // ZYX Euler angles
  Eigen::Vector3d body_rates_rad_s = Eigen::Vector3d::Zero();       // p, q, r
  std::vector<double> rotor_speeds_rad_s;  // empty: start at hover speed
};

struct SimulationConfig {
  double duration_s = 10.0;
  double dynamics_step_s = 0.001;
  double controller_period_s = 0.001;  // controller output is held between its ticks
  double log_period_s = 0.01;          // 0: log every dynamics step
  IntegratorKind integrator = IntegratorKind::kRk4;
};

// Which model the scene simulates: the full 6-DoF multirotor, or the planar 3-DoF (x, z, pitch) lab model.
enum class ModelKind { kMultirotor, kPlanar };

struct SceneDocument;

struct Scene {
  std::string file;                 // path the scene was read from (for messages)
  ModelKind model = ModelKind::kMultirotor;
  Airframe airframe;
  ControllerSpec controller;        // read by the controller registry at load (controller_registry.h)
  PlanarSetup planar;               // the planar model's setup (ModelKind::kPlanar; sim/planar_setup.h)
  ReferenceConfig reference;
  InitialState initial;
  SimulationConfig simulation;
  ArmConfig arm;                    // `arm:` (no links: no arm)
  World world;                      // `world.objects` (or the older `render.world`), drawn and simulated
  // The parsed document, for the layers that own the other sections (render, panels; checked at load by
  // app/scene_loading.h). Only the scene layer looks inside: sim/scene_document.h.
  std::shared_ptr<const SceneDocument> document;
  AerodynamicsConfig aerodynamics;  // `aerodynamics:` (off when absent), sim/scene_aero.h
  WindConfig wind;                  // `wind:` (still air when absent)
  ContactConfig contact;            // `contact:` (off without the section: shipped scenes fly as before)
  GroundEffectConfig ground_effect;  // `ground_effect:` (model none by default)
};

// Reads and validates a scene file. Throws InputError ("FILE:LINE: field '...': ...") on bad input:
// unknown keys (with the closest valid name), wrong types, mass <= 0, inertia not positive definite,
// max rotor speed below hover speed, waypoint times not increasing, ...
Scene load_scene(const std::string& path);

}  // namespace rotorlab
