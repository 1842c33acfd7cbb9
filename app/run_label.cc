#include "app/run_label.h"

#include <filesystem>

namespace rotorlab {

std::string run_label_from_csv(const std::string& csv) {
  const std::filesystem::path p(csv);
  if (p.stem() == "trajectory" && p.has_parent_path() && !p.parent_path().filename().empty()) {
    return p.parent_path().filename().string();
  }
  return p.stem().string();
}

}  // namespace rotorlab
