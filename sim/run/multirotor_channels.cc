#include "sim/run/multirotor_channels.h"

#include <string>

namespace rotorlab {

MultirotorChannels::MultirotorChannels(TrajectorySchema& schema, Eigen::Index rotor_count) {
  t_ = schema.add({"t", "s", ChannelKind::kTime, "time"});
  position_ = schema.add3({"x", "y", "z"}, "m", ChannelKind::kPosition, "state");
  velocity_ = schema.add3({"vx", "vy", "vz"}, "m/s", ChannelKind::kVelocity, "state");
  qw_ = schema.add({"qw", "", ChannelKind::kQuaternion, "state"});
  schema.add3({"qx", "qy", "qz"}, "", ChannelKind::kQuaternion, "state");
  rpy_ = schema.add3({"roll", "pitch", "yaw"}, "rad", ChannelKind::kAngle, "state");
  rates_ = schema.add3({"p", "q", "r"}, "rad/s", ChannelKind::kRate, "state");
  speeds_ = schema.channels().size();
  for (Eigen::Index i = 1; i <= rotor_count; ++i) {
    schema.add({"w" + std::to_string(i), "rad/s", ChannelKind::kRotorSpeed, "rotors"});
  }
  commands_ = schema.channels().size();
  for (Eigen::Index i = 1; i <= rotor_count; ++i) {
    schema.add({"w" + std::to_string(i) + "_cmd", "rad/s", ChannelKind::kRotorSpeed, "rotors"});
  }
  reference_ = schema.add3({"x_ref", "y_ref", "z_ref"}, "m", ChannelKind::kPosition, "reference");
  yaw_ref_ = schema.add({"yaw_ref", "rad", ChannelKind::kAngle, "reference"});
  thrust_ = schema.add({"thrust", "N", ChannelKind::kForce, "control"});
  torque_ = schema.add3({"tau_x", "tau_y", "tau_z"}, "N m", ChannelKind::kTorque, "control");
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
