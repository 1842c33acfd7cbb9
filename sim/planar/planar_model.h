#pragma once
// Planar 3-DoF quadrotor of the lab exercises (eq. 10), kept exactly as the students have it:
//   x'' = sin(theta) T/m,   z'' = g - cos(theta) T/m,   theta'' = tau / I_yy
// Axis convention: x forward, z DOWN (that is why gravity enters z'' with a + sign), theta the pitch
// angle, positive when it tilts the thrust towards +x; T >= 0 the total thrust, tau the pitch torque.
// In the z-up world of the trajectory CSV this is: x = x, height z = -z_planar, pitch = theta (a
// positive rotation about +y tilts body z towards +x), tau_y = tau.
#include <Eigen/Core>

namespace rotorlab {

struct PlanarParameters {
  double mass_kg = 0.5;
  double inertia_yy_kg_m2 = 3.68e-3;
  double gravity_m_s2 = 9.81;
};

// State [x, z, theta, x', z', theta'] (z down), SI.
using PlanarState = Eigen::Matrix<double, 6, 1>;

struct PlanarInput {
  double thrust_N = 0.0;
  double torque_N_m = 0.0;
};

class PlanarModel {
 public:
  explicit PlanarModel(const PlanarParameters& p) : p_(p) {}
  const PlanarParameters& parameters() const { return p_; }
  PlanarState derivative(const PlanarState& s, const PlanarInput& u) const;

 private:
  PlanarParameters p_;
};

}  // namespace rotorlab
