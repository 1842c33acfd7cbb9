#pragma once
// Per-process scratch folders and files for the in-process bad-input tests (several test binaries run in
// parallel, so every name carries the process id).
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

namespace rotorlab::test {

// A fresh, empty folder TEMP/NAME_PID.
inline std::string make_scratch_dir(const std::string& name) {
  const std::string d = ::testing::TempDir() + name + "_" + std::to_string(getpid());
  std::filesystem::remove_all(d);
  std::filesystem::create_directories(d);
  return d;
}

// A per-process path TEMP/NAME_PID that does not exist (removed if it did): an output folder or file
// for the program under test to create, as a user's -o would be.
inline std::string fresh_output_path(const std::string& name) {
  const std::string path = ::testing::TempDir() + name + "_" + std::to_string(getpid());
  std::filesystem::remove_all(path);
  return path;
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
