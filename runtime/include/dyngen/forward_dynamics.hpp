// Forward dynamics (issue #6, #11): the joint accelerations that torques tau produce,
//   qdd = D(q)^-1 (tau - b(q, qd)),   b = h + g + friction = tau(q, qd, 0),
// with D(q) by the composite-rigid-body algorithm (composite_rigid_body.hpp) and the bias b by
// the improved Newton-Euler at qdd = 0: Walker & Orin (1982), methods 3 and 1. D is symmetric
// positive definite, so D = L diag(d) L^T and two triangular solves give qdd (ldlt.hpp). The
// generator runs the same template on its symbolic scalar for <robot>_forward_dynamics, beside
// the articulated-body algorithm (articulated_body.hpp), and keeps the cheaper. Also the arm's
// mechanical energy, for simulation checks.
#pragma once
#include "dyngen/composite_rigid_body.hpp"
#include "dyngen/improved_newton_euler.hpp"
#include "dyngen/lagrange_euler.hpp"
#include "dyngen/ldlt.hpp"

namespace dyngen {

template <class S> struct ForwardDynamics {
  JointVector<S> qdd;
  JointVector<S> pivots;  // of the factorization of D: all positive unless D is singular
  JointVector<S> scales;  // D_jj, what pivot j is compared with
};

/// qdd = D(q)^-1 (tau - tau(q, qd, 0)), with the pivots of D's factorization.
template <class S>
ForwardDynamics<S> forward_dynamics_composite(const Model<S>& arm, const JointVector<S>& q, const JointVector<S>& qd,
                                              const JointVector<S>& tau) {
  const JointVector<S> bias = improved_newton_euler(arm, q, qd, JointVector<S>(JointVector<S>::Zero(arm.n)));
  const JointMatrix<S> D = composite_rigid_body_inertia(arm, q);
  const Ldlt<S> F = ldlt(D);
  return {ldlt_solve(F, JointVector<S>(tau - bias)), F.d, D.diagonal()};
}

template <class S>
JointVector<S> forward_dynamics(const Model<S>& arm, const JointVector<S>& q, const JointVector<S>& qd,
                                const JointVector<S>& tau) {
  return forward_dynamics_composite(arm, q, qd, tau).qdd;
}

/// K + P: K = qd^T D(q) qd / 2 (II-2, rotors included), P = -sum_j g^T {0}A_j (m_j r-bar_j, m_j)  (II-3).
template <class S> S mechanical_energy(const Model<S>& arm, const JointVector<S>& q, const JointVector<S>& qd) {
  const LagrangeEulerKinematics<S> K(arm, q);
  S energy = S(0.5) * qd.dot(inertia_matrix(arm, K) * qd);
  const Vec4<S> g = homogeneous_direction(arm.gravity);
  for (int j = 1; j <= arm.n; ++j) energy -= g.dot(K.chain[0][j] * arm.link(j).homogeneous_first_moment());
  return energy;
}

// Compiled once for double, in the runtime library (runtime/src/family.cpp).
extern template ForwardDynamics<double> forward_dynamics_composite<double>(const Model<double>&,
                                                                           const JointVector<double>&,
                                                                           const JointVector<double>&,
                                                                           const JointVector<double>&);
extern template JointVector<double> forward_dynamics<double>(const Model<double>&,
                                                             const JointVector<double>&,
                                                             const JointVector<double>&,
                                                             const JointVector<double>&);
extern template double mechanical_energy<double>(const Model<double>&, const JointVector<double>&,
                                                 const JointVector<double>&);

}  // namespace dyngen
