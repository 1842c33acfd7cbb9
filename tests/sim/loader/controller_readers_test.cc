// The controller readers (sim/loader/*_reader.cc): a section's keys into the controller's config, and
// bad keys named with file:line and the closest valid key.
#include "sim/loader/controller_readers.h"

#include <gtest/gtest.h>

#include <string>

#include "core/input_error.h"
#include "core/yaml/yaml_fields.h"
#include "tests/support/test_scenes.h"

namespace rotorlab {
namespace {

TEST(CascadePidReader, YamlGainsOverrideDefaultsPerAxis) {
  const YamlSection c = test::yaml_section(
      "{type: cascade_pid, position: {kp: [2, 2, 3]}, max_tilt_deg: 20, rate: {derivative_filter_s: 0.01}}",
      "controller");
  const CascadePidConfig cfg = parse_cascade_pid_config(c);
  EXPECT_EQ(cfg.position.kp, Eigen::Vector3d(2, 2, 3));
  EXPECT_EQ(cfg.velocity.kp, default_cascade_pid_config().velocity.kp);
  EXPECT_NEAR(cfg.max_tilt_rad, 20.0 * M_PI / 180.0, 1e-12);
  EXPECT_EQ(cfg.rate.derivative_filter_s, 0.01);
}

TEST(CascadePidReader, BadKeysNameFileLineAndClosestKey) {
  const YamlSection c = test::yaml_section("type: cascade_pid\nposition:\n  kp: [1, 1, 1]\n  kdd: [0, 0, 0]\n",
                                           "controller");
  try {
    parse_cascade_pid_config(c);
    FAIL();
  } catch (const InputError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("test.yaml:4"), std::string::npos) << m;
    EXPECT_NE(m.find("controller.position.kdd"), std::string::npos) << m;
    EXPECT_NE(m.find("did you mean 'kd'"), std::string::npos) << m;
  }
  EXPECT_THROW(parse_cascade_pid_config(test::yaml_section("{max_tilt: 20}", "controller")), InputError);
  EXPECT_THROW(parse_cascade_pid_config(test::yaml_section("{position: {kp: [1, 2]}}", "controller")), InputError);
  EXPECT_THROW(parse_cascade_pid_config(test::yaml_section("{rate: {kp: [1, -2, 3]}}", "controller")), InputError);
}

TEST(GeometricReader, BadGainsNameTheField) {
  try {
    parse_geometric_config(test::yaml_section("{type: geometric, k_R: [1, 0, 1]}", "controller"));
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("controller.k_R"), std::string::npos) << e.what();
  }
  EXPECT_THROW(parse_geometric_config(test::yaml_section("{type: geometric, kx: [1, 1, 1]}", "controller")), InputError);
}

}  // namespace
}  // namespace rotorlab
