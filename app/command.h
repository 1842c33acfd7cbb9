#pragma once
// A subcommand of the rotorlab program. Each lives in its own app/cmd_*.cc and registers itself:
//   static const bool kRegistered = rotorlab::register_command({"name", "usage...", &run});
// run() returns the exit code; throwing InputError exits 2 with its message, other errors exit 1.
#include <optional>
#include <string>
#include <vector>

namespace rotorlab {

struct Command {
  std::string name;
  std::string usage;  // one line: "simulate SCENE.yaml -o DIR [--log-rate HZ]"
  int (*run)(const std::vector<std::string>& args);  // args after the subcommand name
};

bool register_command(const Command& command);
const std::vector<Command>& commands();

// Small shared argument helpers: value after a flag, or fallback; throws InputError if missing.
std::string flag_value(const std::vector<std::string>& args, const std::string& flag, const std::string& fallback);
bool has_flag(const std::vector<std::string>& args, const std::string& flag);
// Positional arguments (those not starting with '-' and not the value of a flag in `valued_flags`).
std::vector<std::string> positionals(const std::vector<std::string>& args, const std::vector<std::string>& valued_flags);
// The number after `flag` (nullopt when the flag is absent). Throws InputError "option FLAG 'TEXT': allowed:
// ALLOWED" unless it is a finite number inside [lo, hi]; `positive` also refuses 0.
std::optional<double> number_flag(const std::vector<std::string>& args, const std::string& flag, double lo, double hi,
                                  const std::string& allowed, bool positive = false);
// Throws InputError naming any argument starting with '-' that is not in `known_flags`.
void check_flags(const std::vector<std::string>& args, const std::vector<std::string>& known_flags);

}  // namespace rotorlab
