#include "core/named_tree.h"

#include <gtest/gtest.h>

#include <algorithm>

namespace rotorlab {
namespace {

size_t position_of(const std::vector<size_t>& order, size_t node) {
  return static_cast<size_t>(std::find(order.begin(), order.end(), node) - order.begin());
}

TEST(TreeOrder, ParentsComeBeforeTheirChildrenWhateverTheListOrder) {
  // brush -> boom -> mount -> (root); tip -> brush; lamp -> (root)
  const std::vector<std::string> names = {"brush", "tip", "boom", "lamp", "mount"};
  const std::vector<std::string> parents = {"boom", "brush", "mount", "", ""};
  std::vector<size_t> order;
  ASSERT_FALSE(order_tree(names, parents, order));
  ASSERT_EQ(order.size(), names.size());
  for (size_t i = 0; i < names.size(); ++i) {
    if (parents[i].empty()) continue;
    const size_t parent = static_cast<size_t>(std::find(names.begin(), names.end(), parents[i]) - names.begin());
    EXPECT_LT(position_of(order, parent), position_of(order, i)) << names[i];
  }
}

TEST(TreeOrder, EachFaultIsNamedAtTheNodeThatHasIt) {
  std::vector<size_t> order;
  TreeProblem p = order_tree({"a", "b", "a"}, {"", "", ""}, order);
  EXPECT_EQ(p.kind, TreeProblem::Kind::kDuplicateName);
  EXPECT_EQ(p.index, 2u);
  EXPECT_EQ(p.other, 0u);
  p = order_tree({"a", "b"}, {"", "c"}, order);
  EXPECT_EQ(p.kind, TreeProblem::Kind::kUnknownParent);
  EXPECT_EQ(p.index, 1u);
  p = order_tree({"r", "a", "b", "c"}, {"", "c", "a", "b"}, order);  // a -> c -> b -> a
  EXPECT_EQ(p.kind, TreeProblem::Kind::kLoop);
  EXPECT_EQ(p.index, 1u);
  p = order_tree({"self"}, {"self"}, order);
  EXPECT_EQ(p.kind, TreeProblem::Kind::kLoop);
  EXPECT_FALSE(order_tree({"", ""}, {"", ""}, order)) << "unnamed nodes cannot clash";
}

}  // namespace
}  // namespace rotorlab
