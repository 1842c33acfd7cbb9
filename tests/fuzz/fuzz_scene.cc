// Fuzzes the scene loader every command uses (load_checked_scene: sim's sections, then render and panels).
#include <cstdint>

#include "app/scene_loading.h"
#include "core/input_error.h"
#include "tests/fuzz/fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string& path = rotorlab::fuzz::write_input(data, size, ".yaml");
  try {
    rotorlab::load_checked_scene(path, "fuzz");
  } catch (const rotorlab::InputError&) {
    // the documented answer to bad input
  }
  return 0;
}
