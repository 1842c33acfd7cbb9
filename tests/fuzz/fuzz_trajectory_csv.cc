// Fuzzes the trajectory CSV reader (TrajectoryTable::read_csv: plot, render, compare, analyze inputs).
#include <cstdint>

#include "core/input_error.h"
#include "tests/fuzz/fuzz_input.h"
#include "trajectory/trajectory_table.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string& path = rotorlab::fuzz::write_input(data, size, ".csv");
  try {
    const rotorlab::TrajectoryTable table = rotorlab::TrajectoryTable::read_csv(path);
    for (size_t c = 0; c < table.columns().size(); ++c) {
      if (table.column(c).size() != table.rows()) __builtin_trap();  // every column as long as the table
    }
  } catch (const rotorlab::InputError&) {
  }
  return 0;
}
