// Forward dynamics (issue #6): the joint accelerations that torques tau produce,
//   qdd = D(q)^-1 (tau - b(q, qd)),   b = h + G + friction = tau(q, qd, 0),
// with D(q) of Lagrange-Euler (II-4, rotor inertias on its diagonal) and the bias b from the
// improved Newton-Euler at qdd = 0 (Walker & Orin 1982, method 1). D is symmetric positive
// definite, so D = L L^T (Cholesky) and two triangular solves give qdd; plain loops on the
// joint-space capacity, no heap. Also the arm's mechanical energy, for simulation checks.
#pragma once
#include <cmath>

#include "dyngen/improved_newton_euler.hpp"
#include "dyngen/lagrange_euler.hpp"

namespace dyngen {

/// x with D x = b, D symmetric positive definite, by D = L L^T.
template <class S> JointVector<S> cholesky_solve(const JointMatrix<S>& D, const JointVector<S>& b) {
  using std::sqrt;
  const int n = static_cast<int>(D.rows());
  JointMatrix<S> L = JointMatrix<S>::Zero(n, n);
  for (int j = 0; j < n; ++j) {
    S d = D(j, j);
    for (int k = 0; k < j; ++k) d -= L(j, k) * L(j, k);
    L(j, j) = sqrt(d);
    for (int i = j + 1; i < n; ++i) {
      S s = D(i, j);
      for (int k = 0; k < j; ++k) s -= L(i, k) * L(j, k);
      L(i, j) = s / L(j, j);
    }
  }
  JointVector<S> y(n), x(n);
  for (int i = 0; i < n; ++i) {  // L y = b
    S s = b[i];
    for (int k = 0; k < i; ++k) s -= L(i, k) * y[k];
    y[i] = s / L(i, i);
  }
  for (int i = n - 1; i >= 0; --i) {  // L^T x = y
    S s = y[i];
    for (int k = i + 1; k < n; ++k) s -= L(k, i) * x[k];
    x[i] = s / L(i, i);
  }
  return x;
}

/// qdd = D(q)^-1 (tau - tau(q, qd, 0)).
template <class S>
JointVector<S> forward_dynamics(const Model<S>& arm, const JointVector<S>& q, const JointVector<S>& qd,
                                const JointVector<S>& tau) {
  const JointVector<S> bias = improved_newton_euler(arm, q, qd, JointVector<S>(JointVector<S>::Zero(arm.n)));
  return cholesky_solve(inertia_matrix(arm, q), JointVector<S>(tau - bias));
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
