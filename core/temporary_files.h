#pragma once
// Temporaries of outputs still being written (video.tmp.mp4, frames.tmp/), removed at exit() if the
// process ends while they exist. Every C++ error path already removes them in destructors; this covers a
// library that calls exit() from inside a render (PLplot's plexit does, on a plotting error), where no
// destructor runs, so that nothing half-written is left behind on any exit path but a crash or SIGKILL.
#include <string>
#include <vector>

namespace rotorlab {

// Registers `path` (a file or folder; "" registers nothing to remove) for the lifetime of the object.
class TemporaryPath {
 public:
  explicit TemporaryPath(std::string path);
  ~TemporaryPath();
  TemporaryPath(const TemporaryPath&) = delete;
  TemporaryPath& operator=(const TemporaryPath&) = delete;

 private:
  std::string path_;
};

// Registers folders a command created (an output folder and the parents it had to make) for the lifetime
// of the object: should the process end at once, each is removed after the temporaries if it is then empty
// (rmdir(2): a folder with anything in it stays, and a folder the user had is never registered).
class CreatedFolders {
 public:
  explicit CreatedFolders(std::vector<std::string> folders);
  ~CreatedFolders();
  CreatedFolders(const CreatedFolders&) = delete;
  CreatedFolders& operator=(const CreatedFolders&) = delete;

 private:
  std::vector<std::string> folders_;
};

// Removes every registered path now, then every registered folder left empty, innermost first (what exit()
// does; for a process that must end at once, app/'s signal watchdog). The lock file of an output folder is
// registered too.
void remove_registered_temporary_paths();

// Child processes (a batch entry's commands) that must not outlive this one: registered while they run,
// so a process that must end at once can stop and reap them first.
void register_child_process(int pid);
void unregister_child_process(int pid);
// SIGKILL to every registered child, then waits for each.
void stop_child_processes();

// How many paths are registered now (for tests).
int registered_temporary_paths();

}  // namespace rotorlab
