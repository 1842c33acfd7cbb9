#pragma once
// The gain tuner's step experiment: a copy of the scene, from rest at its initial position and heading,
// with one loop's reference stepped alone (sim/tune/tune_loops.h) and the candidate gains:
//   6-DoF rate, attitude, velocity, yaw_rate, vz:  LoopStepController (the loops outside cut);
//   6-DoF position (x), z, yaw:                    the cascade as in flight, a step waypoint;
//   planar pitch / x / height:                     mode pitch / position / height and a step.
// The step comes at kStepTime; the run lasts kStepTime + max(10 tau, 1 s), logged at least 100 times per
// tau (the measured t63 is interpolated between rows). The scene's other sections (wind, aerodynamics,
// contact, world) stay: the loop is tuned on the vehicle as the scene flies it.
#include <string>

#include "sim/run/simulator.h"
#include "sim/spec/scene.h"
#include "sim/tune/tune_loops.h"

namespace rotorlab {

constexpr double kStepTime_s = 0.5;

struct StepExperiment {
  std::string loop;        // a LoopSpec name
  double size = 0.0;       // the step, channel units (the loop's step_size)
  double duration_s = 0.0;
  double log_period_s = 0.0;
};

// The experiment of `loop` for a target time constant.
StepExperiment step_experiment(const Scene& scene, const LoopSpec& loop, double tau_target_s);

// The experiment's scene with `gains` (a copy of `scene`).
Scene experiment_scene(const Scene& scene, const TunableGains& gains, const StepExperiment& experiment);

// A scene flying `gains` as written (the scene's own reference): what tuned.yaml will fly.
Scene scene_with_gains(const Scene& scene, const TunableGains& gains);

}  // namespace rotorlab
