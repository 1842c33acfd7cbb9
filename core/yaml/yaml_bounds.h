#pragma once
// The size of a parsed YAML document as its readers see it, bounded before any of them walks it.
// yaml-cpp resolves an alias by sharing the anchored node, so loading "a: &a [x, x]; b: &b [*a, *a]; ..."
// is linear in the text while a walk over the tree (check_keys, the panels reader, a copy) is exponential:
// ten such lines are 2^10 copies. check_yaml_bounds counts the nodes a full walk would visit, every alias
// expanded, and stops at InputLimits::kMaxYamlNodes; it also bounds the nesting depth.
#include <yaml-cpp/yaml.h>

#include <string>

namespace rotorlab {

// Throws InputError "FILE:LINE: the document ..." naming the limit when `root` expands to more than
// `max_nodes` nodes or nests deeper than `max_depth`. Iterative (no recursion), O(min(size, max_nodes)).
void check_yaml_bounds(const YAML::Node& root, const std::string& file, long max_nodes, int max_depth);

}  // namespace rotorlab
