#include "sim/control/open_loop_controller.h"

#include <memory>
#include <string>


namespace rotorlab {

OpenLoopController::OpenLoopController(const Airframe& airframe, std::vector<OpenLoopEntry> schedule)
    : schedule_(std::move(schedule)) {
  const Mixer mixer(airframe.rotors);
  const InverseMixer inverse(airframe.rotors);
  for (const OpenLoopEntry& e : schedule_) {
    ControlOutput o;
    if (e.by_rotor_speeds) {
      o.rotor_speed_cmd_rad_s = e.rotor_speeds_rad_s;
      const Wrench w = mixer.wrench(e.rotor_speeds_rad_s);  // log what these speeds ask for
      o.thrust_N = w[2];
      o.torque_N_m = w.tail<3>();
    } else {
      o.rotor_speed_cmd_rad_s = inverse.speeds(e.thrust_N, e.torque_N_m);
      o.thrust_N = e.thrust_N;
      o.torque_N_m = e.torque_N_m;
    }
    outputs_.push_back(o);
  }
}

ControlOutput OpenLoopController::update(const State& state, const ReferenceSample& /*reference*/,
                                         double /*dt_s*/) {
  size_t i = 0;
  while (i + 1 < schedule_.size() && state.t_s >= schedule_[i + 1].t_s - 1e-12) ++i;
  return outputs_[i];
}


}  // namespace rotorlab
