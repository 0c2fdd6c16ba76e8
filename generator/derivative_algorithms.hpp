// The two ways the generator computes the inverse-dynamics derivatives (issue #11): forward mode
// on the tape (inverse_dynamics_derivatives.hpp, dual numbers) and the analytical recursion in
// link frames (rnea_derivatives.hpp, after Carpentier & Mansard 2018). generate() records the
// derivatives unit, and the bias unit for its C = 1/2 dh/dqd, once with each and keeps, per
// function, the program with fewer operations, as it does for the forward dynamics' two
// algorithms; dyngen ops prints both counts. PUMA-600 (mul / add): d tau 943 / 687 by dual
// numbers, 920 / 663 analytically; d qdd 1672 / 1355 and 1649 / 1334; C 469 / 317 and 453 / 309.
#pragma once
#include <string>
#include <vector>

#include "dyngen/forward_dynamics_derivatives.hpp"
#include "dyngen/inverse_dynamics_derivatives.hpp"
#include "dyngen/rnea_derivatives.hpp"

namespace dyngen::gen {

/// Indexed by the `algorithm` of record_extra(Extra::derivatives).
inline const std::vector<std::string> kDerivativeAlgorithms = {
    "the improved Newton-Euler on dual numbers",
    "the analytical derivatives of the improved Newton-Euler in link frames (Carpentier & Mansard 2018)"};

template <class S>
InverseDynamicsDerivatives<S> inverse_dynamics_derivatives_by(int algorithm, const Model<S>& arm, const JointVector<S>& q,
                                                              const JointVector<S>& qd, const JointVector<S>& qdd) {
  return algorithm == 1 ? rnea_derivatives(arm, q, qd, qdd) : inverse_dynamics_derivatives(arm, q, qd, qdd);
}

template <class S>
ForwardDynamicsDerivatives<S> forward_dynamics_derivatives_by(int algorithm, const Model<S>& arm,
                                                              const JointVector<S>& q, const JointVector<S>& qd,
                                                              const JointVector<S>& tau) {
  return forward_dynamics_derivatives(arm, q, qd, tau, [algorithm](const auto&... x) {
    return inverse_dynamics_derivatives_by(algorithm, x...);
  });
}

/// C(q, qd) as half the Jacobian of h in qd, by the same two algorithms (the bias unit).
template <class S>
JointMatrix<S> coriolis_matrix_by(int algorithm, const Model<S>& arm, const JointVector<S>& q, const JointVector<S>& qd) {
  return algorithm == 1 ? coriolis_matrix_analytical(arm, q, qd) : coriolis_matrix_newton_euler(arm, q, qd);
}

}  // namespace dyngen::gen
