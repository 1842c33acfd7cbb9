#pragma once
// Gains as `rotorlab tune` flies and writes them: 4 significant digits, so tuned.yaml reproduces the
// numbers, and lists as a YAML flow sequence.
#include <string>
#include <vector>

namespace rotorlab {

// "41.23" (4 significant digits, as tune writes and flies every gain) and "[a, b, c]".
double rounded_gain(double value);
std::string gain_text(const std::vector<double>& values);

}  // namespace rotorlab
