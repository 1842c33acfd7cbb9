#pragma once
// Comparing two trajectory tables (`rotorlab compare A.csv B.csv`, for grading a submission against a
// reference): over the common time span, B is interpolated onto A's row times (positions and rotor
// speeds linearly, attitude by slerp: trajectory/trajectory_sampler.h) and the differences are reduced to
// RMS and maximum.
//   position: |p_A - p_B| in m
//   attitude: the angle of the rotation between the two attitudes (quaternion angular distance), deg;
//             not Euler angles subtracted, which wrap at +-180 deg and mix axes when tilted
//   rotor speeds: w_i,A - w_i,B in rad/s, the RMS over every rotor and sample
#include <string>

#include "trajectory/trajectory_table.h"

namespace rotorlab {

struct DifferenceStats {
  bool compared = false;
  std::string not_compared_because;  // when !compared
  double rms = 0.0;
  double max = 0.0;
};

struct TrajectoryDifference {
  double start_s = 0.0, end_s = 0.0;  // the common time span
  size_t samples = 0;                 // rows of A inside it
  DifferenceStats position_m, attitude_deg, rotor_speed_rad_s;
};

struct TrajectoryTolerances {  // on the RMS differences
  double position_m = 0.05;
  double attitude_deg = 2.0;
  double rotor_speed_rad_s = 20.0;
};

// Throws InputError naming the file (a_name / b_name) when a table lacks t, x, y, z, the spans do not
// overlap, or the rotor counts differ. Attitude (rotor speeds) is compared only when both tables have it.
TrajectoryDifference compare_trajectories(const TrajectoryTable& a, const std::string& a_name,
                                          const TrajectoryTable& b, const std::string& b_name);

// True when every compared quantity's RMS is within its tolerance.
bool within(const TrajectoryDifference& d, const TrajectoryTolerances& tolerances);
// The report `compare` prints: span, one line per quantity with RMS, max and tolerance, then the verdict.
std::string difference_report(const TrajectoryDifference& d, const TrajectoryTolerances& tolerances);

}  // namespace rotorlab
