#pragma once
// TrajectorySampler: a trajectory table turned into poses at any time, for the renderer and panels.
// Position, velocity, rotor speeds, references and joints are interpolated linearly; attitude by slerp.
// Attitude comes from qw,qx,qy,qz when present, else from roll,pitch,yaw (ZYX). Required: t, x, y, z.
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <optional>
#include <string>
#include <vector>

#include "trajectory/trajectory_table.h"

namespace rotorlab {

struct PoseSample {
  double t_s = 0.0;
  Eigen::Vector3d position_m = Eigen::Vector3d::Zero();
  Eigen::Quaterniond attitude = Eigen::Quaterniond::Identity();  // body to world
  Eigen::Vector3d velocity_m_s = Eigen::Vector3d::Zero();        // from vx,vy,vz or differentiated
  std::vector<double> rotor_speeds_rad_s;                         // w1..wN present in the file
  std::optional<Eigen::Vector3d> reference_m;                     // x_ref,y_ref,z_ref when present
};

class TrajectorySampler {
 public:
  // `source` names the file in messages. Throws InputError if required columns are missing.
  TrajectorySampler(TrajectoryTable table, std::string source);

  double start_s() const;
  double end_s() const;
  PoseSample at(double t_s) const;                       // clamped to [start_s, end_s]
  // Any column at time t (linear); throws InputError naming the column if absent.
  double value(const std::string& column, double t_s) const;
  bool has(const std::string& column) const { return table_.has(column); }

  // The flown path and reference path as polylines (one point per row), for trails and auto framing.
  const std::vector<Eigen::Vector3d>& path_m() const { return path_m_; }
  std::vector<Eigen::Vector3d> reference_path_m() const;  // empty if no reference columns
  // Distinct reference targets (waypoints), in time order; empty if no reference columns.
  std::vector<Eigen::Vector3d> waypoints_m() const;
  const TrajectoryTable& table() const { return table_; }

 private:
  TrajectoryTable table_;
  std::string source_;
  std::vector<Eigen::Vector3d> path_m_;
  std::vector<Eigen::Quaterniond> attitude_;
  // (private helpers are the implementer's choice)
};

}  // namespace rotorlab
