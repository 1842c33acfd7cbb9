#include "sim/tune/gain_text.h"

#include <cstdio>
#include <cstdlib>

namespace rotorlab {

double rounded_gain(double value) {
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%.4g", value);
  return std::strtod(buf, nullptr);
}

std::string gain_text(const std::vector<double>& values) {
  auto one = [](double v) {
    char buf[32];
    std::snprintf(buf, sizeof(buf), "%.4g", v);
    return std::string(buf);
  };
  if (values.size() == 1) return one(values[0]);
  std::string s = "[";
  for (size_t i = 0; i < values.size(); ++i) s += (i ? ", " : "") + one(values[i]);
  return s + "]";
}

}  // namespace rotorlab
