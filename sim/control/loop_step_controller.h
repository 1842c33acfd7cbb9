#pragma once
// The gain tuner's step experiment on one inner loop of the 6-DoF cascade PID: the loops outside it are
// cut and its reference steps from 0 to `size` at t_s (sim/control/cascade_pid_controller.h, from_* stages):
//   rate:      w_d = size e_axis (body rates),              thrust m g / cos(tilt) (height about held)
//   attitude:  roll_d or pitch_d = size, yaw_d = initial,   thrust m g / cos(tilt)
//   velocity:  v_d = size e_axis (world), the rest of the cascade as in flight
// It logs the step's reference as the extra channel "<state>_ref" (q_ref, pitch_ref, vx_ref, ...), so
// `rotorlab analyze` and trajectory/step_metrics.h measure it like any other reference channel.
#include <memory>
#include <string>
#include <vector>

#include "sim/control/cascade_pid_controller.h"

namespace rotorlab {

enum class StepLoop { kRate, kAttitude, kVelocity };

struct LoopStep {
  StepLoop loop = StepLoop::kAttitude;
  int axis = 1;         // 0, 1, 2: p q r / roll pitch (yaw is stepped through the reference) / vx vy vz
  double t_s = 0.5;     // the step's time
  double size = 0.0;    // rad/s, rad or m/s
};

// The state column a step experiment measures: "q", "pitch", "vx", ...
std::string loop_step_channel(const LoopStep& step);

class LoopStepController : public Controller {
 public:
  LoopStepController(const Airframe& airframe, const CascadePidConfig& config, const LoopStep& step);
  void reset(const State& initial) override;
  ControlOutput update(const State& state, const ReferenceSample& reference, double dt_s) override;
  std::unique_ptr<Controller> clone() const override { return std::make_unique<LoopStepController>(*this); }
  std::vector<Channel> extra_channels() const override;

 private:
  CascadePidController cascade_;
  LoopStep step_;
  double hover_N_;
  double initial_yaw_rad_ = 0.0;
};

}  // namespace rotorlab
