#include "trajectory/trajectory_schema.h"

#include <stdexcept>

#include "trajectory/trajectory_contract.h"

namespace rotorlab {
namespace {

struct KindInfo {
  ChannelKind kind;
  const char* name;
  const char* unit;  // nullptr: any
};

constexpr KindInfo kKinds[] = {
    {ChannelKind::kTime, "time", "s"},          {ChannelKind::kPosition, "position", "m"},
    {ChannelKind::kVelocity, "velocity", "m/s"}, {ChannelKind::kQuaternion, "quaternion", ""},
    {ChannelKind::kAngle, "angle", "rad"},       {ChannelKind::kRate, "rate", "rad/s"},
    {ChannelKind::kRotorSpeed, "rotor_speed", "rad/s"}, {ChannelKind::kForce, "force", "N"},
    {ChannelKind::kTorque, "torque", "N m"},     {ChannelKind::kOther, "other", nullptr},
};

const KindInfo& info(ChannelKind kind) {
  for (const KindInfo& k : kKinds) {
    if (k.kind == kind) return k;
  }
  return kKinds[sizeof(kKinds) / sizeof(kKinds[0]) - 1];
}

}  // namespace

const char* kind_name(ChannelKind kind) { return info(kind).name; }

std::optional<ChannelKind> kind_named(const std::string& name) {
  for (const KindInfo& k : kKinds) {
    if (name == k.name) return k.kind;
  }
  return std::nullopt;
}

std::string kind_names() {
  std::string names;
  for (const KindInfo& k : kKinds) names += (names.empty() ? "" : ", ") + std::string(k.name);
  return names;
}

const char* kind_unit(ChannelKind kind) { return info(kind).unit; }

std::string channel_problem(const Channel& c) {
  const char* unit = kind_unit(c.kind);
  if (unit != nullptr && c.unit != unit) {
    return std::string("kind '") + kind_name(c.kind) + "' is in '" + unit + "', not '" + c.unit +
           "' (give the values in " + (*unit ? std::string("'") + unit + "'" : std::string("no unit")) +
           ", or kind 'other')";
  }
  if (const std::optional<Channel> contract = contract_channel(c.name)) {
    if (contract->unit != c.unit || contract->kind != c.kind) {
      return "'" + c.name + "' is a column of rotorlab's trajectory contract, read by name as kind '" +
             kind_name(contract->kind) + "', unit '" + contract->unit + "'; declared as kind '" + kind_name(c.kind) +
             "', unit '" + c.unit + "'";
    }
  }
  return "";
}

TrajectorySchema::Handle TrajectorySchema::add(Channel channel) {
  if (find(channel.name)) throw std::invalid_argument("trajectory channel '" + channel.name + "' registered twice");
  const std::string problem = channel_problem(channel);
  if (!problem.empty()) throw std::invalid_argument("trajectory channel '" + channel.name + "': " + problem);
  channels_.push_back(std::move(channel));
  return channels_.size() - 1;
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

}  // namespace rotorlab
