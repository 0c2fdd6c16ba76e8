// Re-normalisation after inlining: a temp written into its single user can make like terms
// meet (t - a b with t = a b + c), or s_k^2 + c_k^2 appear, that settling could not see when
// each was recorded. This pass expands each definition and output again, applies the
// trigonometric rules (reduce_trig), and keeps the result where it prints with fewer operations
// and no more of any kind.
#pragma once
#include "program.hpp"
#include "symbolic.hpp"

namespace dyngen::gen {

/// Returns whether anything changed. Angle sums are not introduced here (their temps may be
/// gone by now); the s^2 + c^2 rule is, with options.trig.
bool renormalize(Program& p, const SymbolTable& symbols, const SimplifyOptions& options);

}  // namespace dyngen::gen
