#pragma once
// Window cleaner (paper 4.2): keeps a roller pressed against a wall with a commanded normal force while it
// sweeps the wall in a raster. Around the cascade PID: in the wall's plane the cascade tracks the reference
// as usual; along the wall's outward normal n it is given no position or velocity error and, as its
// acceleration feedforward, the force to push with:
//   a_n = (-F_cmd - c v_n) / m        (v_n = v . n)
// an impedance with no stiffness: before contact the vehicle drifts to the wall at F_cmd / c, in contact
// the wall's reaction balances F_cmd (the cascade's attitude loop tilts the thrust to make it), with no
// model of the wall's stiffness or position. Before press_from_s it flies the reference as cascade_pid.
// Logs `press_force_cmd` (N): the normal force it asks for (0 before press_from_s).
#include <memory>

#include "sim/control/cascade_pid_controller.h"

namespace rotorlab {

struct WindowCleanerConfig {
  CascadePidConfig cascade = default_cascade_pid_config();
  Eigen::Vector3d wall_normal = -Eigen::Vector3d::UnitX();  // outward, from the wall towards the vehicle
  double press_force_N = 2.0;
  double damping_N_s_m = 8.0;  // c: approach speed F / c before contact
  double press_from_s = 0.0;
};

class WindowCleanerController : public Controller {
 public:
  WindowCleanerController(const Airframe& airframe, const WindowCleanerConfig& config);
  void reset(const State& initial) override { cascade_.reset(initial); }
  ControlOutput update(const State& state, const ReferenceSample& reference, double dt_s) override;
  std::vector<Channel> extra_channels() const override;
  std::unique_ptr<Controller> clone() const override { return std::make_unique<WindowCleanerController>(*this); }

 private:
  WindowCleanerConfig config_;
  double mass_kg_;
  CascadePidController cascade_;
};

}  // namespace rotorlab
