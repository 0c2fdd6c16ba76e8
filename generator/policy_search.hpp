// The naming-policy search: each unit is recorded under every policy (and, where it has two, by
// every algorithm), and each function keeps the program with the fewest operations.
#pragma once
#include <vector>

#include "units.hpp"

namespace dyngen::gen {

struct PolicySearch {
  std::vector<FunctionSpec> specs;  // per function, the cheapest program found, simplified
  // best[k][a]: function k's fewest operations by algorithm a, for the op tables (all zero: not tried).
  std::vector<std::vector<OpCount>> best;
  double seconds_expand = 0, seconds_simplify = 0;
};

/// Records and simplifies the unit under each policy; ties keep the earlier policy.
PolicySearch search_policies(const Unit& unit, const SymbolTable& table, const SimplifyOptions& options);

}  // namespace dyngen::gen
