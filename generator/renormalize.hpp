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

/// Takes a symbol that several terms of a sum multiply by out of them (a x + b x = (a + b) x,
/// the symbolic twin of the printer's numeric c a + c b = c (a + b)), greedily, most frequent
/// first, where the expression prints with fewer operations and no more of any kind. Returns
/// whether anything changed.
bool factor_common_symbols(Program& p);

/// Names a product of two symbols that several products in the program multiply by (c4 t42 in
/// c4 t42 t195 and c4 t42 t17), one pair at a time, most frequent first, where the program prints
/// with fewer operations and no more of any kind: the common-subexpression elimination of the
/// tape, for the products that settling kept unnamed or that inlining brought together.
bool share_products(Program& p);

}  // namespace dyngen::gen
