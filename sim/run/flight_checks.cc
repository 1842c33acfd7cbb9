#include "sim/run/flight_checks.h"

#include <algorithm>
#include <cstdio>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "core/format_number.h"

namespace rotorlab {
namespace {

bool below_floor(double z_m, const FlightLimits& limits) {
  return limits.floor_z_m && z_m < *limits.floor_z_m - limits.floor_tolerance_m;
}

double nearest_anchor_m(const Eigen::Vector3d& p_m, const std::vector<Eigen::Vector3d>& anchors_m) {
  double best = std::numeric_limits<double>::infinity();
  for (const auto& a : anchors_m) best = std::min(best, (p_m - a).norm());
  return best;
}

std::string floor_text(const FlightLimits& limits) {
  return "floor z = " + format_number(*limits.floor_z_m) + " m, tolerance " + format_number(limits.floor_tolerance_m) + " m";
}

// The first row whose logged touchdown speed is above the crash speed (the column holds the latest
// touchdown's speed from that touchdown on).
std::optional<FlightViolation> first_crash(const TrajectoryTable& trajectory, const FlightLimits& limits) {
  const std::vector<std::string>& columns = trajectory.columns();
  if (std::find(columns.begin(), columns.end(), "touchdown_speed") == columns.end()) return std::nullopt;
  const auto& t = trajectory.column("t");
  const auto& v = trajectory.column("touchdown_speed");
  for (size_t i = 0; i < trajectory.rows(); ++i) {
    if (!(v[i] > limits.crash_speed_m_s)) continue;
    return FlightViolation{FlightFinding::kCrashed, t[i], v[i],
                           "crashed into a surface at t = " + format_number(t[i]) + " s at " + format_number(v[i]) +
                               " m/s (a touchdown faster than " + format_number(limits.crash_speed_m_s) + " m/s)"};
  }
  return std::nullopt;
}

// The row where some rotor's command first reached its maximum and stayed there for the longest stretch
// of consecutive rows, and that stretch's length.
struct Stretch {
  size_t first = 0;
  double length_s = 0.0;
};
Stretch longest_at_limit(const TrajectoryTable& trajectory, const std::vector<double>& max_rad_s) {
  const auto& t = trajectory.column("t");
  std::vector<const std::vector<double>*> commands;
  for (size_t i = 0; i < max_rad_s.size(); ++i) commands.push_back(&trajectory.column("w" + std::to_string(i + 1) + "_cmd"));
  Stretch best;
  constexpr size_t kNone = static_cast<size_t>(-1);
  size_t start = kNone;  // first row of the stretch at the limit that row k is in
  for (size_t k = 0; k < trajectory.rows(); ++k) {
    bool pinned = false;  // the saturated command equals the limit; a relative 1e-9 covers its printing
    for (size_t i = 0; i < commands.size() && !pinned; ++i) pinned = (*commands[i])[k] >= max_rad_s[i] * (1.0 - 1e-9);
    if (!pinned) {
      start = kNone;
      continue;
    }
    if (start == kNone) start = k;
    if (t[k] - t[start] > best.length_s) best = {start, t[k] - t[start]};
  }
  return best;
}

std::optional<FlightViolation> saturation(const TrajectoryTable& trajectory, const FlightLimits& limits) {
  if (limits.max_rotor_speed_rad_s.empty()) return std::nullopt;
  for (size_t i = 0; i < limits.max_rotor_speed_rad_s.size(); ++i) {
    if (!(limits.max_rotor_speed_rad_s[i] > 0.0) || !trajectory.has("w" + std::to_string(i + 1) + "_cmd")) return std::nullopt;
  }
  const Stretch s = longest_at_limit(trajectory, limits.max_rotor_speed_rad_s);
  if (s.length_s < limits.saturation_time_s) return std::nullopt;
  const double t0 = trajectory.column("t")[s.first];
  return FlightViolation{FlightFinding::kSaturated, t0, s.length_s,
                         "rotors saturated from t = " + format_number(t0) + " s for " + format_number(s.length_s) +
                             " s (a rotor's command at its max_speed for " + format_number(limits.saturation_time_s) +
                             " s or more: the controller asks for more than the rotors give)"};
}

}  // namespace

FlightLimits flight_limits_for(const Scene& scene) {
  FlightLimits limits;
  if (scene.world.ground.enabled) {
    limits.floor_z_m = scene.world.ground.height_m;
  } else {
    limits.floor_z_m.reset();
  }
  limits.anchors_m.push_back(scene.initial.position_m);
  for (const Waypoint& w : scene.reference.waypoints) limits.anchors_m.push_back(w.position_m);
  for (const Rotor& r : scene.airframe.rotors) limits.max_rotor_speed_rad_s.push_back(r.max_speed_rad_s);
  return limits;
}

std::vector<FlightViolation> check_flight(const TrajectoryTable& trajectory, const FlightLimits& limits) {
  const auto& t = trajectory.column("t");
  const auto& x = trajectory.column("x");
  const auto& y = trajectory.column("y");
  const auto& z = trajectory.column("z");
  std::optional<FlightViolation> floor, volume;
  for (size_t i = 0; i < trajectory.rows() && !(floor && volume); ++i) {
    if (!floor && below_floor(z[i], limits)) {
      floor = FlightViolation{FlightFinding::kBelowFloor, t[i], z[i],
                              "below the floor at t = " + format_number(t[i]) + " s: z = " + format_number(z[i]) + " m (" +
                                  floor_text(limits) + ")"};
    }
    if (volume || limits.anchors_m.empty()) continue;
    const double d_m = nearest_anchor_m(Eigen::Vector3d(x[i], y[i], z[i]), limits.anchors_m);
    if (d_m > limits.max_distance_m) {
      volume = FlightViolation{FlightFinding::kOutsideVolume, t[i], d_m,
                               "outside the flight volume at t = " + format_number(t[i]) + " s: (" + format_number(x[i]) + ", " +
                                   format_number(y[i]) + ", " + format_number(z[i]) + ") m is " + format_number(d_m) +
                                   " m from the start and every waypoint (limit " + format_number(limits.max_distance_m) +
                                   " m)"};
    }
  }
  std::vector<FlightViolation> out;
  if (floor) out.push_back(*floor);
  if (volume) out.push_back(*volume);
  if (const std::optional<FlightViolation> crash = first_crash(trajectory, limits)) out.push_back(*crash);
  if (const std::optional<FlightViolation> pinned = saturation(trajectory, limits)) out.push_back(*pinned);
  return out;
}

std::vector<size_t> waypoints_below_floor(const ReferenceConfig& reference, const FlightLimits& limits) {
  std::vector<size_t> out;
  for (size_t i = 0; i < reference.waypoints.size(); ++i) {
    if (below_floor(reference.waypoints[i].position_m.z(), limits)) out.push_back(i);
  }
  return out;
}

}  // namespace rotorlab
