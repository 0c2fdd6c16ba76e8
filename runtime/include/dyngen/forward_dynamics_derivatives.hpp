// The partial derivatives of the forward dynamics qdd = FD(q, qd, tau). Differentiating
// tau = ID(q, qd, FD(q, qd, tau)) gives, with D = d ID / d qdd (Carpentier & Mansard, RSS 2018,
// section IV; the same identity as Pinocchio's computeABADerivatives):
//   d qdd / dq = -D^-1 d tau/dq,   d qdd / dqd = -D^-1 d tau/dqd,   d qdd / d tau = D^-1,
// the inverse-dynamics derivatives taken at qdd = FD(q, qd, tau).
#pragma once
#include "dyngen/forward_dynamics.hpp"
#include "dyngen/inverse_dynamics_derivatives.hpp"

namespace dyngen {

template <class S> struct ForwardDynamicsDerivatives {
  JointMatrix<S> dqdd_dq, dqdd_dqd, dqdd_dtau;
  JointVector<S> pivots;  // of the factorization of D
  JointVector<S> scales;  // D_jj, what pivot j is compared with
};

/// With id_derivatives(arm, q, qd, qdd) the inverse-dynamics derivatives: forward mode on dual
/// numbers (inverse_dynamics_derivatives.hpp, the overload below) or analytical
/// (rnea_derivatives.hpp); the generator records both and keeps the cheaper.
template <class S, class InverseDerivatives>
ForwardDynamicsDerivatives<S> forward_dynamics_derivatives(const Model<S>& arm, const JointVector<S>& q,
                                                           const JointVector<S>& qd, const JointVector<S>& tau,
                                                           const InverseDerivatives& id_derivatives) {
  const int n = arm.n;
  const JointVector<S> bias = improved_newton_euler(arm, q, qd, JointVector<S>(JointVector<S>::Zero(n)));
  const JointMatrix<S> D = composite_rigid_body_inertia(arm, q);
  const Ldlt<S> F = ldlt(D);
  const JointVector<S> qdd = ldlt_solve(F, JointVector<S>(tau - bias));
  const InverseDynamicsDerivatives<S> id = id_derivatives(arm, q, qd, qdd);
  ForwardDynamicsDerivatives<S> out{JointMatrix<S>(n, n), JointMatrix<S>(n, n), ldlt_inverse(F), F.d, D.diagonal()};
  // By D^-1, which is an output anyway: on the PUMA-600 this is cheaper than solving through the
  // factors column by column (1788 against 1807 generated multiplications, before the simplifier
  // passes of issue #11 that brought d qdd to 1649; not measured again since).
  const JointMatrix<S>& Dinv = out.dqdd_dtau;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      S a = S(0), b = S(0);
      for (int k = 0; k < n; ++k) {
        a -= Dinv(i, k) * id.dtau_dq(k, j);
        b -= Dinv(i, k) * id.dtau_dqd(k, j);
      }
      out.dqdd_dq(i, j) = a;
      out.dqdd_dqd(i, j) = b;
    }
  return out;
}

template <class S>
ForwardDynamicsDerivatives<S> forward_dynamics_derivatives(const Model<S>& arm, const JointVector<S>& q,
                                                           const JointVector<S>& qd, const JointVector<S>& tau) {
  return forward_dynamics_derivatives(arm, q, qd, tau, [](const auto&... x) { return inverse_dynamics_derivatives(x...); });
}

// Compiled once for double, in the runtime library (runtime/src/family.cpp).
extern template ForwardDynamicsDerivatives<double> forward_dynamics_derivatives<double>(const Model<double>&,
                                                                                        const JointVector<double>&,
                                                                                        const JointVector<double>&,
                                                                                        const JointVector<double>&);

}  // namespace dyngen
