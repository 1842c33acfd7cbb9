#pragma once
// The name of a run given by its trajectory CSV alone, as `analyze`, `plot` and `render` label runs
// without --label: no scene or render settings needed.
#include <string>

namespace rotorlab {

// The folder name for .../NAME/trajectory.csv (out/geometric/trajectory.csv -> geometric), else the file stem.
std::string run_label_from_csv(const std::string& csv);

}  // namespace rotorlab
