#pragma once
// Motor block (eq. 6): each rotor's real speed follows its command through B(s) = 1/(tau_M s + 1),
//   w_i' = (sat(w_cmd,i) - w_i) / tau_M,
// with the command first saturated to [min_speed, max_speed] of that rotor. tau_M = 0 means an ideal
// motor (the real speed equals the saturated command); the simulator then sets the speed directly.
#include <vector>

#include "sim/model/airframe.h"
#include "sim/model/mixer.h"

namespace rotorlab {

class MotorBank {
 public:
  MotorBank(const std::vector<Rotor>& rotors, double time_constant_s);

  double time_constant_s() const { return tau_s_; }
  bool ideal() const { return !(tau_s_ > 0.0); }
  // Command clipped to each rotor's [min, max] speed [rad/s].
  RotorVector saturate(const RotorVector& command_rad_s) const {
    return command_rad_s.cwiseMax(min_rad_s_).cwiseMin(max_rad_s_);
  }
  // d(speed)/dt [rad/s^2] for an already saturated command.
  template <class Speeds>
  RotorVector derivative(const Eigen::MatrixBase<Speeds>& speed_rad_s,
                         const RotorVector& saturated_command_rad_s) const {
    return (saturated_command_rad_s - speed_rad_s) * inverse_tau_;
  }

 private:
  double tau_s_;
  double inverse_tau_;
  RotorVector min_rad_s_, max_rad_s_;
};

}  // namespace rotorlab
