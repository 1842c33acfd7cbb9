#include "app/command.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "sim/input_error.h"

namespace rotorlab {
namespace {

std::vector<Command>& registry() {
  static std::vector<Command> all;  // function-local: safe from static initialisation order
  return all;
}

}  // namespace

bool register_command(const Command& command) {
  registry().push_back(command);
  std::sort(registry().begin(), registry().end(),
            [](const Command& a, const Command& b) { return a.name < b.name; });
  return true;
}

const std::vector<Command>& commands() { return registry(); }

std::string flag_value(const std::vector<std::string>& args, const std::string& flag,
                       const std::string& fallback) {
  for (size_t i = 0; i < args.size(); ++i) {
    if (args[i] != flag) continue;
    if (i + 1 >= args.size()) throw InputError("option " + flag + " needs a value");
    return args[i + 1];
  }
  return fallback;
}

bool has_flag(const std::vector<std::string>& args, const std::string& flag) {
  return std::find(args.begin(), args.end(), flag) != args.end();
}

std::vector<std::string> positionals(const std::vector<std::string>& args,
                                     const std::vector<std::string>& valued_flags) {
  std::vector<std::string> out;
  for (size_t i = 0; i < args.size(); ++i) {
    if (std::find(valued_flags.begin(), valued_flags.end(), args[i]) != valued_flags.end()) {
      ++i;
    } else if (args[i].empty() || args[i][0] != '-') {
      out.push_back(args[i]);
    }
  }
  return out;
}

std::optional<double> number_flag(const std::vector<std::string>& args, const std::string& flag, double lo, double hi,
                                  const std::string& allowed, bool positive) {
  const std::string text = flag_value(args, flag, "");
  if (text.empty()) return std::nullopt;
  size_t used = 0;
  double value = 0.0;
  try {
    value = std::stod(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used != text.size() || !std::isfinite(value) || value < lo || value > hi || (positive && value == 0.0)) {
    throw InputError("option " + flag + " '" + text + "': allowed: " + allowed);
  }
  return value;
}

void check_flags(const std::vector<std::string>& args, const std::vector<std::string>& known_flags) {
  for (const auto& a : args) {
    if (a.size() > 1 && a[0] == '-' && std::find(known_flags.begin(), known_flags.end(), a) == known_flags.end()) {
      std::string allowed;
      for (const auto& f : known_flags) allowed += " " + f;
      throw InputError("unknown option '" + a + "'; allowed:" + allowed);
    }
  }
}

}  // namespace rotorlab
