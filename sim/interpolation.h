#pragma once
// How a reference moves between waypoints (the vehicle's, sim/reference.h, and the arm's joints).
namespace rotorlab {

enum class Interpolation { kStep, kLinear, kMinimumJerk };

}  // namespace rotorlab
