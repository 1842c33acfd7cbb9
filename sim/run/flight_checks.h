#pragma once
// Flight checks after a run: a trajectory that sinks below the floor (with contact off nothing stops the
// vehicle at z = 0), crashes into a surface (with contact on, the default) or flies far away from where the
// scene flies is reported instead of passing silently as a "successful" run.
//
// Rules, checked on every logged row:
//   below the floor:   z < floor_z_m - floor_tolerance_m (default floor z = 0, tolerance 0.05 m: a few
//                      centimetres of transient dip at a take-off from z = 0 are not a crash);
//   crashed:           a logged touchdown_speed (contact on) above crash_speed_m_s (default 2 m/s: a
//                      landing touches down at a few tenths, a fall from 20 cm at 2 m/s);
//   outside the volume: the distance from (x, y, z) to the nearest anchor (the initial position and every
//                      reference waypoint) exceeds max_distance_m (default 100 m);
//   saturated:         some rotor's command w<i>_cmd sits at that rotor's max_speed for at least
//                      saturation_time_s (default 0.5 s) of consecutive rows: the controller asked for more
//                      than the rotors give, so what it tracks is no longer what it commands. A take-off
//                      or a step that pins a rotor for a few tenths of a second is no finding.
// Each finding names the first row that breaks its rule. These are warnings, not divergence: divergence
// (sim/run/simulator.h: NaN/Inf, |position| > 1e4 m, |velocity| > 1e3 m/s, |body rate| > 1e3 rad/s) stops a
// run, these only look at the rows a finished run logged.
#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include "sim/spec/scene.h"
#include "trajectory/trajectory_table.h"

namespace rotorlab {

struct FlightLimits {
  std::optional<double> floor_z_m = 0.0;  // nullopt: no floor to sink through
  double floor_tolerance_m = 0.05;
  std::vector<Eigen::Vector3d> anchors_m;  // the flight volume's centres; empty: no volume check
  double max_distance_m = 100.0;
  double crash_speed_m_s = 2.0;
  std::vector<double> max_rotor_speed_rad_s;  // per rotor (w1_cmd...); empty: no saturation check
  double saturation_time_s = 0.5;
};

enum class FlightFinding { kBelowFloor, kOutsideVolume, kCrashed, kSaturated };

struct FlightViolation {
  FlightFinding kind = FlightFinding::kBelowFloor;
  double t_s = 0.0;      // the first logged row that breaks the rule
  double value_m = 0.0;  // z there (below floor), its distance to the nearest anchor (outside volume), the
                         // touchdown speed in m/s (crashed), or the longest stretch at the limit in s (saturated)
  std::string message;   // "below the floor at t = 2.31 s: z = -0.12 m (floor z = 0 m, tolerance 0.05 m)"
};

// The limits of a scene: the floor of its world (Scene::world.ground, z = 0, the ground every scene draws)
// and the initial position plus every reference waypoint as anchors, and its rotors' maximum speeds.
FlightLimits flight_limits_for(const Scene& scene);

// At most one violation per rule, in the order floor, volume, crash, saturation. Needs columns t, x, y, z
// (touchdown_speed for the crash rule and w1_cmd... for the saturation rule, each skipped without them).
std::vector<FlightViolation> check_flight(const TrajectoryTable& trajectory, const FlightLimits& limits);

// Indices (0-based) of reference waypoints below the floor (z < floor - tolerance); empty without a floor.
std::vector<size_t> waypoints_below_floor(const ReferenceConfig& reference, const FlightLimits& limits);

}  // namespace rotorlab
