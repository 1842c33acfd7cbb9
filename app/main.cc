// rotorlab: command-line entry point. Subcommands register themselves (app/command.h).
#include <string>
#include <vector>

#include "app/command.h"

int main(int argc, char** argv) { return rotorlab::run_command_line(std::vector<std::string>(argv + 1, argv + argc)); }
