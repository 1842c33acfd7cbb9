// Fuzzes the PNG reader (golden images, compare inputs, --background images).
#include <cstdint>

#include "core/input_error.h"
#include "render/image/png_io.h"
#include "tests/fuzz/fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string& path = rotorlab::fuzz::write_input(data, size, ".png");
  try {
    const rotorlab::Image image = rotorlab::read_png(path);
    const size_t expected = static_cast<size_t>(image.width) * static_cast<size_t>(image.height) * 4;
    if (image.width <= 0 || image.height <= 0 || image.rgba.size() != expected) __builtin_trap();
  } catch (const rotorlab::InputError&) {
  }
  return 0;
}
