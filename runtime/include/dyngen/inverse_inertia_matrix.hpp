// D(q)^-1: the composite-rigid-body D (composite_rigid_body.hpp), factorized as L diag(d) L^T and
// inverted, L^-T diag(1/d) L^-1 (ldlt.hpp): O(n^3). Generated for the PUMA-600 the
// factorization and inversion cost 155 multiplications beside D's 116. No pivot status: at a
// singular D the entries are inf or NaN (the forward dynamics, which returns one, tells).
#pragma once
#include "dyngen/composite_rigid_body.hpp"
#include "dyngen/ldlt.hpp"

namespace dyngen {

template <class S> JointMatrix<S> inverse_inertia_matrix(const Model<S>& arm, const JointVector<S>& q) {
  return ldlt_inverse(ldlt(composite_rigid_body_inertia(arm, q)));
}

// Compiled once for double, in the runtime library (runtime/src/family.cpp).
extern template JointMatrix<double> inverse_inertia_matrix<double>(const Model<double>&,
                                                                   const JointVector<double>&);

}  // namespace dyngen
