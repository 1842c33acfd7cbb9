#pragma once
// One check for every named tree (render parts today, arm links next): names unique, each parent a name
// of the tree ("" = attached to the root body), no loops; and the order that puts every parent before its
// children. Callers turn a problem into their own message (a YAML field with its line, or a plain one).
#include <cstddef>
#include <string>
#include <vector>

namespace rotorlab {

struct TreeProblem {
  enum class Kind { kNone, kDuplicateName, kUnknownParent, kLoop };
  Kind kind = Kind::kNone;
  size_t index = 0;  // the node at fault: the second of two equal names, the child of an unknown parent,
                     // or the first node (in list order) whose parent chain comes back to itself
  size_t other = 0;  // kDuplicateName: the first node with that name
  explicit operator bool() const { return kind != Kind::kNone; }
};

// Unnamed nodes ("") may repeat: they cannot be anybody's parent.
// Fills `order` (parents first) when the tree is sound; otherwise returns the first problem found, checking
// names, then parents, then loops.
TreeProblem order_tree(const std::vector<std::string>& names, const std::vector<std::string>& parents,
                       std::vector<size_t>& order);

}  // namespace rotorlab
