#pragma once
// Limits shared by the tracking controllers (cascade PID, geometric, backstepping).
#include <Eigen/Core>
#include <string>

namespace rotorlab {

// The least collective thrust the controllers ask for, as a fraction of the weight: rotors push one way only,
// so the inverse mixer makes torque by raising some rotors above this floor (mixer.h's saturation policy moves
// the collective as needed); with zero thrust it could make no torque at all, e.g. when upside down.
inline constexpr double kMinThrustFraction = 0.05;

// A desired force (world, z up) with at least 0.2 of the weight upwards (never command a flip) and its
// horizontal part capped so that it leans at most max_tilt_rad from vertical.
Eigen::Vector3d tilt_limited_force(Eigen::Vector3d force_N, double weight_N, double max_tilt_rad);


}  // namespace rotorlab
