#include "app/trajectory_import.h"

#include <Eigen/Geometry>
#include <cmath>
#include <cstdio>
#include <functional>
#include <optional>
#include <vector>

#include "core/angles.h"
#include "trajectory/trajectory_contract.h"

namespace rotorlab {
namespace {

// Rotation of NED axes into ENU (x <-> y, z flipped): the matrix [[0,1,0],[1,0,0],[0,0,-1]].
Eigen::Quaterniond enu_from_ned() {
  Eigen::Matrix3d m;
  m << 0, 1, 0, 1, 0, 0, 0, 0, -1;
  return Eigen::Quaterniond(m);
}

// Rotation of FLU body axes into FRD: half a turn about x.
Eigen::Quaterniond frd_from_flu() { return Eigen::Quaterniond(Eigen::AngleAxisd(kPi, Eigen::Vector3d::UnitX())); }

// Heading pi/2 - yaw, wrapped to (-pi, pi] like the yaw rotorlab writes.
double world_yaw(double ned_yaw_rad) { return wrap_angle_rad(kPi / 2 - ned_yaw_rad); }

// One row's conversion, applied through column indices looked up once.
class NedRow {
 public:
  explicit NedRow(const TrajectoryTable& table) : table_(table) {
    for (const char* prefix : {"", "v"}) vectors_.push_back(indices({std::string(prefix) + "x", std::string(prefix) + "y",
                                                                     std::string(prefix) + "z"}));
    vectors_.push_back(indices({"x_ref", "y_ref", "z_ref"}));
    quaternion_ = indices({"qw", "qx", "qy", "qz"});
    euler_ = indices({"roll", "pitch", "yaw"});
    body_vectors_.push_back(indices({"p", "q", "r"}));
    body_vectors_.push_back(indices({"tau_x", "tau_y", "tau_z"}));
    yaw_ref_ = table.index("yaw_ref");
  }

  void convert(std::vector<double>& row) const {
    for (const auto& v : vectors_) {
      if (v.empty()) continue;
      const double north = row[v[0]], east = row[v[1]], down = row[v[2]];
      row[v[0]] = east;
      row[v[1]] = north;
      row[v[2]] = -down;
    }
    for (const auto& v : body_vectors_) {
      if (v.empty()) continue;
      row[v[1]] = -row[v[1]];
      row[v[2]] = -row[v[2]];
    }
    if (!quaternion_.empty()) {
      const Eigen::Quaterniond q_ned(row[quaternion_[0]], row[quaternion_[1]], row[quaternion_[2]], row[quaternion_[3]]);
      const Eigen::Quaterniond q = enu_from_ned() * q_ned * frd_from_flu();
      row[quaternion_[0]] = q.w();
      row[quaternion_[1]] = q.x();
      row[quaternion_[2]] = q.y();
      row[quaternion_[3]] = q.z();
    }
    if (!euler_.empty()) {
      row[euler_[1]] = -row[euler_[1]];
      row[euler_[2]] = world_yaw(row[euler_[2]]);
    }
    if (yaw_ref_) row[*yaw_ref_] = world_yaw(row[*yaw_ref_]);
  }

 private:
  // The indices of all `names`, or none when any is missing (a partial vector is left as it is).
  std::vector<size_t> indices(const std::vector<std::string>& names) const {
    std::vector<size_t> out;
    for (const auto& n : names) {
      const auto i = table_.index(n);
      if (!i) return {};
      out.push_back(*i);
    }
    return out;
  }

  const TrajectoryTable& table_;
  std::vector<std::vector<size_t>> vectors_, body_vectors_;
  std::vector<size_t> quaternion_, euler_;
  std::optional<size_t> yaw_ref_;
};

std::vector<double> row_of(const TrajectoryTable& table, size_t r) {
  std::vector<double> row(table.columns().size());
  for (size_t c = 0; c < row.size(); ++c) row[c] = table.column(c)[r];
  return row;
}

}  // namespace

TrajectoryTable ned_to_world(const TrajectoryTable& ned) {
  const NedRow rule(ned);
  TrajectoryTable world(ned.schema());
  for (size_t r = 0; r < ned.rows(); ++r) {
    std::vector<double> row = row_of(ned, r);
    rule.convert(row);
    world.append(row);
  }
  return world;
}

bool lacks_attitude(const TrajectoryTable& table) {
  for (const char* c : {"qw", "qx", "qy", "qz", "roll", "pitch", "yaw"}) {
    if (table.has(c)) return false;
  }
  return true;
}

TrajectoryTable with_level_attitude(const TrajectoryTable& table) {
  TrajectorySchema schema = table.schema();
  for (const char* c : {"qw", "qx", "qy", "qz"}) schema.add(*contract_channel(c));
  TrajectoryTable level(std::move(schema));
  for (size_t r = 0; r < table.rows(); ++r) {
    std::vector<double> row = row_of(table, r);
    row.insert(row.end(), {1.0, 0.0, 0.0, 0.0});
    level.append(row);
  }
  return level;
}

TrajectoryTable import_for_drawing(const std::string& path, bool ned) {
  TrajectoryTable table = TrajectoryTable::read_csv(path);
  if (ned) table = ned_to_world(table);
  if (!lacks_attitude(table)) return table;
  std::fprintf(stderr, "rotorlab: note: %s has no attitude columns (qw,qx,qy,qz or roll,pitch,yaw): drawing the "
               "airframe level, nose along x\n", path.c_str());
  return with_level_attitude(table);
}

}  // namespace rotorlab
