#pragma once
// Numbers to text, for messages, reports and figure labels.
#include <cstdio>
#include <string>

namespace rotorlab {

// `printf_format` holds exactly one double conversion (e.g. "%.3g", "%.2f").
inline std::string format_number(double value, const char* printf_format) {
  char text[64];
  std::snprintf(text, sizeof text, printf_format, value);
  return text;
}

// A number in messages: 6 significant digits, as printf's %g ("0.27", "1e+04").
inline std::string format_number(double value) { return format_number(value, "%g"); }

}  // namespace rotorlab
