#pragma once
// Trajectory files from other tools, made drawable: NED (z down) files converted to rotorlab's world, and
// position-only files given a level attitude. rotorlab's world is z-up with x east, y north (ENU,
// sim/model/airframe.h) and its body frame FLU; PX4 and MATLAB's UAV Toolbox write NED with an FRD body.
#include <string>

#include "trajectory/trajectory_table.h"

namespace rotorlab {

// The same flight in rotorlab's frames, from a table in NED: positions, velocities and references
// (x, y, z) -> (y, x, -z); attitude q -> q_enu_ned * q * q_frd_flu (roll, pitch, yaw -> roll, -pitch,
// pi/2 - yaw; yaw_ref alike); body rates and torques (p, q, r) -> (p, -q, -r). Other columns unchanged.
TrajectoryTable ned_to_world(const TrajectoryTable& ned);

// True when the table has no attitude columns (neither qw, qx, qy, qz nor roll, pitch, yaw).
bool lacks_attitude(const TrajectoryTable& table);
// The table with qw = 1, qx = qy = qz = 0 added (level, nose along x), for drawing position-only files.
TrajectoryTable with_level_attitude(const TrajectoryTable& table);

// What `render` draws: read_csv, converted from NED when `ned`, level when it has no attitude (saying so
// on stderr, naming the file).
TrajectoryTable import_for_drawing(const std::string& path, bool ned);

}  // namespace rotorlab
