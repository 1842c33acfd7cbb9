#pragma once
// Running the real `rotorlab` program (ROTORLAB_EXE) from a CLI test: exit code and everything it printed.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>

namespace rotorlab::testing {

struct CliRun {
  int exit_code = -1;
  std::string output;  // stdout and stderr together
};

// `prefix` goes before the program (e.g. "timeout -s INT 1 "). The log is per process and per call, so
// ctest -j's parallel processes and other build folders never share it.
inline CliRun run_rotorlab(const std::string& arguments, const std::string& prefix = "") {
  static int calls = 0;
  const std::string log = ::testing::TempDir() + "rotorlab_cli_" + std::to_string(getpid()) + "_" +
                          std::to_string(++calls) + ".txt";
  const std::string command = prefix + std::string(ROTORLAB_EXE) + " " + arguments + " > " + log + " 2>&1";
  const int status = std::system(command.c_str());
  CliRun run;
  run.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  std::ifstream in(log);
  std::stringstream text;
  text << in.rdbuf();
  run.output = text.str();
  std::remove(log.c_str());
  return run;
}

}  // namespace rotorlab::testing
