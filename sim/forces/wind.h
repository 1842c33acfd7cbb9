#pragma once
// Wind: the air's velocity in the world frame [m/s], the sum of up to three parts chosen per scene:
//   constant    v_c
//   gust        1-cosine: v_g(t) = A/2 (1 - cos(2 pi (t - t0) / D)) d for t0 <= t <= t0 + D, else 0
//               (peak A at t0 + D/2, d the unit direction)
//   turbulence  Dryden (dryden.h), its u axis along v_c's horizontal direction (world x when v_c has
//               none), v horizontal to the left of u, w up.
// The wind is the same everywhere around the vehicle (a function of time only). The turbulence filter's
// state is discrete state that the aerodynamics element keeps in the run's data; its value holds over a
// dynamics step.
#include <Eigen/Core>
#include <Eigen/Geometry>

#include "sim/forces/dryden.h"

namespace rotorlab {

struct GustConfig {
  bool enabled = false;
  double amplitude_m_s = 0.0;                                  // A: the peak speed
  Eigen::Vector3d direction = Eigen::Vector3d::UnitX();        // d, unit, world frame
  double start_s = 0.0;                                        // t0
  double duration_s = 1.0;                                     // D > 0
};

struct WindConfig {
  bool enabled = false;
  Eigen::Vector3d constant_m_s = Eigen::Vector3d::Zero();
  GustConfig gust;
  DrydenConfig dryden;
};

class Wind {
 public:
  // `step_s`: the dynamics step, for which the turbulence filter keeps its coefficients (dryden.h).
  explicit Wind(const WindConfig& config, double step_s = 0.0);

  const WindConfig& config() const { return config_; }
  // The turbulence state (0 without Dryden), its start and its update after a step of h_s.
  Eigen::Index state_size() const { return config_.dryden.enabled ? DrydenTurbulence::kStateSize : 0; }
  void init(Eigen::Ref<Eigen::VectorXd> state) const;
  void update(double h_s, Eigen::Ref<Eigen::VectorXd> state) const;
  // World-frame wind at t_s; `state` may be nullptr without Dryden.
  Eigen::Vector3d velocity_m_s(double t_s, const Eigen::VectorXd* state) const;
  // The gust part alone.
  Eigen::Vector3d gust_m_s(double t_s) const;

 private:
  WindConfig config_;
  DrydenTurbulence turbulence_;
  Eigen::Matrix3d turbulence_axes_;  // columns: u, v, w in the world frame
};

}  // namespace rotorlab
