// A scalar that counts the arithmetic a formulation performs while computing the same value as
// double: the exact operation counts of the interpreted algorithms, the seed paper's measure of
// cost, and what `dyngen ops` prints beside the counts of the generated code.
//
// What is counted is what OpCount's operators see when a formulation template is instantiated on
// it: every *, +, -, / and unary - that the template and Eigen execute, including those with an
// operand that happens to be 0 or 1 (z0 * qd, S(0) + first term, a rotation times the identity at
// the free tip). Nothing is special-cased, so the counts are those of the interpreted code as
// written, not of an ideal implementation; the generator's folding and CSE is what removes the
// trivial ones. What Eigen does on this scalar, found by reading Eigen 3.4 and checked in
// tests/test_op_counts.cpp:
//   - reductions (sum, dot, trace, cwiseProduct().sum()) start from the first term: k terms cost
//     k - 1 additions (Redux.h: res = coeff(0); res = func(res, coeff(i)));
//   - fixed-size products are coefficient-based: (3x3)(3x1) is 9 mul + 6 add, (4x4)(4x4) 64 mul
//     + 48 add (ProductEvaluators.h: lhs.row(i).cwiseProduct(rhs.col(j)).sum());
//   - a joint-space matrix times a joint-space vector (dynamic size, capacity kMaxDof) is a GEMV
//     (ProductEvaluators.h: evalTo = setZero + scaleAndAddTo(dst, lhs, rhs, alpha = 1); then
//     GeneralProduct.h): alpha is combined with the operands' scalar factors (alpha * 1 * 1), each
//     row accumulates from 0 (0 + a*b) and is added to the zeroed result times alpha, so
//     (n x n)(n x 1), n >= 2, is n^2 + n + 2 mul and n^2 + n add, not n^2 and n^2 - n;
//   - an operand read several times (by a product, a cross product) is either evaluated once into
//     a temporary or recomputed at each read, as NumTraits' costs decide; OpCount has double's
//     costs, so that it takes double's decisions (v.cross(z0 * qd) recomputes z0 * qd at each read).
// Comparisons are not arithmetic and are not counted. The formulations compare the joint
// velocity's sign for Coulomb friction, which selects a constant, so the counts do not depend on
// the state; they depend on the joint types and on which joints have Coulomb friction at all
// (one addition each), since Link::friction skips a joint whose Coulomb values are both 0.
#pragma once
#include <Eigen/Core>
#include <cmath>
#include <limits>

#include "dyngen/formulations.hpp"
#include "dyngen/math.hpp"
#include "dyngen/robot.hpp"

namespace dyngen {

/// Operations counted: subtractions are additions; negation is counted on its own.
struct OpTally {
  long mul = 0, add = 0, div = 0, neg = 0, sin = 0, cos = 0;

  OpTally& operator+=(const OpTally& o) {
    mul += o.mul;
    add += o.add;
    div += o.div;
    neg += o.neg;
    sin += o.sin;
    cos += o.cos;
    return *this;
  }
  friend OpTally operator+(OpTally a, const OpTally& b) { return a += b; }
  friend bool operator==(const OpTally&, const OpTally&) = default;
};

namespace detail {
/// This thread's running tally; OpCountScope reads and resets it.
inline thread_local OpTally op_tally{};
}  // namespace detail

/// A double that counts the operations done on it (in this thread's tally).
class OpCount {
 public:
  OpCount() = default;
  OpCount(double v) : v_(v) {}  // NOLINT: implicit, as Eigen and the formulations write S(0), S(2)
  double value() const { return v_; }
  explicit operator double() const { return v_; }  // for .cast<double>()

  friend OpCount operator+(const OpCount& a, const OpCount& b) {
    ++detail::op_tally.add;
    return OpCount(a.v_ + b.v_);
  }
  friend OpCount operator-(const OpCount& a, const OpCount& b) {
    ++detail::op_tally.add;
    return OpCount(a.v_ - b.v_);
  }
  friend OpCount operator*(const OpCount& a, const OpCount& b) {
    ++detail::op_tally.mul;
    return OpCount(a.v_ * b.v_);
  }
  friend OpCount operator/(const OpCount& a, const OpCount& b) {
    ++detail::op_tally.div;
    return OpCount(a.v_ / b.v_);
  }
  friend OpCount operator-(const OpCount& a) {
    ++detail::op_tally.neg;
    return OpCount(-a.v_);
  }
  friend OpCount operator+(const OpCount& a) { return a; }
  OpCount& operator+=(const OpCount& o) { return *this = *this + o; }
  OpCount& operator-=(const OpCount& o) { return *this = *this - o; }
  OpCount& operator*=(const OpCount& o) { return *this = *this * o; }
  OpCount& operator/=(const OpCount& o) { return *this = *this / o; }

  friend bool operator==(const OpCount& a, const OpCount& b) { return a.v_ == b.v_; }
  friend bool operator!=(const OpCount& a, const OpCount& b) { return a.v_ != b.v_; }
  friend bool operator<(const OpCount& a, const OpCount& b) { return a.v_ < b.v_; }
  friend bool operator<=(const OpCount& a, const OpCount& b) { return a.v_ <= b.v_; }
  friend bool operator>(const OpCount& a, const OpCount& b) { return a.v_ > b.v_; }
  friend bool operator>=(const OpCount& a, const OpCount& b) { return a.v_ >= b.v_; }

 private:
  double v_ = 0.0;
};

}  // namespace dyngen

namespace Eigen {
/// Costs as double's (1, 1, 1): Eigen uses them to decide whether a nested expression is
/// evaluated into a temporary once or recomputed at each access, and that decision changes how
/// many operations are performed (with the symbolic scalar's costs, 1, 3, 3, improved N-E would
/// count 3 mul and 3 add per joint fewer). Equal costs make OpCount take double's decisions.
template <> struct NumTraits<dyngen::OpCount> : GenericNumTraits<dyngen::OpCount> {
  using Real = dyngen::OpCount;
  using NonInteger = dyngen::OpCount;
  using Literal = dyngen::OpCount;
  using Nested = dyngen::OpCount;
  enum {
    IsComplex = 0,
    IsInteger = 0,
    IsSigned = 1,
    RequireInitialization = 1,
    ReadCost = 1,
    AddCost = 1,
    MulCost = 1
  };
  static dyngen::OpCount epsilon() { return std::numeric_limits<double>::epsilon(); }
  static dyngen::OpCount dummy_precision() { return 1e-12; }
  static dyngen::OpCount highest() { return std::numeric_limits<double>::max(); }
  static dyngen::OpCount lowest() { return std::numeric_limits<double>::lowest(); }
  static int digits10() { return std::numeric_limits<double>::digits10; }
};
}  // namespace Eigen

namespace dyngen {

inline OpCount sin(const OpCount& x) {
  ++detail::op_tally.sin;
  return OpCount(std::sin(x.value()));
}
inline OpCount cos(const OpCount& x) {
  ++detail::op_tally.cos;
  return OpCount(std::cos(x.value()));
}

/// One sin and one cos per call. (double's sin_cos is a single sincos call, which computes both
/// at about the price of one; the tally counts them apart, one sin and one cos.) The
/// formulations call sin_cos for prismatic joints too, and throw the result away.
template <> inline SinCos<OpCount> sin_cos(const OpCount& q) {
  ++detail::op_tally.sin;
  ++detail::op_tally.cos;
  double s = 0.0, c = 0.0;
  ::sincos(q.value(), &s, &c);
  return {OpCount(s), OpCount(c)};
}

/// While it lives, this thread's tally counts from zero; tally() reads it. On destruction the
/// counts are added back to the enclosing scope's, so that nested scopes still count in the outer.
class OpCountScope {
 public:
  OpCountScope() : outer_(detail::op_tally) { detail::op_tally = OpTally{}; }
  ~OpCountScope() { detail::op_tally = outer_ + detail::op_tally; }
  OpCountScope(const OpCountScope&) = delete;
  OpCountScope& operator=(const OpCountScope&) = delete;
  OpTally tally() const { return detail::op_tally; }

 private:
  OpTally outer_;
};

/// The operations f() performs on OpCount in this thread.
template <class F> OpTally count_ops(F&& f) {
  OpCountScope scope;
  static_cast<F&&>(f)();
  return scope.tally();
}

/// The operations one torque evaluation of formulation f performs on arm `robot` (1..kMaxDof
/// joints), as interpreted: the model is built outside the count, since build_model's arithmetic
/// happens once per arm, not once per torque. The state is arbitrary; the counts depend on the
/// joint types only.
inline OpTally interpreted_ops(Formulation f, const RobotDescription& robot) {
  const Model<OpCount> arm = build_model<OpCount>(robot);
  const int n = arm.n;
  JointVector<OpCount> q(n), qd(n), qdd(n);
  for (int i = 0; i < n; ++i) {  // in double, not counted: no zeros, no right angles
    q[i] = 0.3 + 0.17 * i;
    qd[i] = 0.7 - 0.23 * i;
    qdd[i] = -1.1 + 0.31 * i;
  }
  return count_ops([&] { inverse_dynamics(f, arm, q, qd, qdd); });
}

}  // namespace dyngen
