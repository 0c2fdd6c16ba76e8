// __float128 as a formulation scalar (GCC's libquadmath): a reference evaluation whose
// rounding errors (about 1e-34) vanish when the result is rounded once to double, so that
// every formulation gives the same double torques, bit for bit.
#pragma once
#include <quadmath.h>

#include <Eigen/Core>
#include <limits>

namespace Eigen {
template <> struct NumTraits<__float128> : GenericNumTraits<__float128> {
  using Real = __float128;
  using NonInteger = __float128;
  using Literal = __float128;
  using Nested = __float128;
  enum { IsComplex = 0, IsInteger = 0, IsSigned = 1, RequireInitialization = 0, ReadCost = 1, AddCost = 2, MulCost = 4 };
  static __float128 epsilon() { return __float128(0x1p-112); }
  static __float128 dummy_precision() { return __float128(1e-30); }
  static __float128 highest() { return __float128(std::numeric_limits<double>::max()); }  // ample for our use
  static __float128 lowest() { return -highest(); }
  static int digits10() { return 33; }
};
}  // namespace Eigen

#include "dyngen/math.hpp"

namespace dyngen {
template <> inline SinCos<__float128> sin_cos(const __float128& q) {
  SinCos<__float128> r;
  sincosq(q, &r.s, &r.c);
  return r;
}
}  // namespace dyngen
