// Dual numbers a + b eps, eps^2 = 0: forward-mode differentiation of a formulation template
// (Griewank & Walther, Evaluating Derivatives, 2008, ch. 3). Dual<S> runs any template of this
// library on S-valued pairs, so the derivative of a recursion is the recursion itself, run on a
// tangent: with S = double it is the interpreted derivative, with the generator's symbolic scalar
// the generated one, where every tangent that is exactly 0 (link i's quantities with respect to a
// later joint) folds away and the primal values are shared by name between the runs.
#pragma once
#include <Eigen/Core>

#include "dyngen/robot.hpp"

namespace dyngen {

template <class S> struct Dual {
  S v = S(0);  // value
  S d = S(0);  // tangent
  Dual() = default;
  Dual(int x) : v(S(x)) {}      // NOLINT: Eigen and the formulations write Scalar(0), S(2)
  Dual(double x) : v(S(x)) {}   // NOLINT
  Dual(const S& value, const S& tangent) : v(value), d(tangent) {}

  Dual& operator+=(const Dual& o) { return *this = *this + o; }
  Dual& operator-=(const Dual& o) { return *this = *this - o; }
  Dual& operator*=(const Dual& o) { return *this = *this * o; }
  Dual& operator/=(const Dual& o) { return *this = *this / o; }
  friend Dual operator+(const Dual& a, const Dual& b) { return {a.v + b.v, a.d + b.d}; }
  friend Dual operator-(const Dual& a, const Dual& b) { return {a.v - b.v, a.d - b.d}; }
  friend Dual operator-(const Dual& a) { return {-a.v, -a.d}; }
  friend Dual operator+(const Dual& a) { return a; }
  friend Dual operator*(const Dual& a, const Dual& b) { return {a.v * b.v, a.v * b.d + a.d * b.v}; }
  friend Dual operator/(const Dual& a, const Dual& b) {
    const S inv = S(1) / b.v;
    const S value = a.v * inv;
    return {value, (a.d - value * b.d) * inv};
  }
  // Structural comparison, as Eigen asks for it; the formulations compare values only through
  // CoulombFriction, specialised below.
  friend bool operator==(const Dual& a, const Dual& b) { return a.v == b.v && a.d == b.d; }
  friend bool operator!=(const Dual& a, const Dual& b) { return !(a == b); }
};

template <class S> Dual<S> sin(const Dual<S>& x) {
  using std::cos;
  using std::sin;
  return {sin(x.v), cos(x.v) * x.d};
}
template <class S> Dual<S> cos(const Dual<S>& x) {
  using std::cos;
  using std::sin;
  return {cos(x.v), -(sin(x.v) * x.d)};
}
template <class S> SinCos<Dual<S>> sin_cos(const Dual<S>& x) {
  const SinCos<S> p = sin_cos(x.v);
  return {{p.s, p.c * x.d}, {p.c, -(p.s * x.d)}};
}

template <class S> struct ScalarTraits<Dual<S>> {
  static Dual<S> constant(double v) { return {ScalarTraits<S>::constant(v), S(0)}; }
};
/// Coulomb friction is constant away from qd = 0: its derivative there is 0.
template <class S> struct CoulombFriction<Dual<S>> {
  static Dual<S> of(const Dual<S>& qd, const Dual<S>& positive, const Dual<S>& negative) {
    return {CoulombFriction<S>::of(qd.v, positive.v, negative.v), S(0)};
  }
};
template <class S> struct LinkMarker<Dual<S>> {
  static void mark(int link, const char* pass) { LinkMarker<S>::mark(link, pass); }
};

/// The value x with tangent 0, for every scalar of a vector or a model.
template <class S> JointVector<Dual<S>> constant_tangent(const JointVector<S>& x) {
  JointVector<Dual<S>> y(x.size());
  for (int i = 0; i < x.size(); ++i) y[i] = {x[i], S(0)};
  return y;
}
/// x with tangent e_j: the direction of the derivative with respect to x_j.
template <class S> JointVector<Dual<S>> seeded(const JointVector<S>& x, int j) {
  JointVector<Dual<S>> y = constant_tangent(x);
  y[j].d = S(1);
  return y;
}
template <class S> JointVector<S> tangent(const JointVector<Dual<S>>& x) {
  JointVector<S> t(x.size());
  for (int i = 0; i < x.size(); ++i) t[i] = x[i].d;
  return t;
}
template <class S> JointVector<S> value(const JointVector<Dual<S>>& x) {
  JointVector<S> t(x.size());
  for (int i = 0; i < x.size(); ++i) t[i] = x[i].v;
  return t;
}

/// The same arm with every parameter a constant of tangent 0.
template <class S> Model<Dual<S>> constant_tangent(const Model<S>& arm) {
  auto lift = [](const auto& m) {
    using M = std::decay_t<decltype(m)>;
    Eigen::Matrix<Dual<S>, M::RowsAtCompileTime, M::ColsAtCompileTime> r;
    for (int i = 0; i < m.rows(); ++i)
      for (int j = 0; j < m.cols(); ++j) r(i, j) = {m(i, j), S(0)};
    return r;
  };
  Model<Dual<S>> out;
  out.name = arm.name;
  out.n = arm.n;
  out.gravity = lift(arm.gravity);
  for (int i = 0; i < arm.n; ++i) {
    const Link<S>& L = arm.links[static_cast<std::size_t>(i)];
    Link<Dual<S>>& D = out.links[static_cast<std::size_t>(i)];
    D.joint = L.joint;
    D.R_C = lift(L.R_C);
    D.p_C = lift(L.p_C);
    D.mass = {L.mass, S(0)};
    D.first_moment = lift(L.first_moment);
    D.I_o = lift(L.I_o);
    D.viscous = {L.viscous, S(0)};
    D.armature = {L.armature, S(0)};
    D.coulomb_positive = {L.coulomb_positive, S(0)};
    D.coulomb_negative = {L.coulomb_negative, S(0)};
  }
  return out;
}

}  // namespace dyngen

namespace Eigen {
template <class S> struct NumTraits<dyngen::Dual<S>> : GenericNumTraits<dyngen::Dual<S>> {
  using Real = dyngen::Dual<S>;
  using NonInteger = dyngen::Dual<S>;
  using Literal = dyngen::Dual<S>;
  using Nested = dyngen::Dual<S>;
  enum {
    IsComplex = 0,
    IsInteger = 0,
    IsSigned = 1,
    RequireInitialization = NumTraits<S>::RequireInitialization,
    ReadCost = 2 * NumTraits<S>::ReadCost,
    AddCost = 2 * NumTraits<S>::AddCost,
    MulCost = 3 * NumTraits<S>::MulCost
  };
  static inline int digits10() { return NumTraits<S>::digits10(); }
};
}  // namespace Eigen
