// Fuzzes the trajectory schema reader (trajectory.schema.json beside a CSV: plot, render, compare, analyze
// inputs): nlohmann/json parses it, rotorlab's checks walk what it parsed.
#include <cstdint>
#include <string>

#include "core/input_error.h"
#include "trajectory/trajectory_schema_file.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const rotorlab::TrajectorySchema schema =
        rotorlab::parse_schema_json(text, "fuzz.schema.json", {"t", "x", "heading"}, "fuzz.csv");
    if (schema.channels().size() != 3) __builtin_trap();  // accepted: exactly the header's columns
  } catch (const rotorlab::InputError&) {
  }
  return 0;
}
