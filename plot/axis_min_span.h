#pragma once
// The smallest y span a scope axis shows for a quantity, by its display unit: a signal that stays put (a
// pitch held level, a hover height, a rotor speed at trim) is drawn as a flat line in a range where the
// lecturer's eye reads "constant", not magnified until numerical noise looks like motion.
#include <string>

namespace rotorlab {

// In display units ("deg", "deg/s", "m", "m/s", "rad/s", "N", "N·m"; docs/scopes.md lists the values);
// `fallback` for any other unit (a ratio, a student's own channel). Error groups (position_error,
// estimate_error) do not use it: there a small deviation is the lesson.
double min_axis_span(const std::string& display_unit, double fallback);

}  // namespace rotorlab
