#pragma once
// Mixer and inverse mixer: the "Multicopter Mixer" (eq. 7-8) and "Multicopter Mixer Inverse" blocks.
//
// Mixer: F_M = [F_x F_y F_z tau_x tau_y tau_z]^T (body frame, about the CoG) = H * [w_1^2 ... w_N^2]^T,
// where column i of H is  [ C_T,i a_i ;  r_i x (C_T,i a_i) + spin_i C_D,i a_i ]  (a_i the unit thrust axis,
// r_i the hub position, spin +1 CW / -1 CCW, see airframe.h).
//
// Inverse mixer: squared speeds from a desired wrench through the Moore-Penrose pseudo-inverse of H
// (computed once, by complete orthogonal decomposition, so rank-deficient or non-square H is fine).
// For ordinary (coplanar, untilted) frames the controller asks for [F_z, tau_x, tau_y, tau_z] and the
// pseudo-inverse of H's rows 3..6 is used; tilted / fully-actuated frames may ask for the full 6-vector.
//
// Saturation policy (when some w_i^2 falls outside [w_min,i^2, w_max,i^2]):
//   1. yaw torque is sacrificed first: it is scaled down (towards 0) until the command fits; for a full
//      6-vector request (fully actuated frames) the sideways force F_x, F_y goes next, the same way;
//   2. if thrust + roll/pitch alone do not fit, the collective thrust is moved (up or down, as little as
//      possible) so that the full roll/pitch torque fits: attitude keeps the vehicle upright, thrust
//      errors only cost height for a moment;
//   3. if even that is impossible, roll/pitch torque is scaled down to the largest fraction that fits;
//   4. finally every w_i^2 is clipped to its limits (only bites for degenerate frames).
// The hot path allocates nothing: vectors have a fixed maximum size kMaxRotors.
#include <Eigen/Core>
#include <vector>

#include "sim/model/airframe.h"

namespace rotorlab {

// Enough for any frame a course flies (a coaxial octocopter has 16) with room for odd layouts; the
// fixed capacity keeps the hot path free of allocation.
constexpr int kMaxRotors = 32;
using RotorVector = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kMaxRotors, 1>;
using MixerMatrix = Eigen::Matrix<double, 6, Eigen::Dynamic, 0, 6, kMaxRotors>;
using Wrench = Eigen::Matrix<double, 6, 1>;  // [F_x F_y F_z tau_x tau_y tau_z], body frame, N and N m

// H (6 x N) from the rotor geometry. Throws InputError for more than kMaxRotors rotors or none.
MixerMatrix mixer_matrix(const std::vector<Rotor>& rotors);

// Upward thrust per squared speed with all rotors equal: sum_i C_T,i a_i,z  [N/(rad/s)^2].
double lift_factor_N_s2(const std::vector<Rotor>& rotors);
// Hover speed with all rotors equal: sqrt(m g / lift_factor_N_s2)  [rad/s].
double hover_speed_rad_s(const Airframe& airframe);

class Mixer {
 public:
  explicit Mixer(const std::vector<Rotor>& rotors);
  const MixerMatrix& matrix() const { return h_; }
  Eigen::Index rotor_count() const { return h_.cols(); }
  // Body wrench produced by real rotor speeds [rad/s].
  Wrench wrench(const RotorVector& speeds_rad_s) const {
    return h_ * speeds_rad_s.cwiseAbs2();
  }

 private:
  MixerMatrix h_;
};

class InverseMixer {
 public:
  explicit InverseMixer(const std::vector<Rotor>& rotors);
  Eigen::Index rotor_count() const { return h_.cols(); }

  // Rotor speeds [rad/s] for thrust along body z [N] and body torques [N m], saturated by the policy above.
  RotorVector speeds(double thrust_N, const Eigen::Vector3d& torque_N_m) const;
  // Rotor speeds for a full body wrench (fully-actuated frames): the same policy, with the sideways force
  // F_x, F_y given up (scaled towards 0) after yaw and before roll/pitch and thrust.
  RotorVector speeds(const Wrench& wrench) const;

  using Allocation4 = Eigen::Matrix<double, Eigen::Dynamic, 4, 0, kMaxRotors, 4>;
  using Allocation6 = Eigen::Matrix<double, Eigen::Dynamic, 6, 0, kMaxRotors, 6>;
  const Allocation4& allocation4() const { return a4_; }
  const Allocation6& allocation6() const { return a6_; }

 private:
  RotorVector saturate(const RotorVector& thrust_part, const RotorVector& roll_pitch_part,
                       const RotorVector& lateral_part, const RotorVector& yaw_part) const;
  MixerMatrix h_;
  Allocation4 a4_;  // pinv of H rows [F_z, tau_x, tau_y, tau_z]
  Allocation6 a6_;  // pinv of H
  RotorVector low_sq_, high_sq_;  // per-rotor limits on w^2
};

}  // namespace rotorlab
