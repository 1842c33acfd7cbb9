#pragma once
// Scene: everything a simulation run needs, read from a YAML scene file (sections airframe,
// controller, reference, initial, simulation; the render and panels sections belong to render/ and plot/).
#include <Eigen/Core>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "sim/forces/aerodynamics_config.h"
#include "sim/model/airframe.h"
#include "sim/model/arm.h"
#include "sim/forces/contact_config.h"
#include "sim/spec/controller_spec.h"
#include "sim/forces/ground_effect_config.h"
#include "sim/dynamics/integrator.h"
#include "sim/planar/planar_setup.h"
#include "sim/reference/reference.h"
#include "sim/forces/wind.h"
#include "sim/model/initial_state.h"
#include "sim/model/world.h"
#include "sim/sensors/state_sensor.h"
#include "sim/estimators/state_estimator.h"

namespace rotorlab {

struct SimulationConfig {
  double duration_s = 10.0;
  double dynamics_step_s = 0.001;
  double controller_period_s = 0.001;  // controller output is held between its ticks
  double log_period_s = 0.01;          // 0: log every dynamics step
  IntegratorKind integrator = IntegratorKind::kRk4;
};

// Which model the scene simulates: the full 6-DoF multirotor, or the planar 3-DoF (x, z, pitch) lab model.
enum class ModelKind { kMultirotor, kPlanar };

// What the controller is given of the state: a sensor (sim/sensors/) and an estimator (sim/estimators/),
// each made fresh for every run. Empty makers: perfect state feedback.
struct SensingSpec {
  std::function<std::unique_ptr<StateSensor>()> make_sensor;
  std::function<std::unique_ptr<StateEstimator>()> make_estimator;
};

struct SceneDocument;

struct Scene {
  std::string file;                 // path the scene was read from (for messages)
  ModelKind model = ModelKind::kMultirotor;
  Airframe airframe;
  SensingSpec sensing;              // perfect state unless a sensor and estimator are given
  ControllerSpec controller;        // read by the controller registry at load (controller_registry.h)
  PlanarSetup planar;               // the planar model's setup (ModelKind::kPlanar; sim/planar/planar_setup.h)
  ReferenceConfig reference;
  InitialState initial;
  SimulationConfig simulation;
  ArmConfig arm;                    // `arm:` (no links: no arm)
  World world;                      // `world.objects` (or the older `render.world`), drawn and simulated
  // The parsed document, for the layers that own the other sections (render, panels; checked at load by
  // app/scene_loading.h). Only the scene layer looks inside: sim/loader/scene_document.h.
  std::shared_ptr<const SceneDocument> document;
  AerodynamicsConfig aerodynamics;  // `aerodynamics:` (off when absent), sim/loader/scene_aero.h
  WindConfig wind;                  // `wind:` (still air when absent)
  ContactConfig contact;            // `contact:` (off without the section: shipped scenes fly as before)
  GroundEffectConfig ground_effect;  // `ground_effect:` (model none by default)
};

}  // namespace rotorlab
