#include "sim/run/multirotor_channels.h"

#include <initializer_list>
#include <optional>
#include <stdexcept>
#include <string>

#include "trajectory/trajectory_contract.h"

namespace rotorlab {
namespace {

// The contract's channels come from its one table (trajectory/trajectory_contract.h), so the units the
// logger declares and the ones a CSV without a schema file gets cannot differ.
TrajectorySchema::Handle add_contract(TrajectorySchema& schema, const std::string& name) {
  const std::optional<Channel> channel = contract_channel(name);
  if (!channel) throw std::logic_error("'" + name + "' is not a trajectory contract column");
  return schema.add(*channel);
}

TrajectorySchema::Handle add_contract(TrajectorySchema& schema, std::initializer_list<const char*> names) {
  const TrajectorySchema::Handle first = schema.channels().size();
  for (const char* name : names) add_contract(schema, name);
  return first;
}

}  // namespace

MultirotorChannels::MultirotorChannels(TrajectorySchema& schema, Eigen::Index rotor_count) {
  t_ = add_contract(schema, "t");
  position_ = add_contract(schema, {"x", "y", "z"});
  velocity_ = add_contract(schema, {"vx", "vy", "vz"});
  qw_ = add_contract(schema, {"qw", "qx", "qy", "qz"});
  rpy_ = add_contract(schema, {"roll", "pitch", "yaw"});
  rates_ = add_contract(schema, {"p", "q", "r"});
  speeds_ = schema.channels().size();
  for (Eigen::Index i = 1; i <= rotor_count; ++i) add_contract(schema, "w" + std::to_string(i));
  commands_ = schema.channels().size();
  for (Eigen::Index i = 1; i <= rotor_count; ++i) add_contract(schema, "w" + std::to_string(i) + "_cmd");
  reference_ = add_contract(schema, {"x_ref", "y_ref", "z_ref"});
  yaw_ref_ = add_contract(schema, "yaw_ref");
  thrust_ = add_contract(schema, "thrust");
  torque_ = add_contract(schema, {"tau_x", "tau_y", "tau_z"});
}

void MultirotorChannels::write(const State& s, const RotorVector& command_rad_s, const ReferenceSample& reference,
                               const ControlOutput& out, RowWriter& row) const {
  row.set(t_, s.t_s);
  row.set_vector(position_, s.position_m);
  row.set_vector(velocity_, s.velocity_m_s);
  row.set_vector(qw_, Eigen::Vector4d(s.attitude.w(), s.attitude.x(), s.attitude.y(), s.attitude.z()));
  row.set_vector(rpy_, s.roll_pitch_yaw_rad);
  row.set_vector(rates_, s.body_rates_rad_s);
  row.set_vector(speeds_, s.rotor_speeds_rad_s);
  row.set_vector(commands_, command_rad_s);
  row.set_vector(reference_, reference.position_m);
  row.set(yaw_ref_, reference.yaw_rad);
  row.set(thrust_, out.thrust_N);
  row.set_vector(torque_, out.torque_N_m);
}

}  // namespace rotorlab
