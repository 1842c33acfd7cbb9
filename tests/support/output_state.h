#pragma once
// What a command left in its output folder: temporaries (NAME.tmp.PID.RANDOM[.EXT] files and folders of
// core/atomic_file.h, or any older *.tmp name) and files under final names, for the bad-input and full-disk
// tests ("nothing half-written under a final name, no temporaries").
#include <filesystem>
#include <string>
#include <vector>

namespace rotorlab::testing {

inline bool is_temporary_name(const std::string& name) {
  return name.find(".tmp.") != std::string::npos ||
         (name.size() >= 4 && name.compare(name.size() - 4, 4, ".tmp") == 0);
}

// Every path under `dir` (recursively) whose name is a temporary's.
inline std::vector<std::string> temporaries_in(const std::string& dir) {
  std::vector<std::string> found;
  std::error_code error;
  if (!std::filesystem::is_directory(dir, error)) return found;
  for (const auto& e : std::filesystem::recursive_directory_iterator(dir, error)) {
    if (is_temporary_name(e.path().filename().string())) found.push_back(e.path().string());
  }
  return found;
}

// Every regular file under `dir` (recursively) that is not a temporary (the lock file is none: it goes
// with the command).
inline std::vector<std::string> final_files_in(const std::string& dir) {
  std::vector<std::string> found;
  std::error_code error;
  if (!std::filesystem::is_directory(dir, error)) return found;
  for (const auto& e : std::filesystem::recursive_directory_iterator(dir, error)) {
    const std::string name = e.path().filename().string();
    if (e.is_regular_file() && !is_temporary_name(name) && name != ".rotorlab.lock") found.push_back(e.path().string());
  }
  return found;
}

}  // namespace rotorlab::testing
