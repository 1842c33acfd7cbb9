#include "core/yaml/yaml_fields.h"

#include <gtest/gtest.h>

#include "core/input_error.h"

namespace rotorlab {
namespace {

TEST(ClosestName, PrefersKeysStartingWithWhatWasTyped) {
  EXPECT_EQ(closest_name("fov", {"mode", "fov_deg", "position_m"}), "fov_deg");
}

TEST(ClosestName, FallsBackToEditDistance) {
  EXPECT_EQ(closest_name("mass_gk", {"mass_kg", "inertia_kg_m2"}), "mass_kg");
}

TEST(YamlSection, UnknownKeyNamesLineFieldAndClosestKey) {
  const YamlSection root(YAML::Load("airframe:\n  mass_kgg: 1.0\n"), "scene.yaml", "");
  try {
    root.child("airframe").check_keys({"mass_kg", "preset"});
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find("scene.yaml:2: field 'airframe.mass_kgg'"), std::string::npos) << message;
    EXPECT_NE(message.find("did you mean 'mass_kg'"), std::string::npos) << message;
  }
}

TEST(YamlSection, WrongTypeSaysWhatIsExpected) {
  const YamlSection root(YAML::Load("mass_kg: heavy\n"), "s.yaml", "airframe");
  EXPECT_THROW(root.number("mass_kg"), InputError);
  EXPECT_DOUBLE_EQ(root.number("absent", 2.5), 2.5);
}

}  // namespace
}  // namespace rotorlab
