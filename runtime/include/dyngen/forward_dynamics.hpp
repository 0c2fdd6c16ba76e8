// Forward dynamics (issue #6): the joint accelerations that torques tau produce,
//   qdd = D(q)^-1 (tau - b(q, qd)),   b = h + G + friction = tau(q, qd, 0),
// with D(q) of Lagrange-Euler (II-4, rotor inertias on its diagonal) and the bias b from the
// improved Newton-Euler at qdd = 0 (Walker & Orin 1982, method 1). D is symmetric positive
// definite, so D = L diag(d) L^T (the square-root-free Cholesky) and two triangular solves
// give qdd; plain loops on the joint-space capacity, no heap. The generator runs the same
// template on its symbolic scalar for <robot>_forward_dynamics. Also the arm's mechanical energy, for simulation checks.
#pragma once
#include "dyngen/improved_newton_euler.hpp"
#include "dyngen/lagrange_euler.hpp"

namespace dyngen {

/// x with D x = b, D symmetric positive definite, by D = L diag(d) L^T (L unit lower
/// triangular): no square root, one reciprocal per joint, so that the generated solve is plain
/// products and sums. W(i, j) = L(i, j) d_j.
template <class S> JointVector<S> ldlt_solve(const JointMatrix<S>& D, const JointVector<S>& b) {
  const int n = static_cast<int>(D.rows());
  JointMatrix<S> L = JointMatrix<S>::Identity(n, n), W = JointMatrix<S>::Zero(n, n);
  JointVector<S> inv_d(n);
  for (int j = 0; j < n; ++j) {
    S d = D(j, j);
    for (int k = 0; k < j; ++k) d -= L(j, k) * W(j, k);
    inv_d[j] = S(1) / d;
    for (int i = j + 1; i < n; ++i) {
      S w = D(i, j);
      for (int k = 0; k < j; ++k) w -= L(i, k) * W(j, k);
      W(i, j) = w;
      L(i, j) = w * inv_d[j];
    }
  }
  JointVector<S> y(n), x(n);
  for (int i = 0; i < n; ++i) {  // L y = b
    S s = b[i];
    for (int k = 0; k < i; ++k) s -= L(i, k) * y[k];
    y[i] = s;
  }
  for (int i = n - 1; i >= 0; --i) {  // diag(d) L^T x = y
    S s = y[i] * inv_d[i];
    for (int k = i + 1; k < n; ++k) s -= L(k, i) * x[k];
    x[i] = s;
  }
  return x;
}

/// qdd = D(q)^-1 (tau - tau(q, qd, 0)).
template <class S>
JointVector<S> forward_dynamics(const Model<S>& arm, const JointVector<S>& q, const JointVector<S>& qd,
                                const JointVector<S>& tau) {
  const JointVector<S> bias = improved_newton_euler(arm, q, qd, JointVector<S>(JointVector<S>::Zero(arm.n)));
  return ldlt_solve(inertia_matrix(arm, q), JointVector<S>(tau - bias));
}

/// K + P: K = qd^T D(q) qd / 2 (II-2, rotors included), P = -sum_j g^T {0}A_j (m_j r-bar_j, m_j)  (II-3).
template <class S> S mechanical_energy(const Model<S>& arm, const JointVector<S>& q, const JointVector<S>& qd) {
  const LagrangeEulerKinematics<S> K(arm, q);
  S energy = S(0.5) * qd.dot(inertia_matrix(arm, K) * qd);
  const Vec4<S> g = homogeneous_direction(arm.gravity);
  for (int j = 1; j <= arm.n; ++j) energy -= g.dot(K.chain[0][j] * arm.link(j).homogeneous_first_moment());
  return energy;
}

}  // namespace dyngen
