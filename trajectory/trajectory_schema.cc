#include "trajectory/trajectory_schema.h"

#include <cctype>
#include <limits>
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

namespace {

bool all_digits(const std::string& s, size_t begin, size_t end) {
  if (begin >= end) return false;
  for (size_t i = begin; i < end; ++i) {
    if (s[i] < '0' || s[i] > '9') return false;
  }
  return true;
}

bool has_number_between(const std::string& name, const std::string& prefix, const std::string& suffix) {
  if (name.size() < prefix.size() + suffix.size() + 1) return false;
  if (name.compare(0, prefix.size(), prefix) != 0) return false;
  if (name.compare(name.size() - suffix.size(), suffix.size(), suffix) != 0) return false;
  return all_digits(name, prefix.size(), name.size() - suffix.size());
}

// A name after `prefix`: a letter, then letters, digits and '_' (a joint's name).
bool has_name_after(const std::string& name, const std::string& prefix) {
  if (name.size() <= prefix.size() || name.compare(0, prefix.size(), prefix) != 0) return false;
  if (!std::isalpha(static_cast<unsigned char>(name[prefix.size()]))) return false;
  for (size_t i = prefix.size(); i < name.size(); ++i) {
    if (!std::isalnum(static_cast<unsigned char>(name[i])) && name[i] != '_') return false;
  }
  return true;
}

// A name pattern: alternatives separated by '|', each a literal, PREFIX#SUFFIX where '#' stands for
// one or more decimal digits, or PREFIX* where '*' stands for a name (has_name_after); plain string
// matching (std::regex trips GCC 12's -Wmaybe-uninitialized under
// sanitizers, and these patterns need nothing more).
bool matches(const std::string& name, const char* pattern) {
  const std::string p(pattern);
  size_t begin = 0;
  while (begin <= p.size()) {
    size_t end = p.find('|', begin);
    if (end == std::string::npos) end = p.size();
    const std::string alt = p.substr(begin, end - begin);
    const size_t hash = alt.find('#');
    const bool star = !alt.empty() && alt.back() == '*';
    if (star ? has_name_after(name, alt.substr(0, alt.size() - 1))
             : hash == std::string::npos ? name == alt
                                         : has_number_between(name, alt.substr(0, hash), alt.substr(hash + 1))) {
      return true;
    }
    begin = end + 1;
  }
  return false;
}

}  // namespace

std::optional<int> numbered_column(const std::string& name, const std::string& prefix, const std::string& suffix) {
  if (!has_number_between(name, prefix, suffix)) return std::nullopt;
  long long n = 0;
  for (size_t i = prefix.size(); i < name.size() - suffix.size(); ++i) {
    n = n * 10 + (name[i] - '0');
    if (n > std::numeric_limits<int>::max()) return std::nullopt;
  }
  return static_cast<int>(n);
}

Channel known_channel(const std::string& name) {
  struct Known {
    const char* pattern;
    const char* unit;
    ChannelKind kind;
    const char* group;
  };
  // One table for every column name rotorlab writes; first match wins ('#': one or more digits,
  // '*': a name, as arm joints have).
  static const Known known[] = {
      {"t", "s", ChannelKind::kTime, "time"},
      {"x|y|z", "m", ChannelKind::kPosition, "state"},
      {"vx|vy|vz", "m/s", ChannelKind::kVelocity, "state"},
      {"qw|qx|qy|qz", "", ChannelKind::kQuaternion, "state"},
      {"roll|pitch|yaw", "rad", ChannelKind::kAngle, "state"},
      {"p|q|r", "rad/s", ChannelKind::kRate, "state"},
      {"theta", "rad", ChannelKind::kAngle, "planar"},
      {"w#", "rad/s", ChannelKind::kRotorSpeed, "rotors"},
      {"w#_cmd", "rad/s", ChannelKind::kRotorSpeed, "rotors"},
      {"x_ref|y_ref|z_ref", "m", ChannelKind::kPosition, "reference"},
      {"yaw_ref", "rad", ChannelKind::kAngle, "reference"},
      {"theta_ref", "rad", ChannelKind::kAngle, "planar"},
      {"thrust", "N", ChannelKind::kForce, "control"},
      {"tau_x|tau_y|tau_z", "N m", ChannelKind::kTorque, "control"},
      {"x_p|z_p", "m", ChannelKind::kPosition, "planar"},
      {"T", "N", ChannelKind::kForce, "planar"},
      {"tau", "N m", ChannelKind::kTorque, "planar"},
      {"joint#_q", "rad", ChannelKind::kAngle, "joints"},
      {"joint#_qd", "rad/s", ChannelKind::kRate, "joints"},
      {"wind_x|wind_y|wind_z", "m/s", ChannelKind::kVelocity, "wind"},
      {"q_*", "rad", ChannelKind::kAngle, "arm"},  // q_<joint>, q_<joint>_ref
      {"dq_*", "rad/s", ChannelKind::kRate, "arm"},
      {"tau_*", "N m", ChannelKind::kTorque, "arm"},
      {"ee_x|ee_y|ee_z", "m", ChannelKind::kPosition, "arm"},
      {"payload_attached", "", ChannelKind::kScalar, "arm"},
  };
  for (const Known& k : known) {
    if (matches(name, k.pattern)) return {name, k.unit, k.kind, k.group};
  }
  return {name, "", ChannelKind::kScalar, "other"};
}

TrajectorySchema schema_for_columns(const std::vector<std::string>& columns) {
  TrajectorySchema s;
  for (const std::string& c : columns) s.add(known_channel(c));
  return s;
}

}  // namespace rotorlab
