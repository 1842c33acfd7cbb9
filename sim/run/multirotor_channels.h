#pragma once
// The channels every rotorlab run logs (the CSV contract, in this order):
//   t, x, y, z, vx, vy, vz, qw, qx, qy, qz, roll, pitch, yaw, p, q, r, w1..wN, w1_cmd..wN_cmd,
//   x_ref, y_ref, z_ref, yaw_ref, thrust, tau_x, tau_y, tau_z
// registered in a schema from the contract's table (trajectory/trajectory_contract.h), and one row of
// them written through the handles. The planar runner registers the same channels first, then its own.
#include <Eigen/Core>
#include <Eigen/Geometry>

#include "sim/control/controller.h"
#include "trajectory/trajectory_schema.h"

namespace rotorlab {

class MultirotorChannels {
 public:
  MultirotorChannels(TrajectorySchema& schema, Eigen::Index rotor_count);
  // The state as measured, the saturated commands, the reference and what the controller asked for.
  void write(const State& s, const RotorVector& command_rad_s, const ReferenceSample& reference,
             const ControlOutput& out, RowWriter& row) const;

 private:
  using H = TrajectorySchema::Handle;
  H t_, position_, velocity_, qw_, rpy_, rates_, speeds_, commands_, reference_, yaw_ref_, thrust_, torque_;
};

}  // namespace rotorlab
