#include "sim/forces/wind.h"

#include <cmath>

namespace rotorlab {
namespace {

constexpr double kPi = 3.14159265358979323846;

// u along the mean wind's horizontal direction (world x if it has none), v = z x u, w = z.
Eigen::Matrix3d turbulence_axes(const Eigen::Vector3d& mean_m_s) {
  Eigen::Vector3d u(mean_m_s.x(), mean_m_s.y(), 0.0);
  u = u.norm() > 1e-9 ? Eigen::Vector3d(u.normalized()) : Eigen::Vector3d(Eigen::Vector3d::UnitX());
  Eigen::Matrix3d axes;
  axes.col(0) = u;
  axes.col(1) = Eigen::Vector3d::UnitZ().cross(u);
  axes.col(2) = Eigen::Vector3d::UnitZ();
  return axes;
}

}  // namespace

Wind::Wind(const WindConfig& config, double step_s)
    : config_(config), turbulence_(config.dryden, step_s), turbulence_axes_(turbulence_axes(config.constant_m_s)) {}

void Wind::init(Eigen::Ref<Eigen::VectorXd> state) const {
  if (config_.dryden.enabled) turbulence_.init(state);
}

void Wind::update(double h_s, Eigen::Ref<Eigen::VectorXd> state) const {
  if (config_.dryden.enabled) turbulence_.step(h_s, state);
}

Eigen::Vector3d Wind::gust_m_s(double t_s) const {
  const GustConfig& g = config_.gust;
  if (!g.enabled || t_s < g.start_s || t_s > g.start_s + g.duration_s) return Eigen::Vector3d::Zero();
  const double shape = 0.5 * (1.0 - std::cos(2.0 * kPi * (t_s - g.start_s) / g.duration_s));
  return g.amplitude_m_s * shape * g.direction;
}

Eigen::Vector3d Wind::velocity_m_s(double t_s, const Eigen::VectorXd* state) const {
  Eigen::Vector3d v = config_.constant_m_s + gust_m_s(t_s);
  if (config_.dryden.enabled && state != nullptr) v += turbulence_axes_ * turbulence_.velocity_m_s(*state);
  return v;
}

}  // namespace rotorlab
