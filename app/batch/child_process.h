#pragma once
// Running one piece of a batch as a child process of the rotorlab program itself, so that a submission
// that crashes, diverges or fills memory takes only its own process down, and its exit code and messages
// are exactly those of the single command.
#include <string>
#include <vector>

#include "core/stop_request.h"

namespace rotorlab {

struct ChildResult {
  int exit_code = -1;      // the child's exit status; 128 + N when it died of signal N (the shell's convention)
  int signal = 0;          // N when it died of a signal
  double wall_s = 0.0;
};

// The running program's own file (/proc/self/exe resolved), to start children and Slurm tasks with.
std::string self_executable();

// Runs argv (argv[0] the program) with stdin from /dev/null, stdout appended to `stdout_path` and stderr to
// `stderr_path`, and
// waits for it. When `stop` is requested meanwhile, the child gets SIGTERM (it cleans up and exits 130, as
// every command does) and is waited for: no child outlives the batch. Throws std::runtime_error when it
// cannot be started.
ChildResult run_child(const std::vector<std::string>& argv, const std::string& stdout_path,
                      const std::string& stderr_path, const StopRequest* stop);

}  // namespace rotorlab
