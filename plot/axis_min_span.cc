#include "plot/axis_min_span.h"

namespace rotorlab {
namespace {

struct UnitSpan {
  const char* unit;
  double span;
};

// Sized for the classroom airframes (0.5-2 kg, hover rotor speeds of 400-900 rad/s): each is a change a
// student would call "it moved", and a tenth of it is well above integration noise.
constexpr UnitSpan kSpans[] = {
    {"deg", 10.0},     // attitude, pitch, yaw, joint angles: a few degrees either side of level
    {"deg/s", 20.0},   // body rates
    {"m", 0.1},        // positions: 5 cm either side of a setpoint
    {"m/s", 0.2},      // velocities, wind
    {"rad/s", 50.0},   // rotor speeds: about a tenth of a hover speed
    {"N", 1.0},        // thrust, contact forces: a fifth of the default airframe's 4.9 N weight
    {"N\u00b7m", 0.01},  // body and joint torques: a few times the default airframe's hover corrections
};

}  // namespace

double min_axis_span(const std::string& display_unit, double fallback) {
  for (const UnitSpan& u : kSpans) {
    if (display_unit == u.unit) return u.span;
  }
  return fallback;
}

}  // namespace rotorlab
