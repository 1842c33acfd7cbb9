#pragma once
// The `aerodynamics:` section's coefficients (RotorPy's names, aerodynamics.h has the equations). Kept
// apart from the element so the scene holds it without the force-element headers.

namespace rotorlab {

struct AerodynamicsConfig {
  bool enabled = false;                       // off unless the scene has an `aerodynamics:` section
  double c_Dx = 0.0, c_Dy = 0.0, c_Dz = 0.0;  // frame drag, N/(m/s)^2
  double k_d = 0.0;                           // rotor drag in the disc plane, N/(rad/s * m/s) = kg/rad
  double k_z = 0.0;                           // induced inflow (along the axis), N/(rad/s * m/s) = kg/rad
  double k_h = 0.0;                           // translational lift, N/(m/s)^2 = kg/m
  double k_flap = 0.0;                        // blade flapping moment, N m/(rad/s * m/s) = kg m/rad
};

}  // namespace rotorlab
