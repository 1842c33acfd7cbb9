#pragma once
// Aerodynamics: RotorPy's lumped drag models (Folk et al. 2023, rotorpy/vehicles/multirotor.py) as one
// force element, with RotorPy's coefficient names. With R the attitude, v the velocity, Omega the body
// rates and v_wind the wind (wind.h):
//   body airspeed         v_a = R^T (v - v_wind)
//   frame drag            D = -|v_a| diag(c_Dx, c_Dy, c_Dz) v_a             at the CoG, body frame
//   rotor i's airspeed    v_i = v_a + Omega x r_i                            r_i its hub
//   rotor drag (H-force)  H_i = -w_i diag(k_d, k_d, k_z) v_i                 at the hub (k_z: induced inflow)
//   translational lift    T_i += k_h (v_i,x^2 + v_i,y^2)                     along the rotor axis, at the hub
//   blade flapping        M_i = -k_flap w_i (v_i x e_z)                      a moment
// w_i the rotor's real speed [rad/s]. The hub forces also act through their moment r_i x F.
// A tilted rotor (axis n_i != e_z) takes each term in its own frame, whose z is n_i: x, y above are the
// components of v_i in the rotor's disc plane. Since every term is symmetric about the rotor axis, the
// frame's turn about n_i does not matter and the terms are written without it:
//   v_par = (v_i . n_i) n_i,  v_disc = v_i - v_par
//   H_i = -w_i (k_d v_disc + k_z v_par),  T_i += k_h |v_disc|^2 n_i,  M_i = -k_flap w_i (v_i x n_i),
// which are RotorPy's formulas for n_i = e_z.
#include <memory>

#include "sim/forces/aerodynamics_config.h"
#include "sim/forces/force_element.h"
#include "sim/forces/wind.h"

namespace rotorlab {

class Aerodynamics final : public ForceElement {
 public:
  // `step_s`: the run's dynamics step (the turbulence filter's coefficients are computed for it once).
  Aerodynamics(const AerodynamicsConfig& config, const WindConfig& wind, double step_s = 0.0);

  const char* name() const override { return "aerodynamics"; }
  void add_forces(const ForceInput& in, ForceAccumulator& acc) const override;

  // The wind's turbulence filter is this element's discrete state.
  Eigen::Index discrete_state_size() const override { return wind_.state_size(); }
  void init_discrete(const ForceInput& in, Eigen::VectorXd& state) const override;
  void update_discrete(const ForceInput& in, double h_s, Eigen::VectorXd& state) const override;

  // wind_x, wind_y, wind_z (world frame, m/s) when the scene has wind.
  std::vector<Channel> channels() const override;
  void log(const ForceInput& in, Eigen::Ref<Eigen::VectorXd> values) const override;

  // Body airspeed v_a at a state [m/s].
  Eigen::Vector3d body_airspeed_m_s(const ForceInput& in) const;

 private:
  AerodynamicsConfig config_;
  Wind wind_;
};

}  // namespace rotorlab
