// The partial derivatives of the inverse dynamics, d tau / dq and d tau / dqd, and from them the
// Coriolis matrix, by forward-mode differentiation of the improved Newton-Euler (seed paper
// section V) on dual numbers (dual.hpp): the recursion run once per joint on a tangent, e_j in q
// or in qd. Analytical RNEA derivatives (Carpentier & Mansard, RSS 2018) reorganise the same
// chain rule by hand; here, on the generator's scalar, the tangent runs share their primal values
// by name and every tangent that is structurally zero (link i with respect to a later joint)
// folds away.
//
// Friction: viscous b_i on the diagonal of d tau / dqd, Coulomb friction 0 (its derivative away
// from qd = 0).
#pragma once
#include "dyngen/bias_forces.hpp"
#include "dyngen/dual.hpp"
#include "dyngen/improved_newton_euler.hpp"

namespace dyngen {

template <class S> struct InverseDynamicsDerivatives {
  JointMatrix<S> dtau_dq, dtau_dqd;  // (i, j) = d tau_i / d q_j, d tau_i / d qd_j
};

template <class S>
InverseDynamicsDerivatives<S> inverse_dynamics_derivatives(const Model<S>& arm, const JointVector<S>& q,
                                                           const JointVector<S>& qd, const JointVector<S>& qdd) {
  const int n = arm.n;
  const Model<Dual<S>> arm_d = constant_tangent(arm);
  InverseDynamicsDerivatives<S> out{JointMatrix<S>(n, n), JointMatrix<S>(n, n)};
  for (int j = 0; j < n; ++j)
    out.dtau_dq.col(j) = tangent(improved_newton_euler(arm_d, seeded(q, j), constant_tangent(qd), constant_tangent(qdd)));
  for (int j = 0; j < n; ++j)
    out.dtau_dqd.col(j) = tangent(improved_newton_euler(arm_d, constant_tangent(q), seeded(qd, j), constant_tangent(qdd)));
  return out;
}

/// C(q, qd) with C qd = h and C + C^T = dD/dt: the Christoffel form. h is quadratic in qd,
/// h_i = sum_{k,m} c_ikm qd_k qd_m with c_ikm = c_imk the Christoffel symbols of D, so
/// d h_i / d qd_k = 2 sum_m c_ikm qd_m = 2 C_ik: C is half the Jacobian of h in qd.
template <class S>
JointMatrix<S> coriolis_matrix_newton_euler(const Model<S>& arm, const JointVector<S>& q, const JointVector<S>& qd) {
  const int n = arm.n;
  // The arm at half its inertial parameters, whose h is half the arm's (h is linear in them):
  // the tangent of its h along e_k is then C's column k, with the 1/2 in the arm's constants.
  Model<S> half = rigid_bodies(arm);
  half.gravity = Vec3<S>::Zero();
  for (Link<S>& L : half.links) {
    L.mass = S(0.5) * L.mass;
    L.first_moment = S(0.5) * L.first_moment;
    L.I_o = S(0.5) * L.I_o;
  }
  const Model<Dual<S>> arm_d = constant_tangent(half);
  const JointVector<Dual<S>> zero = JointVector<Dual<S>>::Zero(n);
  JointMatrix<S> C(n, n);
  for (int k = 0; k < n; ++k)
    C.col(k) = tangent(improved_newton_euler(arm_d, constant_tangent(q), seeded(qd, k), zero));
  return C;
}

// Compiled once for double, in the runtime library (runtime/src/family.cpp).
extern template InverseDynamicsDerivatives<double> inverse_dynamics_derivatives<double>(const Model<double>&,
                                                                                        const JointVector<double>&,
                                                                                        const JointVector<double>&,
                                                                                        const JointVector<double>&);
extern template JointMatrix<double> coriolis_matrix_newton_euler<double>(const Model<double>&,
                                                                         const JointVector<double>&,
                                                                         const JointVector<double>&);

}  // namespace dyngen
