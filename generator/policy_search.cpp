#include "policy_search.hpp"

#include <chrono>

namespace dyngen::gen {

namespace {

// The recording policies tried, {keep_ops, angle_sums}: name everything, or keep small products
// unnamed; with or without angle sums, which pay only where a sum is used often.
constexpr std::pair<int, bool> kCandidates[] = {{0, false}, {2, false}, {0, true}, {2, true}};

bool better(const OpCount& a, const OpCount& b) {
  return a.arithmetic() != b.arithmetic() ? a.arithmetic() < b.arithmetic() : a.mul < b.mul;
}

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace

PolicySearch search_policies(const Unit& unit, const SymbolTable& table, const SimplifyOptions& options) {
  PolicySearch out;
  std::vector<FunctionSpec>& specs = out.specs;
  std::vector<std::vector<OpCount>>& best = out.best;
  for (std::size_t algorithm = 0; algorithm < unit.algorithms.size(); ++algorithm)
    for (const auto& [keep, angle_sums] : kCandidates) {
      if (unit.only_algorithm >= 0 && static_cast<int>(algorithm) != unit.only_algorithm) continue;
      if (angle_sums && (table.angle_sums.empty() || !options.trig)) continue;
      SimplifyOptions o = options;
      o.keep_ops = keep;
      o.angle_sums = angle_sums;
      auto t0 = std::chrono::steady_clock::now();
      std::vector<FunctionSpec> candidate = unit.record(table, o, static_cast<int>(algorithm));
      out.seconds_expand += seconds_since(t0);
      t0 = std::chrono::steady_clock::now();
      for (FunctionSpec& s : candidate) simplify(s.program, table, o);
      out.seconds_simplify += seconds_since(t0);
      if (best.empty()) best.assign(candidate.size(), std::vector<OpCount>(unit.algorithms.size()));
      for (std::size_t k = 0; k < candidate.size(); ++k) {
        const OpCount c = function_ops(candidate[k], table);
        if (best[k][algorithm].arithmetic() == 0 || better(c, best[k][algorithm])) best[k][algorithm] = c;
      }
      if (specs.empty()) {
        specs = std::move(candidate);
        continue;
      }
      for (std::size_t k = 0; k < specs.size(); ++k)
        if (better(function_ops(candidate[k], table), function_ops(specs[k], table))) specs[k] = std::move(candidate[k]);
    }
  return out;
}

}  // namespace dyngen::gen
