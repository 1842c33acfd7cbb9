#pragma once
// StateLayout: the named slots of the plant's continuous state vector x (MuJoCo keeps qpos, qvel and act
// apart; the integrator here wants one vector, so the layout names its parts instead):
//   x = [ position_m(3) velocity_m_s(3) quaternion w x y z (4) body_rates_rad_s(3)   <- the base
//         joint_q(J) joint_qd(J)                                                       <- arm joints
//         rotor_speeds_rad_s(N) ]                                                      <- motor states
// Every block reads and writes x through these slots, never through numbers of its own, so adding joints
// (or any later state) moves the rotor speeds without breaking anyone.
#include <Eigen/Core>
#include <Eigen/Geometry>

namespace rotorlab {

class StateLayout {
 public:
  static constexpr Eigen::Index kPosition = 0;
  static constexpr Eigen::Index kVelocity = 3;
  static constexpr Eigen::Index kQuaternion = 6;  // w, x, y, z
  static constexpr Eigen::Index kBodyRates = 10;
  static constexpr Eigen::Index kBaseSize = 13;  // the rigid base alone

  StateLayout(Eigen::Index joint_count, Eigen::Index rotor_count) : joints_(joint_count), rotors_(rotor_count) {}

  Eigen::Index joint_count() const { return joints_; }
  Eigen::Index rotor_count() const { return rotors_; }
  Eigen::Index size() const { return kBaseSize + 2 * joints_ + rotors_; }
  Eigen::Index joint_q_index(Eigen::Index i) const { return kBaseSize + i; }
  Eigen::Index joint_qd_index(Eigen::Index i) const { return kBaseSize + joints_ + i; }
  Eigen::Index rotor_speeds_index() const { return kBaseSize + 2 * joints_; }

  template <class V>
  static auto position(V&& x) { return x.template segment<3>(kPosition); }
  template <class V>
  static auto velocity(V&& x) { return x.template segment<3>(kVelocity); }
  template <class V>
  static auto body_rates(V&& x) { return x.template segment<3>(kBodyRates); }
  template <class V>
  static auto base(V&& x) { return x.template head<kBaseSize>(); }
  // The quaternion's four numbers (w x y z), e.g. to renormalise them.
  template <class V>
  static auto quaternion_coeffs(V&& x) { return x.template segment<4>(kQuaternion); }
  template <class V>
  static Eigen::Quaterniond quaternion(const V& x) {
    return Eigen::Quaterniond(x[kQuaternion], x[kQuaternion + 1], x[kQuaternion + 2], x[kQuaternion + 3]);
  }
  template <class V>
  static void set_quaternion(V&& x, const Eigen::Quaterniond& q) {
    x.template segment<4>(kQuaternion) << q.w(), q.x(), q.y(), q.z();
  }
  template <class V>
  auto rotor_speeds(V&& x) const { return x.segment(rotor_speeds_index(), rotors_); }
  template <class V>
  auto joint_q(V&& x) const { return x.segment(joint_q_index(0), joints_); }
  template <class V>
  auto joint_qd(V&& x) const { return x.segment(joint_qd_index(0), joints_); }

 private:
  Eigen::Index joints_;
  Eigen::Index rotors_;
};

}  // namespace rotorlab
