// Operation counts of expressions exactly as the emitter prints them (see emit.cpp): a sum of
// k terms costs k-1 additions (subtractions included), a product of k factors k-1
// multiplications plus one for a numeric coefficient other than +-1, x^n costs n-1
// multiplications; signs are free.
#pragma once
#include <ginac/ginac.h>

#include <string>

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

OpCount count_ops(const GiNaC::ex& e);

}  // namespace dyngen::gen
