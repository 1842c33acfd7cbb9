#pragma once
// Scene: everything a simulation run needs, as typed configs: built in code, or read from a YAML scene
// file by sim/loader/load_scene.h (sections airframe, controller, reference, initial, simulation, world,
// arm and the force elements'; the render and panels sections belong to render/ and plot/).
#include <Eigen/Core>
#include <algorithm>
#include <any>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "sim/dynamics/integrator.h"
#include "sim/estimators/state_estimator.h"
#include "sim/forces/wind.h"
#include "sim/model/airframe.h"
#include "sim/model/arm.h"
#include "sim/model/initial_state.h"
#include "sim/model/world.h"
#include "sim/planar/planar_setup.h"
#include "sim/reference/reference.h"
#include "sim/sensors/state_sensor.h"
#include "sim/spec/controller_spec.h"
#include "sim/spec/force_element_spec.h"

namespace rotorlab {

struct SimulationConfig {
  double duration_s = 10.0;
  double dynamics_step_s = 0.001;
  double controller_period_s = 0.001;  // controller output is held between its ticks
  double log_period_s = 0.01;          // 0: log every dynamics step
  IntegratorKind integrator = IntegratorKind::kRk4;
  // What sets the number of logged rows, for messages: "FILE:LINE: field 'simulation.log_rate_hz'" (or the
  // option that overrode it); empty for a config built in code.
  std::string log_rows_where;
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
  ControllerSpec controller;        // made by the controller registry's reader at load (sim/loader/controller_registry.h)
  PlanarSetup planar;               // the planar model's setup (ModelKind::kPlanar; sim/planar/planar_setup.h)
  ReferenceConfig reference;
  InitialState initial;
  SimulationConfig simulation;
  ArmConfig arm;                    // `arm:` (no links: no arm)
  World world;                      // `world.objects` (or the older `render.world`), drawn and simulated
  // The parsed document, for the layers that own the other sections (render, panels; checked at load by
  // app/scene_loading.h). Only the scene layer looks inside: sim/loader/scene_document.h.
  std::shared_ptr<const SceneDocument> document;
  WindConfig wind;                  // `wind:` (still air when absent): what the aerodynamics element flies in
  // `ground_effect:`, `contact:`, `aerodynamics:`...: the force elements the scene turns on, in the order
  // their forces are summed (none by default: without those sections only the rotors push).
  std::vector<ForceElementSpec> force_elements;
};

// The config of the scene's element of that config type, or nullptr when the scene does not turn it on.
template <class Config>
const Config* find_force_element(const Scene& scene) {
  for (const ForceElementSpec& e : scene.force_elements) {
    if (const Config* c = std::any_cast<Config>(&e.config)) return c;
  }
  return nullptr;
}

// Turns the element of `config`'s type on (replacing one already there) in its place in the sum, and
// returns its config as stored, for code that builds scenes.
template <class Config>
Config& set_force_element(Scene& scene, const Config& config) {
  ForceElementSpec spec = force_element_spec(config);
  std::vector<ForceElementSpec>& list = scene.force_elements;
  list.erase(std::remove_if(list.begin(), list.end(), [&](const ForceElementSpec& e) { return e.kind == spec.kind; }),
             list.end());
  const auto at = std::find_if(list.begin(), list.end(), [&](const ForceElementSpec& e) { return e.order > spec.order; });
  return *std::any_cast<Config>(&list.insert(at, std::move(spec))->config);
}

}  // namespace rotorlab
