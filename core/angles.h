#pragma once
// One pi, one degree conversion and one angle wrap for the whole project (sim, render, plot, app).
namespace rotorlab {

inline constexpr double kPi = 3.14159265358979323846;
inline constexpr double kRadPerDeg = kPi / 180.0;
inline constexpr double kDegPerRad = 180.0 / kPi;

// The angle in (-pi, pi] (so a half turn is +pi, never -pi). The yaw CSV columns, references and every
// angle difference use this one convention.
double wrap_angle_rad(double angle_rad);

}  // namespace rotorlab
