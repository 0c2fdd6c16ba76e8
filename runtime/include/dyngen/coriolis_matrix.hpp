// The Coriolis matrix C(q, qd), with C qd = h(q, qd) and dD/dt - 2C skew-symmetric (issue #6).
//
// From the Christoffel symbols of D(q):
//   C_ik = sum_m c_ikm qd_m,  c_ikm = 1/2 (dD_ik/dq_m + dD_im/dq_k - dD_km/dq_i).
// With the paper's L-E quantities (section II-4) these need no differentiation: since
// D_ik = sum_j Tr(U_jk J_j U_ji^T), dD_ik/dq_m = h_ikm + h_kim, and h_ikm = h_imk (U_jkm =
// U_jmk), the symbols reduce to c_ikm = h_ikm. So C_ik = sum_m h_ikm qd_m, the paper's h_i
// before its sum over k: the matrix whose product with qd is h, and the one with the
// skew-symmetry that passivity-based controllers need, (dD/dt - 2C)_ik = sum_m (h_kim - h_ikm) qd_m.
#pragma once
#include "dyngen/lagrange_euler.hpp"

namespace dyngen {

/// C_ik = sum_m h_ikm qd_m,  h_ikm = sum_{j >= max(i,k,m)} Tr(U_jkm J_j U_ji^T)           (II-4)
template <class S>
JointMatrix<S> coriolis_matrix(const Model<S>& arm, const LagrangeEulerKinematics<S>& K, const JointVector<S>& qd) {
  const int n = arm.n;
  JointMatrix<S> C(n, n);
  for (int i = 1; i <= n; ++i)
    for (int k = 1; k <= n; ++k) {
      S sum = S(0);
      for (int m = 1; m <= n; ++m) {
        S h_ikm = S(0);
        for (int j = std::max(i, std::max(k, m)); j <= n; ++j)
          h_ikm += detail::trace_of_product_with_transpose<S>(K.U3(j, k, m) * arm.link(j).pseudo_inertia(), K.U[j][i]);
        sum += h_ikm * qd[m - 1];
      }
      C(i - 1, k - 1) = sum;
    }
  return C;
}

template <class S>
JointMatrix<S> coriolis_matrix(const Model<S>& arm, const JointVector<S>& q, const JointVector<S>& qd) {
  return coriolis_matrix(arm, LagrangeEulerKinematics<S>(arm, q), qd);
}

// Compiled once for double, in the runtime library (runtime/src/family.cpp).
extern template JointMatrix<double> coriolis_matrix<double>(const Model<double>&, const JointVector<double>&,
                                                            const JointVector<double>&);

}  // namespace dyngen
