#include "sim/tune/tune_experiment.h"

#include <algorithm>
#include <memory>

#include "sim/control/loop_step_controller.h"

namespace rotorlab {
namespace {

// A step waypoint from the initial position and heading: `axis` 0..2 of the position, 3 the yaw.
ReferenceConfig step_reference(const Scene& scene, int axis, double size) {
  Waypoint start;
  start.position_m = scene.initial.position_m;
  start.yaw_rad = scene.initial.roll_pitch_yaw_rad.z();
  Waypoint end = start;
  end.t_s = kStepTime_s;
  if (axis < 3) {
    end.position_m[axis] += size;
  } else {
    end.yaw_rad += size;
  }
  ReferenceConfig r;
  r.interpolation = Interpolation::kStep;
  r.waypoints = {start, end};
  return r;
}

void set_cascade(Scene& s, const CascadePidConfig& config) {
  s.controller.type = "cascade_pid";
  s.controller.make = [config](const Scene& sc) { return std::make_unique<CascadePidController>(sc.airframe, config); };
}

void set_loop_step(Scene& s, const CascadePidConfig& config, const LoopStep& step) {
  s.controller.make = [config, step](const Scene& sc) {
    return std::make_unique<LoopStepController>(sc.airframe, config, step);
  };
}

void cascade_experiment(Scene& s, const CascadePidConfig& c, const std::string& loop, double size) {
  // Loops stepped through the reference: the whole cascade flies.
  const int reference_axis = loop == "position" ? 0 : loop == "z" ? 2 : loop == "yaw" ? 3 : -1;
  if (reference_axis >= 0) {
    s.reference = step_reference(s, reference_axis, size);
    set_cascade(s, c);
    return;
  }
  s.reference = step_reference(s, 0, 0.0);
  LoopStep step;
  step.t_s = kStepTime_s;
  step.size = size;
  step.loop = loop == "rate" || loop == "yaw_rate" ? StepLoop::kRate
              : loop == "attitude"                 ? StepLoop::kAttitude
                                                   : StepLoop::kVelocity;
  step.axis = loop == "rate" || loop == "attitude" ? 1 : loop == "velocity" ? 0 : 2;
  set_loop_step(s, c, step);
}

void planar_experiment(Scene& s, const std::string& loop, double size) {
  s.planar.pitch_reference.clear();
  s.planar.pitch_linear = false;
  s.planar.inputs.clear();
  if (loop == "pitch") {
    s.planar.mode = PlanarMode::kPitch;
    s.planar.pitch_reference = {{kStepTime_s, size}};
    s.reference = step_reference(s, 0, 0.0);
  } else if (loop == "x") {
    s.planar.mode = PlanarMode::kPosition;
    s.reference = step_reference(s, 0, size);
  } else {
    s.planar.mode = PlanarMode::kHeight;
    s.reference = step_reference(s, 2, size);
  }
}

}  // namespace

StepExperiment step_experiment(const Scene& scene, const LoopSpec& loop, double tau_target_s) {
  StepExperiment e;
  e.loop = loop.name;
  e.size = loop.step_size;
  e.duration_s = kStepTime_s + std::max(10.0 * tau_target_s, 1.0);
  e.log_period_s = std::max(scene.simulation.dynamics_step_s, std::min(scene.simulation.log_period_s, tau_target_s / 100.0));
  return e;
}

Scene experiment_scene(const Scene& scene, const TunableGains& gains, const StepExperiment& e) {
  Scene s = scene;
  s.initial.velocity_m_s.setZero();
  s.initial.body_rates_rad_s.setZero();
  s.initial.roll_pitch_yaw_rad.head<2>().setZero();
  s.initial.rotor_speeds_rad_s.clear();
  s.simulation.duration_s = e.duration_s;
  s.simulation.log_period_s = e.log_period_s;
  s.simulation.log_rows_where = scene.file + ": tune's " + e.loop + " step experiment";
  if (gains.planar) {
    s.planar.gains = gains.planar_gains;
    planar_experiment(s, e.loop, e.size);
  } else {
    cascade_experiment(s, gains.cascade, e.loop, e.size);
  }
  return s;
}

Scene scene_with_gains(const Scene& scene, const TunableGains& gains) {
  Scene s = scene;
  if (gains.planar) {
    s.planar.gains = gains.planar_gains;
  } else {
    set_cascade(s, gains.cascade);
  }
  return s;
}

}  // namespace rotorlab
