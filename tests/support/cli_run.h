#pragma once
// Running the real `rotorlab` program (ROTORLAB_EXE) from a CLI test: exit code and everything it printed.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <thread>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>

#include "tests/support/scratch_files.h"

namespace rotorlab::testing {

struct CliRun {
  int exit_code = -1;
  std::string output;  // stdout and stderr together
};

// `prefix` goes before the program (e.g. "timeout -s INT 1 "). The log is per process and per call, so
// ctest -j's parallel processes and other build folders never share it.
// A fresh log file name for one call: per process and per call.
inline std::string cli_log_path() {
  static int calls = 0;
  return rotorlab::test::scratch_path("cli_" + std::to_string(++calls) + ".txt");
}

// The call's result: its exit code and the log's text (the log is removed).
inline CliRun cli_result(int exit_code, const std::string& log) {
  CliRun run;
  run.exit_code = exit_code;
  std::ifstream in(log);
  std::stringstream text;
  text << in.rdbuf();
  run.output = text.str();
  std::remove(log.c_str());
  return run;
}

inline CliRun run_rotorlab(const std::string& arguments, const std::string& prefix = "") {
  const std::string log = cli_log_path();
  const std::string command = prefix + std::string(ROTORLAB_EXE) + " " + arguments + " > " + log + " 2>&1";
  const int status = std::system(command.c_str());
  return cli_result(WIFEXITED(status) ? WEXITSTATUS(status) : -1, log);
}

// Ctrl-C at a known point: starts the program, waits until `started` exists (e.g. the output folder's
// lock, taken after the signal handlers are installed; at most 120 s), lets it run `then_s` more, sends
// SIGINT. A fixed delay from the start instead ("timeout -s INT 2") can fire before a slow start
// (sanitized build, loaded machine) has installed the handlers, and then tests nothing of ours.
inline CliRun run_rotorlab_interrupted(const std::string& arguments, const std::string& started, double then_s) {
  const std::string log = cli_log_path();
  const std::string command = "exec " + std::string(ROTORLAB_EXE) + " " + arguments + " > " + log + " 2>&1";
  const pid_t child = fork();
  if (child == 0) {
    execl("/bin/sh", "sh", "-c", command.c_str(), static_cast<char*>(nullptr));
    _exit(127);
  }
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(120);
  int status = 0;
  bool exited = false;
  while (!std::filesystem::exists(started) && std::chrono::steady_clock::now() < deadline) {
    if (waitpid(child, &status, WNOHANG) == child) {
      exited = true;
      break;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  if (!exited) {
    std::this_thread::sleep_for(std::chrono::duration<double>(then_s));
    kill(child, SIGINT);
    waitpid(child, &status, 0);
  }
  return cli_result(WIFEXITED(status) ? WEXITSTATUS(status) : WIFSIGNALED(status) ? 128 + WTERMSIG(status) : -1, log);
}

}  // namespace rotorlab::testing
