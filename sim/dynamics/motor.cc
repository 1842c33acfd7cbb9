#include "sim/dynamics/motor.h"

namespace rotorlab {

MotorBank::MotorBank(const std::vector<Rotor>& rotors, double time_constant_s)
    : tau_s_(time_constant_s), inverse_tau_(time_constant_s > 0.0 ? 1.0 / time_constant_s : 0.0) {
  const auto n = static_cast<Eigen::Index>(rotors.size());
  min_rad_s_.resize(n);
  max_rad_s_.resize(n);
  for (Eigen::Index i = 0; i < n; ++i) {
    min_rad_s_[i] = rotors[static_cast<size_t>(i)].min_speed_rad_s;
    max_rad_s_[i] = rotors[static_cast<size_t>(i)].max_speed_rad_s;
  }
}

}  // namespace rotorlab
