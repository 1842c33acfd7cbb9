#pragma once
// After `simulate` or `run`: the flight checks of sim/run/flight_checks.h printed as warnings, and --strict.
#include <string>

#include "sim/spec/scene.h"
#include "trajectory/trajectory_table.h"

namespace rotorlab {

// Prints "rotorlab COMMAND: warning: below the floor at t = T s: z = Z m ..." (and the volume finding) to
// stderr. Returns kExitDiverged when there was a finding and `strict`, else 0.
int report_flight_checks(const std::string& command, const Scene& scene, const TrajectoryTable& trajectory,
                         bool strict);

}  // namespace rotorlab
