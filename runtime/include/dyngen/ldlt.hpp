// D = L diag(d) L^T for a symmetric positive-definite joint-space matrix (the square-root-free
// Cholesky; Golub & Van Loan, Matrix Computations, 4th ed., algorithm 4.1.2): no square root and
// one reciprocal per joint, so that generated code is plain products and sums. The forward
// dynamics, D^-1 and their derivatives all solve with it; the generator checks with it whether
// an arm's D(q) is singular. Plain loops on the joint-space capacity, no heap.
#pragma once
#include <cmath>

#include "dyngen/math.hpp"

namespace dyngen {

template <class S> struct Ldlt {
  JointMatrix<S> L;      // unit lower triangular
  JointVector<S> d;      // the pivots, joint 1 first
  JointVector<S> inv_d;  // 1 / d
};

template <class S> Ldlt<S> ldlt(const JointMatrix<S>& D) {
  const int n = static_cast<int>(D.rows());
  Ldlt<S> F{JointMatrix<S>::Identity(n, n), JointVector<S>(n), JointVector<S>(n)};
  JointMatrix<S> W = JointMatrix<S>::Zero(n, n);  // W(i, j) = L(i, j) d_j
  for (int j = 0; j < n; ++j) {
    S d = D(j, j);
    for (int k = 0; k < j; ++k) d -= F.L(j, k) * W(j, k);
    F.d[j] = d;
    F.inv_d[j] = S(1) / d;
    for (int i = j + 1; i < n; ++i) {
      S w = D(i, j);
      for (int k = 0; k < j; ++k) w -= F.L(i, k) * W(j, k);
      W(i, j) = w;
      F.L(i, j) = w * F.inv_d[j];
    }
  }
  return F;
}

/// x with D x = b.
template <class S> JointVector<S> ldlt_solve(const Ldlt<S>& F, const JointVector<S>& b) {
  const int n = static_cast<int>(b.size());
  JointVector<S> y(n), x(n);
  for (int i = 0; i < n; ++i) {  // L y = b
    S s = b[i];
    for (int k = 0; k < i; ++k) s -= F.L(i, k) * y[k];
    y[i] = s;
  }
  for (int i = n - 1; i >= 0; --i) {  // diag(d) L^T x = y
    S s = y[i] * F.inv_d[i];
    for (int k = i + 1; k < n; ++k) s -= F.L(k, i) * x[k];
    x[i] = s;
  }
  return x;
}

/// D^-1 = L^-T diag(1/d) L^-1, symmetric: the lower triangle is computed, the upper copied.
template <class S> JointMatrix<S> ldlt_inverse(const Ldlt<S>& F) {
  const int n = static_cast<int>(F.d.size());
  JointMatrix<S> Linv = JointMatrix<S>::Identity(n, n);  // unit lower triangular L^-1
  for (int j = 0; j < n; ++j)
    for (int i = j + 1; i < n; ++i) {
      S s = -F.L(i, j);
      for (int k = j + 1; k < i; ++k) s -= F.L(i, k) * Linv(k, j);
      Linv(i, j) = s;
    }
  JointMatrix<S> X(n, n);  // X(i, j) = sum_k Linv(k, i) Linv(k, j) / d_k, k >= max(i, j)
  for (int i = 0; i < n; ++i)
    for (int j = 0; j <= i; ++j) {
      S s = Linv(i, j) * F.inv_d[i];  // Linv(i, i) = 1
      for (int k = i + 1; k < n; ++k) s += Linv(k, i) * Linv(k, j) * F.inv_d[k];
      X(i, j) = X(j, i) = s;
    }
  return X;
}

/// The 1-based index of the first pivot d_j that is not above relative * D_jj and finite, or 0:
/// what the generated functions that factorize D return (relative 1e-12 in double, 1e-6 in float).
inline int first_bad_pivot(const Ldlt<double>& F, const JointVector<double>& diagonal, double relative = 1e-12) {
  for (int j = 0; j < F.d.size(); ++j)
    if (!(F.d[j] > relative * diagonal[j]) || !std::isfinite(F.d[j])) return j + 1;
  return 0;
}

}  // namespace dyngen
