// Operation counts of expressions exactly as the emitter prints them (see emit.cpp): a sum of
// k terms costs k-1 additions (subtractions included), a product of k factors k-1
// multiplications plus one for a numeric coefficient other than +-1, x^n costs n-1
// multiplications; signs are free. Terms of a sum that share a coefficient are printed as
// c * (a + b - ...), so the coefficient multiplies once per group.
#pragma once
#include <ginac/ginac.h>

#include <string>
#include <utility>
#include <vector>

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

/// A product as the emitter writes it: a coefficient, then factors base^k (k a non-zero
/// integer). GiNaC pulls a sum's numeric content out into the coefficient, c * (a x + b y) * z;
/// the content goes back into the sum when that saves the multiplication by c.
struct Product {
  GiNaC::numeric coefficient{1};
  std::vector<std::pair<GiNaC::ex, long>> factors;
};
Product product_form(const GiNaC::ex& e, bool factor = true);

/// The key under which a term of a sum is grouped with others of the same coefficient:
/// the shortest text of |c|, or empty if the term has none to share (c = +-1, or a number).
std::string coefficient_key(const GiNaC::ex& term, bool factor = true);

}  // namespace dyngen::gen
