// D(q)^-1: the composite-rigid-body D (composite_rigid_body.hpp), factorized as L diag(d) L^T and
// inverted, L^-T diag(1/d) L^-1 (ldlt.hpp): O(n^3), which for the arms of this library
// (n <= 10) costs less than the composite-rigid-body D it starts from.
#pragma once
#include "dyngen/composite_rigid_body.hpp"
#include "dyngen/ldlt.hpp"

namespace dyngen {

template <class S> JointMatrix<S> inverse_inertia_matrix(const Model<S>& arm, const JointVector<S>& q) {
  return ldlt_inverse(ldlt(composite_rigid_body_inertia(arm, q)));
}

}  // namespace dyngen
