#include "sim/trajectory_schema.h"

#include <regex>
#include <stdexcept>

namespace rotorlab {

TrajectorySchema::Handle TrajectorySchema::add(Channel channel) {
  if (find(channel.name)) throw std::invalid_argument("trajectory channel '" + channel.name + "' registered twice");
  channels_.push_back(std::move(channel));
  return channels_.size() - 1;
}

TrajectorySchema::Handle TrajectorySchema::add3(const char* const (&names)[3], const std::string& unit,
                                                ChannelKind kind, const std::string& group) {
  const Handle first = add({names[0], unit, kind, group});
  add({names[1], unit, kind, group});
  add({names[2], unit, kind, group});
  return first;
}

std::optional<TrajectorySchema::Handle> TrajectorySchema::find(const std::string& name) const {
  for (size_t i = 0; i < channels_.size(); ++i) {
    if (channels_[i].name == name) return i;
  }
  return std::nullopt;
}

const Channel* TrajectorySchema::channel(const std::string& name) const {
  const auto h = find(name);
  return h ? &channels_[*h] : nullptr;
}

std::vector<std::string> TrajectorySchema::column_names() const {
  std::vector<std::string> names;
  names.reserve(channels_.size());
  for (const Channel& c : channels_) names.push_back(c.name);
  return names;
}

Channel known_channel(const std::string& name) {
  struct Known {
    const char* pattern;
    const char* unit;
    ChannelKind kind;
    const char* group;
  };
  // One table for every column name rotorlab writes; first match wins.
  static const std::vector<std::pair<std::regex, Known>> table = [] {
    const Known known[] = {
        {"t", "s", ChannelKind::kTime, "time"},
        {"x|y|z", "m", ChannelKind::kPosition, "state"},
        {"vx|vy|vz", "m/s", ChannelKind::kVelocity, "state"},
        {"qw|qx|qy|qz", "", ChannelKind::kQuaternion, "state"},
        {"roll|pitch|yaw", "rad", ChannelKind::kAngle, "state"},
        {"p|q|r", "rad/s", ChannelKind::kRate, "state"},
        {"theta", "rad", ChannelKind::kAngle, "planar"},
        {"w[0-9]+", "rad/s", ChannelKind::kRotorSpeed, "rotors"},
        {"w[0-9]+_cmd", "rad/s", ChannelKind::kRotorSpeed, "rotors"},
        {"(x|y|z)_ref", "m", ChannelKind::kPosition, "reference"},
        {"yaw_ref", "rad", ChannelKind::kAngle, "reference"},
        {"theta_ref", "rad", ChannelKind::kAngle, "planar"},
        {"thrust", "N", ChannelKind::kForce, "control"},
        {"tau_x|tau_y|tau_z", "N m", ChannelKind::kTorque, "control"},
        {"x_p|z_p", "m", ChannelKind::kPosition, "planar"},
        {"T", "N", ChannelKind::kForce, "planar"},
        {"tau", "N m", ChannelKind::kTorque, "planar"},
        {"joint[0-9]+_q", "rad", ChannelKind::kAngle, "joints"},
        {"joint[0-9]+_qd", "rad/s", ChannelKind::kRate, "joints"},
        {"wind_x|wind_y|wind_z", "m/s", ChannelKind::kVelocity, "wind"},
        {"q_[A-Za-z][A-Za-z0-9_]*", "rad", ChannelKind::kAngle, "arm"},  // q_<joint>, q_<joint>_ref
        {"dq_[A-Za-z][A-Za-z0-9_]*", "rad/s", ChannelKind::kRate, "arm"},
        {"tau_[A-Za-z][A-Za-z0-9_]*", "N m", ChannelKind::kTorque, "arm"},
        {"ee_x|ee_y|ee_z", "m", ChannelKind::kPosition, "arm"},
    };
    std::vector<std::pair<std::regex, Known>> t;
    for (const Known& k : known) t.emplace_back(std::regex(k.pattern), k);
    return t;
  }();
  for (const auto& [pattern, k] : table) {
    if (std::regex_match(name, pattern)) return {name, k.unit, k.kind, k.group};
  }
  return {name, "", ChannelKind::kScalar, "other"};
}

TrajectorySchema schema_for_columns(const std::vector<std::string>& columns) {
  TrajectorySchema s;
  for (const std::string& c : columns) s.add(known_channel(c));
  return s;
}

}  // namespace rotorlab
