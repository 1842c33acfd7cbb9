#pragma once
// Scenes from inline YAML through the real loader (a temporary file each, removed again), for the scene
// loader's tests: load_text gives the Scene, error_of the InputError's message with the file's path
// replaced by "S" (so expectations read "S:3: field ...").
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdio>
#include <fstream>
#include <string>

#include "core/input_error.h"
#include "sim/loader/load_scene.h"

#include "tests/support/scratch_files.h"

namespace rotorlab::test {

// Writes `yaml` to a fresh file and returns its path.
inline std::string write_scene(const std::string& yaml) {
  static int counter = 0;
  const std::string path = scratch_path("scene_text_" + std::to_string(++counter) + ".yaml");
  std::ofstream(path) << yaml;
  return path;
}

inline Scene load_text(const std::string& yaml) {
  const std::string path = write_scene(yaml);
  Scene scene = load_scene(path);
  std::remove(path.c_str());
  return scene;
}

inline std::string error_of(const std::string& yaml) {
  const std::string path = write_scene(yaml);
  try {
    load_scene(path);
  } catch (const InputError& e) {
    std::remove(path.c_str());
    std::string message = e.what();
    for (size_t at = message.find(path); at != std::string::npos; at = message.find(path)) {
      message.replace(at, path.size(), "S");
    }
    return message;
  }
  std::remove(path.c_str());
  ADD_FAILURE() << "no InputError for:\n" << yaml;
  return "";
}

}  // namespace rotorlab::test
