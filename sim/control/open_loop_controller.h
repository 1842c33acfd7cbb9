#pragma once
// Open-loop "controller" (lab exercise A style): plays fixed inputs from a time schedule, ignoring the
// state. Each schedule entry holds from its time t until the next entry's time (steps); before the first
// entry the first one applies. An entry gives either the rotor speed commands, or total thrust and body
// torques which go through the inverse mixer (and its saturation policy):
//   controller:
//     type: open_loop
//     schedule:
//       - {t: 0.0, thrust: 4.905, torque: [0, 0, 0]}        # N and N m, body frame
//       - {t: 1.0, rotor_speeds: [470, 470, 480, 480]}       # rad/s, one per rotor
#include <memory>
#include <vector>

#include "sim/control/controller.h"
#include "sim/model/mixer.h"

namespace rotorlab {

struct OpenLoopEntry {
  double t_s = 0.0;
  bool by_rotor_speeds = false;
  RotorVector rotor_speeds_rad_s;  // when by_rotor_speeds
  double thrust_N = 0.0;           // otherwise
  Eigen::Vector3d torque_N_m = Eigen::Vector3d::Zero();
};


class OpenLoopController : public Controller {
 public:
  OpenLoopController(const Airframe& airframe, std::vector<OpenLoopEntry> schedule);
  ControlOutput update(const State& state, const ReferenceSample& reference, double dt_s) override;
  std::unique_ptr<Controller> clone() const override { return std::make_unique<OpenLoopController>(*this); }

 private:
  std::vector<OpenLoopEntry> schedule_;
  std::vector<ControlOutput> outputs_;  // precomputed per entry
};

}  // namespace rotorlab
