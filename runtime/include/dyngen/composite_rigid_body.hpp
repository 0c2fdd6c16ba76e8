// The joint-space inertia matrix D(q) by the composite-rigid-body algorithm: Walker & Orin
// (1982), method 3, in the link frames of the improved Newton-Euler (seed paper section V), as
// Featherstone's CRBA (Rigid Body Dynamics Algorithms, 2008, table 6.2) does it with spatial
// algebra. O(n^2), against the O(n^4) of Lagrange-Euler's D (II-4), which lagrange_euler.hpp
// keeps as the paper's.
//
// Composite body i is links i..n held rigid. Its ten parameters (mass, first moment, inertia)
// are taken about origin i-1, the point joint i's axis z_{i-1} passes through, and expressed in
// frame i-1, where that axis is z0. A unit acceleration of joint i then needs the force
// (f, n) on it; column i of D is what each joint j <= i sees of that force: the moment about
// its own axis (revolute) or the force along it (prismatic), the force carried down the chain
// as the backward pass of the Newton-Euler carries f and n (V.9, V.10).
#pragma once
#include <array>

#include "dyngen/robot.hpp"

namespace dyngen {

namespace detail {
/// R I R^T for a symmetric I, computed on its six distinct entries only.
template <class S> Mat3<S> rotate_symmetric(const Mat3<S>& R, const Mat3<S>& I) {
  const Mat3<S> RI = R * I;
  Mat3<S> out;
  for (int a = 0; a < 3; ++a)
    for (int b = a; b < 3; ++b) out(a, b) = out(b, a) = RI.row(a).dot(R.row(b));
  return out;
}
}  // namespace detail

/// D(q), with each joint's rotor inertia (armature) on the diagonal.
template <class S> JointMatrix<S> composite_rigid_body_inertia(const Model<S>& arm, const JointVector<S>& q) {
  using detail::rotate_symmetric;
  const int n = arm.n;
  const Vec3<S> z0(S(0), S(0), S(1));
  std::array<Mat3<S>, kMaxDof + 1> R;       // R[i] = {i-1}R_i
  std::array<Vec3<S>, kMaxDof + 1> p_star;  // p*_i, origin i-1 to origin i in frame i
  for (int i = 1; i <= n; ++i) {
    const Link<S>& L = arm.link(i);
    R[i] = L.rotation(sin_cos(q[i - 1]));
    p_star[i] = L.p_star(q[i - 1]);
  }
  JointMatrix<S> D(n, n);
  S m_child = S(0);  // composite body i+1 about origin i, in frame i
  Vec3<S> h_child = Vec3<S>::Zero();
  Mat3<S> I_child = Mat3<S>::Zero();
  for (int i = n; i >= 1; --i) {
    begin_link<S>(i, "composite body, column of D");
    const Link<S>& L = arm.link(i);
    // Composite body i about origin i, in frame i: link i plus composite body i+1.
    const S m = L.mass + m_child;
    const Vec3<S> h = L.first_moment + h_child;
    const Mat3<S> I = L.I_o + I_child;
    // Moved to origin i-1 (at -p*_i): h' = h + m p*, I' = I - [p*][h'] - [h][p*] (parallel axes).
    const Vec3<S> h_shift = h + m * p_star[i];
    const Mat3<S> I_shift = I - skew(p_star[i]) * skew(h_shift) - skew(h) * skew(p_star[i]);
    // Into frame i-1: what link i-1 carries of it.
    m_child = m;
    h_child = R[i] * h_shift;
    I_child = rotate_symmetric(R[i], I_shift);
    // The force on composite body i for qdd_i = 1, about origin i-1 in frame i-1: about the
    // axis z0 (revolute), or along it (prismatic).
    Vec3<S> f, n_;
    if (L.revolute()) {
      f = z0.cross(h_child);
      n_ = I_child.col(2);
    } else {
      f = m * z0;
      n_ = h_child.cross(z0);
    }
    D(i - 1, i - 1) = (L.revolute() ? n_(2) : f(2)) + L.armature;
    for (int j = i - 1; j >= 1; --j) {  // down to joint j's axis: about origin j-1, in frame j-1
      n_ = R[j] * (n_ + p_star[j].cross(f));  // (V.10)
      f = R[j] * f;                          // (V.9)
      D(j - 1, i - 1) = D(i - 1, j - 1) = arm.link(j).revolute() ? n_(2) : f(2);
    }
  }
  return D;
}

// Compiled once for double, in the runtime library (runtime/src/family.cpp).
extern template JointMatrix<double> composite_rigid_body_inertia<double>(const Model<double>&,
                                                                         const JointVector<double>&);

}  // namespace dyngen
