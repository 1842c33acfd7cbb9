#include "sim/control/loop_step_controller.h"

#include <algorithm>

namespace rotorlab {

std::string loop_step_channel(const LoopStep& step) {
  static const char* const rate[] = {"p", "q", "r"};
  static const char* const attitude[] = {"roll", "pitch", "yaw"};
  static const char* const velocity[] = {"vx", "vy", "vz"};
  const int a = std::clamp(step.axis, 0, 2);
  switch (step.loop) {
    case StepLoop::kRate: return rate[a];
    case StepLoop::kAttitude: return attitude[a];
    case StepLoop::kVelocity: return velocity[a];
  }
  return "";
}

LoopStepController::LoopStepController(const Airframe& airframe, const CascadePidConfig& config, const LoopStep& step)
    : cascade_(airframe, config), step_(step), hover_N_(airframe.mass_kg * airframe.gravity_m_s2) {}

void LoopStepController::reset(const State& initial) {
  cascade_.reset(initial);
  initial_yaw_rad_ = initial.roll_pitch_yaw_rad.z();
}

std::vector<Channel> LoopStepController::extra_channels() const {
  static const ChannelKind kinds[] = {ChannelKind::kRate, ChannelKind::kAngle, ChannelKind::kVelocity};
  static const char* const units[] = {"rad/s", "rad", "m/s"};
  const int k = static_cast<int>(step_.loop);
  return {{loop_step_channel(step_) + "_ref", units[k], kinds[k], "step"}};
}

ControlOutput LoopStepController::update(const State& s, const ReferenceSample& /*reference*/, double dt_s) {
  const double r = s.t_s >= step_.t_s - 1e-9 ? step_.size : 0.0;
  // Hover thrust along the body z axis, raised with the tilt (m g / cos tilt, capped at twice m g).
  const Eigen::Vector3d z_b = s.attitude * Eigen::Vector3d::UnitZ();
  const Eigen::Vector3d hover_force = z_b * (hover_N_ / std::max(0.5, z_b.z()));
  ControlOutput out;
  if (step_.loop == StepLoop::kRate) {
    Eigen::Vector3d w_d = Eigen::Vector3d::Zero();
    w_d[step_.axis] = r;
    out = cascade_.from_rates(s, hover_force, w_d, dt_s);
  } else if (step_.loop == StepLoop::kAttitude) {
    Eigen::Vector3d rpy_d(0.0, 0.0, initial_yaw_rad_);
    rpy_d[step_.axis] = r;
    out = cascade_.from_attitude(s, hover_force, rpy_d, 0.0, dt_s);
  } else {
    Eigen::Vector3d v_d = Eigen::Vector3d::Zero();
    v_d[step_.axis] = r;
    ReferenceSample hold;
    hold.yaw_rad = initial_yaw_rad_;
    out = cascade_.from_velocity(s, v_d, hold, dt_s);
  }
  out.logged = LoggedSignals::Constant(1, r);
  return out;
}

}  // namespace rotorlab
