#pragma once
// The one place tests make scratch folders and files: TEMP/rotorlab_PID_NAME (NAME last, so a file keeps
// its extension). ctest -j runs every test
// case in a process of its own, and other build folders may run the same tests at the same time, so every
// name carries the process id.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

namespace rotorlab::test {

// A per-process path TEMP/rotorlab_PID_NAME that does not exist (removed if it did): a file to write, or
// an output folder for the program under test to create, as a user's -o would be.
inline std::string scratch_path(const std::string& name) {
  const std::string path = ::testing::TempDir() + "rotorlab_" + std::to_string(getpid()) + "_" + name;
  std::filesystem::remove_all(path);
  return path;
}

// A fresh, empty folder TEMP/rotorlab_PID_NAME.
inline std::string make_scratch_dir(const std::string& name) {
  const std::string d = scratch_path(name);
  std::filesystem::create_directories(d);
  return d;
}

// Writes `text` (bytes as given) to DIR/NAME and returns the path.
inline std::string write_scratch_file(const std::string& dir, const std::string& name, const std::string& text) {
  const std::string path = dir + "/" + name;
  std::ofstream(path, std::ios::binary) << text;
  return path;
}

// The whole file's bytes ("" when it cannot be read).
inline std::string read_scratch_file(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

}  // namespace rotorlab::test
