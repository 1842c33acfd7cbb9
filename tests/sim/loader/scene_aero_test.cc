// Tests sim/loader/scene_aero.{h,cc}: the `aerodynamics:` and `wind:` sections, their defaults (RotorPy's
// Hummingbird, MIL-F-8785C's low-altitude turbulence) and every bad-input message.
#include "sim/loader/scene_aero.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "core/input_error.h"

namespace rotorlab {
namespace {

YamlSection root_of(const std::string& yaml) { return YamlSection(YAML::Load(yaml), "s.yaml", ""); }

std::string error_of(const std::string& yaml) {
  try {
    const YamlSection root = root_of(yaml);
    read_wind(root, read_aerodynamics(root));
  } catch (const InputError& e) {
    return e.what();
  }
  ADD_FAILURE() << "no InputError for:\n" << yaml;
  return "";
}

#define EXPECT_HAS(message, text) EXPECT_NE((message).find(text), std::string::npos) << (message)

TEST(SceneAero, OffWithoutTheSection) {
  const YamlSection root = root_of("airframe: {mass_kg: 0.5}");
  EXPECT_FALSE(read_aerodynamics(root).enabled);
  EXPECT_FALSE(read_wind(root, read_aerodynamics(root)).enabled);
}

TEST(SceneAero, AnEmptySectionTakesTheHummingbirdValues) {
  for (const char* yaml : {"aerodynamics:", "aerodynamics: {}"}) {
    const AerodynamicsConfig c = read_aerodynamics(root_of(yaml));
    EXPECT_TRUE(c.enabled) << yaml;
    EXPECT_EQ(c.c_Dx, 0.5e-2);
    EXPECT_EQ(c.c_Dy, 0.5e-2);
    EXPECT_EQ(c.c_Dz, 1e-2);
    EXPECT_EQ(c.k_d, 1.19e-4);
    EXPECT_EQ(c.k_z, 2.32e-4);
    EXPECT_EQ(c.k_h, 3.39e-3);
    EXPECT_EQ(c.k_flap, 0.0);
  }
}

TEST(SceneAero, RotorPyParameterLinesPasteIntoAFlowMap) {
  // The aerodynamic lines of rotorpy/vehicles/hummingbird_params.py as they are there (quoted keys,
  // trailing commas, Python comments), with the numbers changed so the test sees them read.
  const AerodynamicsConfig c = read_aerodynamics(root_of(R"(aerodynamics: {
    'c_Dx': 0.6e-2,  # parasitic drag in body x axis, N/(m/s)**2
    'c_Dy': 0.7e-2,  # parasitic drag in body y axis, N/(m/s)**2
    'c_Dz': 2e-2,  # parasitic drag in body z axis, N/(m/s)**2
    'k_d':   1.5e-04,          # rotor drag coefficient N/(rad*m/s**2) = kg/rad
    'k_z':   2.5e-04,          # induced inflow coefficient N/(rad*m/s**2) = kg/rad
    'k_h':   3.5e-3,           # translational lift coefficient (N/(m/s)**2) = kg/m
    'k_flap': 1e-5,              # Flapping moment coefficient Nm/(rad*m/s**2) = kg*m/rad
})"));
  EXPECT_EQ(c.c_Dx, 0.6e-2);
  EXPECT_EQ(c.c_Dy, 0.7e-2);
  EXPECT_EQ(c.c_Dz, 2e-2);
  EXPECT_EQ(c.k_d, 1.5e-4);
  EXPECT_EQ(c.k_z, 2.5e-4);
  EXPECT_EQ(c.k_h, 3.5e-3);
  EXPECT_EQ(c.k_flap, 1e-5);
}

TEST(SceneAero, WindParts) {
  const YamlSection root = root_of(R"(
aerodynamics: {}
wind:
  constant_m_s: [3, 4, 0]
  gust: {amplitude_m_s: 5, direction: [0, 2, 0], start_s: 2, duration_s: 0.5}
  dryden: {sigma_m_s: [1, 1, 0.5], length_scale_m: [10, 10, 5], seed: 42}
)");
  const WindConfig w = read_wind(root, read_aerodynamics(root));
  EXPECT_TRUE(w.enabled);
  EXPECT_EQ(w.constant_m_s, Eigen::Vector3d(3, 4, 0));
  EXPECT_TRUE(w.gust.enabled);
  EXPECT_EQ(w.gust.direction, Eigen::Vector3d(0, 1, 0));  // normalised
  EXPECT_EQ(w.gust.start_s, 2.0);
  EXPECT_EQ(w.gust.duration_s, 0.5);
  EXPECT_TRUE(w.dryden.enabled);
  EXPECT_EQ(w.dryden.seed, 42u);
  EXPECT_EQ(w.dryden.airspeed_m_s, 5.0);  // |constant| carries the turbulence
  EXPECT_EQ(w.dryden.length_scale_m, Eigen::Vector3d(10, 10, 5));
}

TEST(SceneAero, DrydenFromMilF8785cLowAltitude) {
  // h = 30.48 m = 100 ft, W20 = 10 m/s: sigma_w = 1 m/s, sigma_u = sigma_v = 1 / (0.177 + 0.0823)^0.4,
  // L_w = 100 ft, L_u = L_v = 100 / (0.2593)^1.2 ft.
  const YamlSection root = root_of(
      "aerodynamics: {}\nwind: {constant_m_s: [2, 0, 0], dryden: {wind_speed_20ft_m_s: 10, altitude_m: 30.48}}");
  const DrydenConfig d = read_wind(root, read_aerodynamics(root)).dryden;
  EXPECT_NEAR(d.sigma_m_s[2], 1.0, 1e-12);
  EXPECT_NEAR(d.sigma_m_s[0], 1.0 / std::pow(0.2593, 0.4), 1e-9);
  EXPECT_NEAR(d.sigma_m_s[1], d.sigma_m_s[0], 1e-15);
  EXPECT_NEAR(d.length_scale_m[2], 30.48, 1e-9);
  EXPECT_NEAR(d.length_scale_m[0], 30.48 / std::pow(0.2593, 1.2), 1e-9);
  EXPECT_EQ(d.airspeed_m_s, 2.0);
}

TEST(SceneAeroErrors, EveryBadInputNamesItsField) {
  EXPECT_HAS(error_of("aerodynamics: {c_dx: 0.1}"), "s.yaml:1: field 'aerodynamics.c_dx': unknown key; did you mean 'c_Dx'?");
  EXPECT_HAS(error_of("aerodynamics: {k_d: -1}"), "field 'aerodynamics.k_d': must be >= 0");
  EXPECT_HAS(error_of("wind: {constant_m_s: [1, 0, 0]}"), "add an 'aerodynamics:' section");
  EXPECT_HAS(error_of("aerodynamics: {}\nwind: {gust: {duration_s: 1}}"), "field 'wind.gust.amplitude_m_s': is required");
  EXPECT_HAS(error_of("aerodynamics: {}\nwind: {gust: {amplitude_m_s: 1, direction: [0, 0, 0]}}"),
             "field 'wind.gust.direction': must not be zero");
  EXPECT_HAS(error_of("aerodynamics: {}\nwind: {gust: {amplitude_m_s: 1, duration_s: 0}}"), "field 'wind.gust.duration_s'");
  EXPECT_HAS(error_of("aerodynamics: {}\nwind: {constant_m_s: [1, 0, 0], dryden: {seed: 1}}"),
             "give one of sigma_m_s");
  EXPECT_HAS(error_of("aerodynamics: {}\nwind: {dryden: {sigma_m_s: [1, 1, 1]}}"),
             "field 'wind.dryden.airspeed_m_s': is required when wind.constant_m_s is zero");
  EXPECT_HAS(error_of("aerodynamics: {}\nwind: {constant_m_s: [1, 0, 0], dryden: {sigma_m_s: [1, 1, 1], altitude_m: 2}}"),
             "field 'wind.dryden.altitude_m': 2 m is outside MIL-F-8785C's low-altitude model");
  EXPECT_HAS(error_of("aerodynamics: {}\nwind: {constant_m_s: [1, 0, 0], dryden: {sigma_m_s: [1, -1, 1]}}"),
             "field 'wind.dryden.sigma_m_s': must be >= 0");
  EXPECT_HAS(error_of("aerodynamics: {}\nwind: {constant_m_s: [1, 0, 0], dryden: {sigma_m_s: [1, 1, 1], length_scale_m: [1, 0, 1]}}"),
             "field 'wind.dryden.length_scale_m': must be > 0");
  EXPECT_HAS(error_of("aerodynamics: {}\nwind: {constant: [1, 0, 0]}"), "did you mean 'constant_m_s'?");
  EXPECT_HAS(error_of("model: planar\naerodynamics: {}"), "field 'aerodynamics': is read only with 'model: multirotor'");
}

}  // namespace
}  // namespace rotorlab
