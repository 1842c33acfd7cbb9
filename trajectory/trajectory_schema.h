#pragma once
// TrajectorySchema: the channels of a trajectory (the CSV's columns) with what each one is: a unit, a
// kind (position, angle, rate, ...) and a group. Loggers register channels once and write rows through
// the handles they got back; consumers (plots, panels, step metrics, the renderer) ask the schema what a
// column is instead of guessing from its name. New channels (contact forces, joint angles, student
// signals) then need no change anywhere else.
//
// The schema a run registers is written beside its CSV (trajectory/trajectory_schema_file.h) and read
// back with it, so what the simulator declared is what every reader sees. A CSV without one gets the
// trajectory contract's channels for the contract's columns (trajectory/trajectory_contract.h) and kind
// kOther with no unit for the rest.
#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

namespace rotorlab {

enum class ChannelKind {
  kTime,         // s
  kPosition,     // m
  kVelocity,     // m/s
  kQuaternion,   // unit quaternion component (no unit)
  kAngle,        // rad, wrapped to (-pi, pi]
  kRate,         // rad/s (angular rate)
  kRotorSpeed,   // rad/s
  kForce,        // N
  kTorque,       // N m
  kOther,        // anything else (a unit given, or none)
};

struct Channel {
  std::string name;
  std::string unit;  // SI: "s", "m", "rad", "rad/s", "N", "N m", ...
  ChannelKind kind = ChannelKind::kOther;
  std::string group;  // "state", "rotors", "reference", "control", "planar", ...
  std::string description{};  // a short phrase for people reading the schema file; may be empty
};

// The kind as the schema file spells it: "time", "position", "velocity", "quaternion", "angle", "rate",
// "rotor_speed", "force", "torque", "other".
const char* kind_name(ChannelKind kind);
// The kind a schema file's name stands for, or nullopt.
std::optional<ChannelKind> kind_named(const std::string& name);
// Every kind name, ", "-separated, for messages.
std::string kind_names();
// The one unit a channel of `kind` has ("m" for kPosition, "" for kQuaternion), or nullptr for kOther, whose
// unit is whatever the channel says: consumers convert by kind (angles to degrees, ...), so a kind in
// another unit would be shown wrongly.
const char* kind_unit(ChannelKind kind);
// Why `channel` cannot be declared as it is ("" when it can): a unit that is not its kind's, or a column of
// the trajectory contract with another unit or kind than the contract's (readers take those columns by name).
std::string channel_problem(const Channel& channel);

class TrajectorySchema {
 public:
  using Handle = size_t;  // the channel's column index

  // Throws std::invalid_argument for a name already registered or a channel_problem (a logger bug, not
  // bad input).
  Handle add(Channel channel);

  const std::vector<Channel>& channels() const { return channels_; }
  std::optional<Handle> find(const std::string& name) const;
  // The channel of a name, or nullptr.
  const Channel* channel(const std::string& name) const;
  std::vector<std::string> column_names() const;

 private:
  std::vector<Channel> channels_;
};

// One row being filled: values set through handles, in any order.
class RowWriter {
 public:
  explicit RowWriter(const TrajectorySchema& schema) : row_(schema.channels().size(), 0.0) {}
  void set(TrajectorySchema::Handle h, double value) { row_[h] = value; }
  template <class V>
  void set_vector(TrajectorySchema::Handle first, const Eigen::MatrixBase<V>& v) {
    for (Eigen::Index i = 0; i < v.size(); ++i) row_[first + static_cast<size_t>(i)] = v[i];
  }
  const std::vector<double>& row() const { return row_; }

 private:
  std::vector<double> row_;
};

}  // namespace rotorlab
