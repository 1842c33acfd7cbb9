#include "sim/model/airframe.h"

#include <cmath>

#include "core/angles.h"
#include "core/input_error.h"

namespace rotorlab {
namespace {

struct PresetLayout {
  const char* name;
  int rotor_count;
  bool x_layout;  // offset by half a sector ("x") or rotor 1 on +x ("plus")
};

constexpr PresetLayout kPresets[] = {
    {"quad_plus", 4, false}, {"quad_x", 4, true},  {"hexa_plus", 6, false},
    {"hexa_x", 6, true},     {"octo_plus", 8, false}, {"octo_x", 8, true},
};

}  // namespace

std::vector<std::string> preset_names() {
  std::vector<std::string> names;
  for (const auto& p : kPresets) names.emplace_back(p.name);
  return names;
}

std::vector<Rotor> preset_rotors(const std::string& preset, double arm_length_m,
                                 const RotorDefaults& defaults) {
  for (const auto& p : kPresets) {
    if (preset != p.name) continue;
    const double sector_rad = 2.0 * kPi / p.rotor_count;
    std::vector<Rotor> rotors;
    for (int i = 0; i < p.rotor_count; ++i) {
      // Rotor i+1 at (i * 360/N [+ 180/N for x]) degrees counter-clockwise from +x (body FLU).
      const double angle_rad = i * sector_rad + (p.x_layout ? 0.5 * sector_rad : 0.0);
      Rotor r;
      r.position_m = Eigen::Vector3d(arm_length_m * std::cos(angle_rad),
                                     arm_length_m * std::sin(angle_rad), 0.0);
      r.axis = Eigen::Vector3d::UnitZ();
      r.spin = (i % 2 == 0) ? Spin::kCCW : Spin::kCW;  // odd-numbered (1-based) rotors spin CCW
      r.thrust_factor_N_s2 = defaults.thrust_factor_N_s2;
      r.drag_factor_N_m_s2 = defaults.drag_factor_N_m_s2;
      r.min_speed_rad_s = defaults.min_speed_rad_s;
      r.max_speed_rad_s = defaults.max_speed_rad_s;
      r.propeller_radius_m = defaults.propeller_radius_m;
      rotors.push_back(r);
    }
    return rotors;
  }
  std::string allowed;
  for (const auto& n : preset_names()) allowed += (allowed.empty() ? "" : ", ") + n;
  throw InputError("unknown airframe preset '" + preset + "'; allowed: " + allowed);
}

}  // namespace rotorlab
