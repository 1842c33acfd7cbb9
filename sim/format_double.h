#pragma once
// One printf-style number to text, for messages, reports and figure labels.
#include <cstdio>
#include <string>

namespace rotorlab {

// `printf_format` holds exactly one double conversion (e.g. "%.3g", "%.2f").
inline std::string format_double(double value, const char* printf_format) {
  char text[64];
  std::snprintf(text, sizeof text, printf_format, value);
  return text;
}

}  // namespace rotorlab
