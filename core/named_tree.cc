#include "core/named_tree.h"

#include <map>

namespace rotorlab {

TreeProblem order_tree(const std::vector<std::string>& names, const std::vector<std::string>& parents,
                       std::vector<size_t>& order) {
  TreeProblem problem;
  std::map<std::string, size_t> by_name;
  for (size_t i = 0; i < names.size(); ++i) {
    if (names[i].empty()) continue;  // an unnamed node can be nobody's parent, so it cannot clash
    const auto [it, inserted] = by_name.emplace(names[i], i);
    if (!inserted) return {TreeProblem::Kind::kDuplicateName, i, it->second};
  }
  for (size_t i = 0; i < names.size(); ++i) {
    if (!parents[i].empty() && by_name.count(parents[i]) == 0) return {TreeProblem::Kind::kUnknownParent, i, 0};
  }
  order.clear();
  std::vector<int> state(names.size(), 0);  // 0 new, 1 on the current chain, 2 placed
  // Up each node's parent chain, then place the chain root first, so parents land in `order` first.
  for (size_t start = 0; start < names.size(); ++start) {
    std::vector<size_t> chain;
    for (size_t i = start; state[i] == 0;) {
      state[i] = 1;
      chain.push_back(i);
      if (parents[i].empty()) break;
      i = by_name.at(parents[i]);
      if (state[i] == 1) return {TreeProblem::Kind::kLoop, start, 0};
    }
    for (auto c = chain.rbegin(); c != chain.rend(); ++c) {
      state[*c] = 2;
      order.push_back(*c);
    }
  }
  return problem;
}

}  // namespace rotorlab
