#include "app/trajectory_compare.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include "app/trajectory_import.h"
#include "core/angles.h"
#include "core/input_error.h"
#include "trajectory/trajectory_sampler.h"

namespace rotorlab {
namespace {


// Accumulates squared differences for an RMS and the largest magnitude.
class Accumulator {
 public:
  void add(double difference) {
    sum_squares_ += difference * difference;
    max_ = std::max(max_, std::abs(difference));
    ++count_;
  }
  DifferenceStats stats() const {
    DifferenceStats s;
    s.compared = true;
    s.rms = count_ ? std::sqrt(sum_squares_ / static_cast<double>(count_)) : 0.0;
    s.max = max_;
    return s;
  }

 private:
  double sum_squares_ = 0.0, max_ = 0.0;
  size_t count_ = 0;
};

DifferenceStats not_compared(const std::string& why) {
  DifferenceStats s;
  s.not_compared_because = why;
  return s;
}

int rotor_count(const TrajectoryTable& t) {
  int n = 0;
  while (t.has("w" + std::to_string(n + 1))) ++n;
  return n;
}

// The sampler wants an attitude; a position-only table gets a level one, which is then not compared.
TrajectorySampler sampler_for(const TrajectoryTable& table, const std::string& name) {
  return TrajectorySampler(lacks_attitude(table) ? with_level_attitude(table) : table, name);
}

std::string span_text(const TrajectorySampler& s) {
  char text[96];
  std::snprintf(text, sizeof text, "%.6g .. %.6g s", s.start_s(), s.end_s());
  return text;
}

}  // namespace

TrajectoryDifference compare_trajectories(const TrajectoryTable& a, const std::string& a_name,
                                          const TrajectoryTable& b, const std::string& b_name) {
  const TrajectorySampler sa = sampler_for(a, a_name), sb = sampler_for(b, b_name);
  TrajectoryDifference d;
  d.start_s = std::max(sa.start_s(), sb.start_s());
  d.end_s = std::min(sa.end_s(), sb.end_s());
  if (d.end_s < d.start_s) {
    throw InputError("no common time span: " + a_name + " covers " + span_text(sa) + ", " + b_name + " covers " +
                     span_text(sb));
  }
  const int rotors = rotor_count(a);
  if (rotors > 0 && rotor_count(b) > 0 && rotors != rotor_count(b)) {
    throw InputError("rotor counts differ: " + a_name + " has w1..w" + std::to_string(rotors) + ", " + b_name +
                     " has w1..w" + std::to_string(rotor_count(b)));
  }
  Accumulator position, attitude, rotor;
  for (const double t : a.column("t")) {
    if (t < d.start_s || t > d.end_s) continue;
    const PoseSample pa = sa.at(t), pb = sb.at(t);
    ++d.samples;
    position.add((pa.position_m - pb.position_m).norm());
    attitude.add(pa.attitude.angularDistance(pb.attitude) * kDegPerRad);
    for (size_t i = 0; i < pa.rotor_speeds_rad_s.size() && i < pb.rotor_speeds_rad_s.size(); ++i) {
      rotor.add(pa.rotor_speeds_rad_s[i] - pb.rotor_speeds_rad_s[i]);
    }
  }
  d.position_m = position.stats();
  d.attitude_deg = lacks_attitude(a) || lacks_attitude(b)
                       ? not_compared((lacks_attitude(a) ? a_name : b_name) + " has no attitude columns")
                       : attitude.stats();
  d.rotor_speed_rad_s = rotors == 0 || rotor_count(b) == 0
                            ? not_compared((rotors == 0 ? a_name : b_name) + " has no rotor speed columns w1..wN")
                            : rotor.stats();
  return d;
}

namespace {

bool stat_within(const DifferenceStats& s, double tolerance) { return !s.compared || s.rms <= tolerance; }

std::string stat_line(const char* what, const DifferenceStats& s, double tolerance, const char* unit) {
  char line[256];
  if (!s.compared) {
    std::snprintf(line, sizeof line, "%-13s not compared: %s\n", what, s.not_compared_because.c_str());
  } else {
    std::snprintf(line, sizeof line, "%-13s RMS %.6g %s, max %.6g %s (tolerance RMS %g %s): %s\n", what, s.rms, unit,
                  s.max, unit, tolerance, unit, stat_within(s, tolerance) ? "within" : "OUTSIDE");
  }
  return line;
}

}  // namespace

bool within(const TrajectoryDifference& d, const TrajectoryTolerances& t) {
  return stat_within(d.position_m, t.position_m) && stat_within(d.attitude_deg, t.attitude_deg) &&
         stat_within(d.rotor_speed_rad_s, t.rotor_speed_rad_s);
}

std::string difference_report(const TrajectoryDifference& d, const TrajectoryTolerances& t) {
  char head[160];
  std::snprintf(head, sizeof head, "common time span %.6g .. %.6g s (%zu rows of A, B interpolated onto them)\n",
                d.start_s, d.end_s, d.samples);
  return head + stat_line("position", d.position_m, t.position_m, "m") +
         stat_line("attitude", d.attitude_deg, t.attitude_deg, "deg") +
         stat_line("rotor speeds", d.rotor_speed_rad_s, t.rotor_speed_rad_s, "rad/s") +
         (within(d, t) ? "trajectories match\n" : "trajectories differ\n");
}

}  // namespace rotorlab
