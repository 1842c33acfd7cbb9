// Presets follow the rule in airframe.h: rotor i at (i-1)*360/N deg (+180/N for x) CCW from +x,
// odd rotors CCW, even CW.
#include "sim/model/airframe.h"

#include <gtest/gtest.h>

#include <cmath>

#include "core/input_error.h"

namespace rotorlab {
namespace {

RotorDefaults defaults() {
  RotorDefaults d;
  d.thrust_factor_N_s2 = 5.57e-6;
  d.drag_factor_N_m_s2 = 1.36e-7;
  d.max_speed_rad_s = 1500.0;
  return d;
}

TEST(Airframe, PresetNames) {
  const std::vector<std::string> expected = {"quad_plus", "quad_x", "hexa_plus", "hexa_x", "octo_plus", "octo_x"};
  EXPECT_EQ(preset_names(), expected);
}

TEST(Airframe, QuadPlusLayout) {
  const auto r = preset_rotors("quad_plus", 0.17, defaults());
  ASSERT_EQ(r.size(), 4u);
  // 1 front (+x), 2 left (+y), 3 back, 4 right.
  EXPECT_NEAR(r[0].position_m.x(), 0.17, 1e-12);
  EXPECT_NEAR(r[1].position_m.y(), 0.17, 1e-12);
  EXPECT_NEAR(r[2].position_m.x(), -0.17, 1e-12);
  EXPECT_NEAR(r[3].position_m.y(), -0.17, 1e-12);
  EXPECT_EQ(r[0].spin, Spin::kCCW);
  EXPECT_EQ(r[1].spin, Spin::kCW);
  EXPECT_EQ(r[2].spin, Spin::kCCW);
  EXPECT_EQ(r[3].spin, Spin::kCW);
}

TEST(Airframe, QuadXLayout) {
  const auto r = preset_rotors("quad_x", 0.17, defaults());
  const double c = 0.17 / std::sqrt(2.0);
  // 1 front-left, 2 back-left, 3 back-right, 4 front-right.
  EXPECT_NEAR(r[0].position_m.x(), c, 1e-12);
  EXPECT_NEAR(r[0].position_m.y(), c, 1e-12);
  EXPECT_NEAR(r[1].position_m.x(), -c, 1e-12);
  EXPECT_NEAR(r[1].position_m.y(), c, 1e-12);
  EXPECT_NEAR(r[2].position_m.x(), -c, 1e-12);
  EXPECT_NEAR(r[2].position_m.y(), -c, 1e-12);
  EXPECT_NEAR(r[3].position_m.x(), c, 1e-12);
  EXPECT_NEAR(r[3].position_m.y(), -c, 1e-12);
}

TEST(Airframe, HexaAndOctoAreOnTheCircleWithAlternatingSpin) {
  for (const std::string name : {"hexa_plus", "hexa_x", "octo_plus", "octo_x"}) {
    const auto r = preset_rotors(name, 0.2, defaults());
    const size_t n = name.rfind("hexa", 0) == 0 ? 6u : 8u;
    ASSERT_EQ(r.size(), n) << name;
    const double offset = name.find("_x") != std::string::npos ? M_PI / static_cast<double>(n) : 0.0;
    for (size_t i = 0; i < n; ++i) {
      const double a = 2.0 * M_PI * static_cast<double>(i) / static_cast<double>(n) + offset;
      EXPECT_NEAR(r[i].position_m.x(), 0.2 * std::cos(a), 1e-12) << name << i;
      EXPECT_NEAR(r[i].position_m.y(), 0.2 * std::sin(a), 1e-12) << name << i;
      EXPECT_EQ(r[i].spin, i % 2 == 0 ? Spin::kCCW : Spin::kCW);
      EXPECT_EQ(r[i].max_speed_rad_s, 1500.0);
      EXPECT_EQ(r[i].axis, Eigen::Vector3d::UnitZ());
    }
  }
}

TEST(Airframe, UnknownPresetNamesTheAllowedOnes) {
  try {
    preset_rotors("quad_y", 0.17, defaults());
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("quad_x"), std::string::npos);
  }
}

}  // namespace
}  // namespace rotorlab
