// Operation counts of expressions exactly as the emitter prints them (see emit.cpp): a sum of
// k terms costs k-1 additions (subtractions included), a product of k factors k-1
// multiplications plus one for a numeric coefficient other than +-1, x^n costs n-1
// multiplications; signs are free. Terms of a sum that share a coefficient are printed as
// c * (a + b - ...), so the coefficient multiplies once per group. Counted on the normal form
// (normal_form.hpp), where numeric contents are where the printer puts them.
#pragma once
#include <ginac/ginac.h>

#include <string>
#include <utility>
#include <vector>

#include "normal_form.hpp"

namespace dyngen::gen {

struct OpCount {
  long mul = 0, add = 0, div = 0, sin = 0, cos = 0;
  long arithmetic() const { return mul + add + div; }
  OpCount& operator+=(const OpCount& o) {
    mul += o.mul;
    add += o.add;
    div += o.div;
    sin += o.sin;
    cos += o.cos;
    return *this;
  }
  std::string str() const;  // "198 mul, 161 add, 0 div, 6 sin, 6 cos"
};

/// With factor off, terms are not grouped by coefficient.
OpCount count_ops(const GiNaC::ex& e, bool factor = true);

/// Operation counts of an expression in normal form (normal_form.hpp), as the emitter prints it.
OpCount count_ops(const Node& n, bool factor = true);

/// The key under which a term of a sum is grouped with others of the same coefficient:
/// the shortest text of |c|, or empty if the term has none to share (c = +-1, or a number).
std::string coefficient_key(const Node& term, bool factor = true);

}  // namespace dyngen::gen
