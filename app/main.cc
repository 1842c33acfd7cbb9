// rotorlab: command-line entry point. Subcommands register themselves (app/command.h).
#include <cstdio>
#include <exception>
#include <string>
#include <vector>

#include "app/command.h"
#include "sim/input_error.h"

namespace {

void print_usage() {
  std::fprintf(stderr, "usage: rotorlab COMMAND ...\ncommands:\n");
  for (const auto& c : rotorlab::commands()) std::fprintf(stderr, "  rotorlab %s\n", c.usage.c_str());
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2 || std::string(argv[1]) == "--help" || std::string(argv[1]) == "-h") {
    print_usage();
    return argc < 2 ? 2 : 0;
  }
  const std::string name = argv[1];
  const std::vector<std::string> args(argv + 2, argv + argc);
  for (const auto& c : rotorlab::commands()) {
    if (c.name != name) continue;
    try {
      return c.run(args);
    } catch (const rotorlab::InputError& e) {
      std::fprintf(stderr, "rotorlab %s: error: %s\n", name.c_str(), e.what());
      return 2;
    } catch (const std::exception& e) {
      std::fprintf(stderr, "rotorlab %s: error: %s\n", name.c_str(), e.what());
      return 1;
    }
  }
  std::fprintf(stderr, "rotorlab: unknown command '%s'\n", name.c_str());
  print_usage();
  return 2;
}
