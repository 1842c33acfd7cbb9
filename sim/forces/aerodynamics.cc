#include "sim/forces/aerodynamics.h"

namespace rotorlab {

Aerodynamics::Aerodynamics(const AerodynamicsConfig& config, const WindConfig& wind, double step_s)
    : config_(config), wind_(wind, step_s) {}

Eigen::Vector3d Aerodynamics::body_airspeed_m_s(const ForceInput& in) const {
  const Eigen::Vector3d air_m_s = StateLayout::velocity(in.x) - wind_.velocity_m_s(in.t_s, in.state);
  return StateLayout::quaternion(in.x).conjugate() * air_m_s;
}

void Aerodynamics::add_forces(const ForceInput& in, ForceAccumulator& acc) const {
  const AerodynamicsConfig& c = config_;
  const Eigen::Vector3d va = body_airspeed_m_s(in);
  acc.force_body_N -= va.norm() * Eigen::Vector3d(c.c_Dx, c.c_Dy, c.c_Dz).cwiseProduct(va);

  const Eigen::Vector3d rates_rad_s = StateLayout::body_rates(in.x);
  const auto speeds = in.model.layout().rotor_speeds(in.x);
  const std::vector<Rotor>& rotors = in.model.rotors();
  for (size_t i = 0; i < rotors.size(); ++i) {
    const Eigen::Vector3d& r = rotors[i].position_m;
    const Eigen::Vector3d& n = rotors[i].axis;
    const double w = speeds[static_cast<Eigen::Index>(i)];
    const Eigen::Vector3d vi = va + rates_rad_s.cross(r);
    const Eigen::Vector3d v_par = vi.dot(n) * n;
    const Eigen::Vector3d v_disc = vi - v_par;
    const Eigen::Vector3d f = -w * (c.k_d * v_disc + c.k_z * v_par) + c.k_h * v_disc.squaredNorm() * n;
    acc.force_body_N += f;
    acc.torque_body_N_m += r.cross(f) - c.k_flap * w * vi.cross(n);
  }
}

void Aerodynamics::init_discrete(const ForceInput& /*in*/, Eigen::VectorXd& state) const { wind_.init(state); }

void Aerodynamics::update_discrete(const ForceInput& /*in*/, double h_s, Eigen::VectorXd& state) const {
  wind_.update(h_s, state);
}

std::vector<Channel> Aerodynamics::channels() const {
  if (!wind_.config().enabled) return {};
  return {{"wind_x", "m/s", ChannelKind::kVelocity, "wind", "wind velocity, world frame"},
          {"wind_y", "m/s", ChannelKind::kVelocity, "wind", "wind velocity, world frame"},
          {"wind_z", "m/s", ChannelKind::kVelocity, "wind", "wind velocity, world frame"}};
}

void Aerodynamics::log(const ForceInput& in, Eigen::Ref<Eigen::VectorXd> values) const {
  if (wind_.config().enabled) values.head<3>() = wind_.velocity_m_s(in.t_s, in.state);
}

}  // namespace rotorlab
