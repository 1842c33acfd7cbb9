#include "core/angles.h"

#include <cmath>

namespace rotorlab {

double wrap_angle_rad(double angle_rad) {
  double a = std::fmod(angle_rad + kPi, 2.0 * kPi);
  if (a <= 0.0) a += 2.0 * kPi;
  return a - kPi;
}

}  // namespace rotorlab
