#pragma once
// InputError: bad user input (scene file, trajectory CSV, command line). The CLI prints what() and exits 2.
// The message always names where (file:line, field or column) and what is allowed.
#include <stdexcept>
#include <string>

namespace rotorlab {

class InputError : public std::runtime_error {
 public:
  explicit InputError(const std::string& message) : std::runtime_error(message) {}
};

}  // namespace rotorlab
