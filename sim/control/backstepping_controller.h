#pragma once
// Backstepping controller after S. Bouabdallah and R. Siegwart, "Backstepping and sliding-mode techniques
// applied to an indoor micro quadrotor", ICRA 2005. Each channel x1 (x, y, z, roll, pitch, yaw) is a double
// integrator x1'' = f(x) + b u; with the tracking error z1 = x1_d - x1, the virtual control x2_d = x1_d' + a1 z1
// and z2 = x2 - x1_d' - a1 z1, the law
//   u = (1/b) (z1 - f(x) + x1_d'' - a1 (z2 + a1 z1) - a2 z2)
// makes V = (z1^2 + z2^2)/2 decrease as V' = -a1 z1^2 - a2 z2^2 (so each channel is s^2 + (a1+a2) s + a1 a2 + 1).
//   position (x, y, z): u = desired acceleration a_d; F_d = m (a_d + g e3) (tilt limited as the cascade's);
//     U1 = F_d,z / (cos roll cos pitch) (B&S's altitude law), faded to 0 past 60 degrees of tilt;
//     roll_d = asin(b_x sin yaw - b_y cos yaw), pitch_d = atan2(b_x cos yaw + b_y sin yaw, b_z), b = F_d/|F_d|
//     (B&S's u_x, u_y inverted for the desired angles, with the measured yaw, which is what those dynamics hold);
//   attitude (roll, pitch, yaw): u = Euler-angle acceleration eta''; B&S's small-angle model (Euler rates =
//     body rates, coupling a1 q r + ...) is replaced by the exact Euler kinematics w = W(eta) eta', so
//     w' = W eta'' + W' eta' and tau = J w' + w x J w (singular only at pitch = +-90 degrees).
// x1_d' and x1_d'' of the attitude channels are the Euler rates of the reference's own attitude (differential
// flatness, sim/reference/flat_reference.h: from jerk, snap, yaw rate and acceleration); 0 for step references.
// Gains a1, a2 are per channel ([x, y, z] and [roll, pitch, yaw]), in 1/s.
#include <Eigen/Core>
#include <memory>

#include "sim/control/controller.h"
#include "sim/model/airframe.h"
#include "sim/model/mixer.h"

namespace rotorlab {

struct BacksteppingConfig {
  Eigen::Vector3d position_a1_1_s = Eigen::Vector3d(1.5, 1.5, 2.0);
  Eigen::Vector3d position_a2_1_s = Eigen::Vector3d(1.5, 1.5, 2.0);
  Eigen::Vector3d attitude_a1_1_s = Eigen::Vector3d(16.0, 16.0, 6.0);
  Eigen::Vector3d attitude_a2_1_s = Eigen::Vector3d(16.0, 16.0, 6.0);
  double max_tilt_rad = 30.0 * 3.14159265358979323846 / 180.0;  // largest angle of F_d from vertical
};


// One channel of the law above: the command u (before 1/b and f(x)) for x1, x1', x1_d, x1_d', x1_d''.
Eigen::Vector3d backstepping_law(const Eigen::Vector3d& z1, const Eigen::Vector3d& x2, const Eigen::Vector3d& x1_d_dot,
                                 const Eigen::Vector3d& x1_d_ddot, const Eigen::Vector3d& a1,
                                 const Eigen::Vector3d& a2);

class BacksteppingController : public Controller {
 public:
  BacksteppingController(const Airframe& airframe, const BacksteppingConfig& config);
  ControlOutput update(const State& state, const ReferenceSample& reference, double dt_s) override;
  std::unique_ptr<Controller> clone() const override { return std::make_unique<BacksteppingController>(*this); }
  // roll_d, pitch_d of the position loop (to plot against roll, pitch).
  std::vector<Channel> extra_channels() const override;

 private:
  BacksteppingConfig config_;
  double mass_kg_;
  double gravity_m_s2_;
  Eigen::Matrix3d inertia_;
  InverseMixer inverse_mixer_;
};

}  // namespace rotorlab
