// check_yaml_bounds: nodes counted as a full walk visits them (every alias expanded), depth as nesting.
// The counts below are worked by hand from the documents' text.
#include "core/yaml/yaml_bounds.h"

#include <gtest/gtest.h>

#include <cctype>
#include <string>

#include "core/input_error.h"

namespace rotorlab {
namespace {

std::string error_of(const std::string& yaml, long max_nodes, int max_depth) {
  try {
    check_yaml_bounds(YAML::Load(yaml), "s.yaml", max_nodes, max_depth);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

// root map 1, key a 1, [1, 2] 3, key b 1, *x the same 3 again: 9 nodes.
const char* const kAliased = "a: &x [1, 2]\nb: *x\n";

TEST(YamlBounds, AnAliasCountsAsACopyOfWhatItsAnchorHolds) {
  EXPECT_EQ(error_of(kAliased, 9, 64), "");
  const std::string e = error_of(kAliased, 8, 64);
  EXPECT_NE(e.find("s.yaml:"), std::string::npos) << e;
  EXPECT_NE(e.find("more than 8 nodes"), std::string::npos) << e;
  EXPECT_NE(e.find("aliases"), std::string::npos) << e;
}

TEST(YamlBounds, BillionLaughsIsRefusedAtTheLimitNamingItsLine) {
  // Level k is a list of ten aliases to level k-1: level 9 stands for 10^9 scalars, 1.1e9 nodes in all.
  std::string yaml = "l0: &l0 [lol, lol, lol, lol, lol, lol, lol, lol, lol, lol]\n";
  for (int k = 1; k <= 9; ++k) {
    const std::string p = "*l" + std::to_string(k - 1);
    yaml += "l" + std::to_string(k) + ": &l" + std::to_string(k) + " [" + p;
    for (int i = 1; i < 10; ++i) yaml += ", " + p;
    yaml += "]\n";
  }
  const std::string e = error_of(yaml, 1'000'000, 64);
  EXPECT_NE(e.find("more than 1000000 nodes"), std::string::npos) << e;
  ASSERT_GT(e.size(), 8u) << e;
  EXPECT_EQ(e.substr(0, 7), "s.yaml:");  // FILE:LINE of the node where the count ran out
  EXPECT_TRUE(std::isdigit(static_cast<unsigned char>(e[7]))) << e;
}

TEST(YamlBounds, DepthCountsEveryNestedNodeAndTheScalarInside) {
  EXPECT_EQ(error_of("[[[1]]]", 100, 4), "");  // sequence, sequence, sequence, scalar
  const std::string e = error_of("[[[1]]]", 100, 3);
  EXPECT_NE(e.find("nests more than 3 levels"), std::string::npos) << e;
  EXPECT_NE(e.find("s.yaml:1:"), std::string::npos) << e;
}

TEST(YamlBounds, NestedMapsCountKeysAndValues) {
  // root 1 + key a 1 + map 1 + key b 1 + 5 = 5 nodes, depth 3 (root, map under a, the scalar 5).
  EXPECT_EQ(error_of("a: {b: 5}\n", 5, 3), "");
  EXPECT_NE(error_of("a: {b: 5}\n", 4, 3), "");
  EXPECT_NE(error_of("a: {b: 5}\n", 5, 2), "");
}

}  // namespace
}  // namespace rotorlab
