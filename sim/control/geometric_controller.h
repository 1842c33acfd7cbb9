#pragma once
// Geometric tracking control on SE(3) (T. Lee, M. Leok, N. H. McClamroch, "Geometric tracking control of a
// quadrotor UAV on SE(3)", CDC 2010), written for this project's z-up world and FLU body:
//   e_x = x - x_d,  e_v = v - v_d
//   F_d = m (-k_x e_x - k_v e_v + g e3 + a_d)          (world; tilt of F_d limited, see below)
//   f   = F_d . R e3                                     (thrust along body z, >= 0)
//   b3_d = F_d/|F_d|,  b2_d = b3_d x b1_c/|.|,  b1_d = b2_d x b3_d,  b1_c = [cos yaw_d, sin yaw_d, 0]
//   e_R = 1/2 (R_d^T R - R^T R_d)^v,  e_W = W - R^T R_d W_d
//   M   = J (-k_R e_R - k_W e_W) + W x J W - J (W^ R^T R_d W_d - R^T R_d W_d')
// Gains are per unit mass (k_x [1/s^2], k_v [1/s]) and per unit inertia (k_R [1/s^2], k_W [1/s]): the paper's
// k_x = m k_x here and its k_R = J k_R, so the same gains fly quad, hexa and octo frames of any mass.
// Feed-forward: W_d, W_d' come from the reference by differential flatness (reference_attitude()): the
// attitude R_r of the reference's own force m (a_d + g e3) and yaw (sim/reference/flat_reference.h), differentiated
// analytically with the reference's jerk and snap (minimum-jerk references have them). The derivatives of the feedback terms of F_d
// are left out (they vanish as e_x, e_v -> 0, so tracking is exact at steady state).
// Step references have zero velocity, acceleration, jerk and snap between waypoints: a waypoint jump is a
// pure step of e_x, and the tilt limit max_tilt (on F_d, as the cascade's) keeps the commanded attitude
// bounded; the attitude loop itself has no limit, which is what recovers from upside down (|e_R| < 1).
#include <Eigen/Core>
#include <memory>
#include <vector>

#include "sim/control/controller.h"
#include "sim/model/airframe.h"
#include "sim/model/mixer.h"
#include "sim/reference/flat_reference.h"

namespace rotorlab {

struct GeometricConfig {
  Eigen::Vector3d k_x_1_s2 = Eigen::Vector3d(4.0, 4.0, 6.0);    // position gain per unit mass
  Eigen::Vector3d k_v_1_s = Eigen::Vector3d(3.2, 3.2, 4.0);     // velocity gain per unit mass
  Eigen::Vector3d k_R_1_s2 = Eigen::Vector3d(250.0, 250.0, 60.0);  // attitude gain per unit inertia
  Eigen::Vector3d k_W_1_s = Eigen::Vector3d(30.0, 30.0, 14.0);     // body-rate gain per unit inertia
  double max_tilt_rad = 35.0 * 3.14159265358979323846 / 180.0;    // largest angle of F_d from vertical
};


// Lee's desired rotation for a desired force (world) and heading yaw.
Eigen::Matrix3d geometric_desired_rotation(const Eigen::Vector3d& force_N, double yaw_rad);
// e_R = 1/2 (R_d^T R - R^T R_d)^v.
Eigen::Vector3d attitude_error(const Eigen::Matrix3d& r_d, const Eigen::Matrix3d& r);

class GeometricController : public Controller {
 public:
  GeometricController(const Airframe& airframe, const GeometricConfig& config);
  ControlOutput update(const State& state, const ReferenceSample& reference, double dt_s) override;
  std::unique_ptr<Controller> clone() const override { return std::make_unique<GeometricController>(*this); }
  // e_R (x, y, z) and e_W (x, y, z): the paper's attitude and rate errors, to plot their convergence.
  std::vector<Channel> extra_channels() const override;

 private:
  Eigen::Vector3d desired_force(const State& s, const ReferenceSample& ref) const;
  GeometricConfig config_;
  double mass_kg_;
  double gravity_m_s2_;
  Eigen::Matrix3d inertia_;
  InverseMixer inverse_mixer_;
};

}  // namespace rotorlab
