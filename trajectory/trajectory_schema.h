#pragma once
// TrajectorySchema: the channels of a trajectory (the CSV's columns) with what each one is: a unit, a
// kind (position, angle, rate, ...) and a group. Loggers register channels once and write rows through
// the handles they got back; consumers (plots, panels, the renderer) ask the schema what a column is
// instead of guessing from its name. New channels (contact forces, joint angles, student signals) then
// need no change anywhere else.
//
// A CSV read from any source carries only names: schema_for_columns() gives the channels rotorlab knows
// (the contract below, planar and joint columns) their kinds and units, and the rest kind kScalar.
#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

namespace rotorlab {

enum class ChannelKind {
  kTime,         // s
  kPosition,     // m
  kVelocity,     // m/s
  kQuaternion,   // unit quaternion component
  kAngle,        // rad, wrapped to (-pi, pi]
  kRate,         // rad/s (angular rate)
  kRotorSpeed,   // rad/s
  kForce,        // N
  kTorque,       // N m
  kScalar,       // anything else (unit given or empty)
};

struct Channel {
  std::string name;
  std::string unit;  // SI: "s", "m", "rad", "rad/s", "N", "N m", ...
  ChannelKind kind = ChannelKind::kScalar;
  std::string group;  // "state", "rotors", "reference", "control", "planar", ...
};

class TrajectorySchema {
 public:
  using Handle = size_t;  // the channel's column index

  // Throws std::invalid_argument for a name already registered (a logger bug, not bad input).
  Handle add(Channel channel);
  // Three channels NAMEs[i] of one kind and unit (x y z, p q r, ...); returns the first handle.
  Handle add3(const char* const (&names)[3], const std::string& unit, ChannelKind kind, const std::string& group);

  const std::vector<Channel>& channels() const { return channels_; }
  std::optional<Handle> find(const std::string& name) const;
  // The channel of a name, or nullptr.
  const Channel* channel(const std::string& name) const;
  std::vector<std::string> column_names() const;

 private:
  std::vector<Channel> channels_;
};

// Kind and unit of a column named as rotorlab writes it (t, x, roll, w3, w3_cmd, tau_x, theta, ...).
Channel known_channel(const std::string& name);
// The N of a column named PREFIX N SUFFIX with N one or more decimal digits ("w12_cmd" with "w", "_cmd"
// gives 12), or nullopt; an N too large for an int (a hostile CSV header) is nullopt too.
std::optional<int> numbered_column(const std::string& name, const std::string& prefix, const std::string& suffix);
TrajectorySchema schema_for_columns(const std::vector<std::string>& columns);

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
