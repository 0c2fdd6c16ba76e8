// Lagrange-Euler in the 4x4 form of Uicker (1965) and Kahn (1969): seed paper section II and
// algorithm VI-1, as in Fu, Gonzalez & Lee (1987) ch. 3. The terms keep their physical meaning:
//   tau = D(q) qdd + h(q, qd) + G(q) + b qd (+ Coulomb friction, issue #6)           (II-4)
// D is the inertia matrix, h the Coriolis and centrifugal vector, G the gravity loading.
// The cost is O(n^4); that is what the recursive formulations of sections III-V remove.
#pragma once
#include <array>

#include "dyngen/robot.hpp"

namespace dyngen {

/// Q_i M: the derivative operator of section II-1 applied to M from the left, written out
/// (revolute Q has rows (0 -1 0 0), (1 0 0 0); prismatic Q has a single 1 at (3, 4)).
template <class S> Mat4<S> apply_Q(JointType joint, const Mat4<S>& M) {
  Mat4<S> R = Mat4<S>::Zero();
  if (joint == JointType::revolute) {
    R.row(0) = -M.row(1);
    R.row(1) = M.row(0);
  } else {
    R.row(2) = M.row(3);
  }
  return R;
}

/// The kinematic quantities of section II-1 at one configuration.
template <class S> struct LagrangeEulerKinematics {
  int n = 0;
  std::array<JointType, kMaxDof + 1> joint{};
  // chain[a][b] = {a}A_b for 0 <= a <= b <= n ({0}A_b is the pose of link b).
  std::array<std::array<Mat4<S>, kMaxDof + 1>, kMaxDof + 1> chain;
  std::array<std::array<Mat4<S>, kMaxDof + 1>, kMaxDof + 1> U;  // U[i][j] = U_ij, j <= i

  LagrangeEulerKinematics(const Model<S>& arm, const JointVector<S>& q) : n(arm.n) {
    for (int a = 0; a <= n; ++a) {
      chain[a][a] = Mat4<S>::Identity();
      for (int b = a + 1; b <= n; ++b)
        chain[a][b] = chain[a][b - 1] * arm.link(b).transform(q[b - 1], sin_cos(q[b - 1]));
    }
    for (int j = 1; j <= n; ++j) joint[j] = arm.link(j).joint;
    for (int i = 1; i <= n; ++i)
      for (int j = 1; j <= i; ++j) U[i][j] = chain[0][j - 1] * apply_Q(joint[j], chain[j - 1][i]);  // II-1
  }

  /// U_ijk = dU_ij/dq_k (II-1); zero unless j, k <= i.
  Mat4<S> U3(int i, int j, int k) const {
    if (j > i || k > i) return Mat4<S>::Zero();
    const int lo = j <= k ? j : k, hi = j <= k ? k : j;  // U_ijk = U_ikj
    const Mat4<S> inner = chain[lo - 1][hi - 1] * apply_Q(joint[hi], chain[hi - 1][i]);
    return chain[0][lo - 1] * apply_Q(joint[lo], inner);
  }
};

namespace detail {
template <class S> S trace_of_product_with_transpose(const Mat4<S>& A, const Mat4<S>& B) {
  return A.cwiseProduct(B).sum();  // Tr(A B^T)
}
}  // namespace detail

/// D_ik = sum_{j >= max(i,k)} Tr(U_jk J_j U_ji^T)                                  (II-4)
/// plus each joint's reflected rotor inertia on the diagonal (armature), as a motor adds it.
template <class S> JointMatrix<S> inertia_matrix(const Model<S>& arm, const LagrangeEulerKinematics<S>& K) {
  const int n = arm.n;
  JointMatrix<S> D(n, n);
  for (int i = 1; i <= n; ++i)
    for (int k = 1; k <= i; ++k) {
      S sum = S(0);
      for (int j = i; j <= n; ++j)
        sum += detail::trace_of_product_with_transpose<S>(K.U[j][k] * arm.link(j).pseudo_inertia(), K.U[j][i]);
      if (i == k) sum += arm.link(i).armature;
      D(i - 1, k - 1) = sum;
      D(k - 1, i - 1) = sum;  // D is symmetric: Tr(X) = Tr(X^T) and J_j is symmetric
    }
  return D;
}

/// h_i = sum_{k,m} h_ikm qd_k qd_m,  h_ikm = sum_{j >= max(i,k,m)} Tr(U_jkm J_j U_ji^T)   (II-4)
template <class S>
JointVector<S> coriolis_centrifugal(const Model<S>& arm, const LagrangeEulerKinematics<S>& K, const JointVector<S>& qd) {
  const int n = arm.n;
  JointVector<S> h(n);
  for (int i = 1; i <= n; ++i) {
    S sum = S(0);
    for (int k = 1; k <= n; ++k)
      for (int m = 1; m <= n; ++m) {
        S h_ikm = S(0);
        for (int j = std::max(i, std::max(k, m)); j <= n; ++j)
          h_ikm += detail::trace_of_product_with_transpose<S>(K.U3(j, k, m) * arm.link(j).pseudo_inertia(), K.U[j][i]);
        sum += h_ikm * qd[k - 1] * qd[m - 1];
      }
    h[i - 1] = sum;
  }
  return h;
}

/// G_i = -sum_{j >= i} m_j g^T U_ji r-bar_j, from P = -sum m_j g^T {0}A_j r-bar_j      (II-3)
template <class S> JointVector<S> gravity_loading(const Model<S>& arm, const LagrangeEulerKinematics<S>& K) {
  const int n = arm.n;
  const Vec4<S> g = homogeneous_direction(arm.gravity);
  JointVector<S> G(n);
  for (int i = 1; i <= n; ++i) {
    S sum = S(0);
    for (int j = i; j <= n; ++j) sum -= g.dot(K.U[j][i] * arm.link(j).homogeneous_first_moment());
    G[i - 1] = sum;
  }
  return G;
}

/// D(q), h(q, qd), G(q), each on its own.
template <class S> JointMatrix<S> inertia_matrix(const Model<S>& arm, const JointVector<S>& q) {
  return inertia_matrix(arm, LagrangeEulerKinematics<S>(arm, q));
}
template <class S>
JointVector<S> coriolis_centrifugal(const Model<S>& arm, const JointVector<S>& q, const JointVector<S>& qd) {
  return coriolis_centrifugal(arm, LagrangeEulerKinematics<S>(arm, q), qd);
}
template <class S> JointVector<S> gravity_loading(const Model<S>& arm, const JointVector<S>& q) {
  return gravity_loading(arm, LagrangeEulerKinematics<S>(arm, q));
}

/// tau = D qdd + h + G + b qd + Coulomb friction                                 (II-4, friction added)
template <class S>
JointVector<S> lagrange_euler(const Model<S>& arm, const JointVector<S>& q, const JointVector<S>& qd,
                              const JointVector<S>& qdd) {
  const LagrangeEulerKinematics<S> K(arm, q);
  JointVector<S> tau = inertia_matrix(arm, K) * qdd + coriolis_centrifugal(arm, K, qd) + gravity_loading(arm, K);
  for (int i = 1; i <= arm.n; ++i) tau[i - 1] += arm.link(i).friction(qd[i - 1]);
  return tau;
}

// Compiled once for double, in the runtime library (runtime/src/formulations.cpp).
extern template JointVector<double> lagrange_euler<double>(const Model<double>&, const JointVector<double>&,
                                                           const JointVector<double>&, const JointVector<double>&);

}  // namespace dyngen
