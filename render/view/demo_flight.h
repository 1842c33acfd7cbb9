#pragma once
// A synthetic flight for renderer tests and benchmarks (no simulator needed): take-off to 1.5 m, then a
// circle of radius 2 m, banked into the turn, with rotor speeds and a step reference through waypoints.
#include <string>

#include "sim/model/airframe.h"
#include "trajectory/trajectory_sampler.h"

namespace rotorlab {

struct DemoFlightOptions {
  double duration_s = 10.0;
  double log_rate_hz = 100.0;
  int rotor_count = 4;
  double rotor_speed_rad_s = 600.0;   // hover-like: blurred discs at 30 fps
  std::string joint_column;           // "" = none, else a joint angle column sweeping +-0.8 rad
};

TrajectoryTable demo_flight_table(const DemoFlightOptions& options);

// A hover: constant position and attitude (ZYX roll, pitch, yaw) with all rotors at one speed.
TrajectoryTable hover_table(const Eigen::Vector3d& position_m, const Eigen::Vector3d& roll_pitch_yaw_rad,
                            int rotor_count, double rotor_speed_rad_s, double duration_s = 2.0);

// A preset airframe ("quad_x", ...) with the given arm length and 0.12 m propellers.
Airframe demo_airframe(const std::string& preset, double arm_length_m = 0.25);

}  // namespace rotorlab
