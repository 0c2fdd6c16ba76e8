// Recursive Lagrange-Euler with 3x3 rotations and 3-vectors, Hollerbach (1980): seed paper
// section III-3. The 4x4 recursion of III-1/2 split into its blocks: W_i = {0}R_i with the
// position p_i of origin i, both in base coordinates, and their derivatives base to tip; then,
// tip to base, the 4x4 D_i = [[D_i, 0], [a_i^T, 0]] and c_i = (c_i, M_i) by their parts:
//   a_i = sum_{j>=i} (W-ddot_j n_j + m_j p-ddot_j)   (total inertial force beyond joint i)
//   D_i = J_i W-ddot_i^T + n_i p-ddot_i^T + {i}R_{i+1} D_{i+1} + {i}p_{i+1} a_{i+1}^T
//   c_i = n_i + {i}R_{i+1} c_{i+1} + {i}p_{i+1} M_{i+1},   M_i = sum_{j>=i} m_j
//   tau_i = Tr(dW_i/dq_i D_i) + a_i . dp_i/dq_i - g . (dW_i/dq_i c_i + dp_i/dq_i M_i) + b_i qd_i
// with n_i = m_i r-bar_i the first moment and J_i the 3x3 second moment of link i in frame i.
#pragma once
#include <array>

#include "dyngen/robot.hpp"

namespace dyngen {

/// Q M for the 3x3 rotation generator Q = [[0 -1 0], [1 0 0], [0 0 0]] (section III-3).
template <class S, int C> Eigen::Matrix<S, 3, C> apply_Q3(const Eigen::Matrix<S, 3, C>& M) {
  Eigen::Matrix<S, 3, C> R = Eigen::Matrix<S, 3, C>::Zero();
  R.row(0) = -M.row(1);
  R.row(1) = M.row(0);
  return R;
}

template <class S>
JointVector<S> recursive_lagrange_3x3(const Model<S>& arm, const JointVector<S>& q, const JointVector<S>& qd,
                                      const JointVector<S>& qdd) {
  const int n = arm.n;
  const Vec3<S> z0(S(0), S(0), S(1));
  std::array<Mat3<S>, kMaxDof + 2> R, W, W_dot, W_ddot, dW, D;  // R[i] = {i-1}R_i
  std::array<Vec3<S>, kMaxDof + 2> p, p_ddot, dp, a, c;       // p[i] = {i-1}p_i
  W[0] = Mat3<S>::Identity();
  W_dot[0] = W_ddot[0] = Mat3<S>::Zero();
  p_ddot[0] = Vec3<S>::Zero();
  for (int i = 1; i <= n; ++i) {  // base to tip
    begin_link<S>(i, "base to tip, W, p and derivatives (III-3)");
    const Link<S>& L = arm.link(i);
    const SinCos<S> sc = sin_cos(q[i - 1]);
    R[i] = L.rotation(sc);
    p[i] = L.translation(q[i - 1], sc);
    W[i] = W[i - 1] * R[i];
    const Vec3<S> p_ddot_carried = p_ddot[i - 1] + W_ddot[i - 1] * p[i];
    if (L.revolute()) {
      const Mat3<S> QR = apply_Q3<S, 3>(R[i]);  // d{i-1}R_i/dq_i
      const Vec3<S> Qp = apply_Q3<S, 1>(p[i]);  // d{i-1}p_i/dq_i
      const S qd2 = qd[i - 1] * qd[i - 1];
      W_dot[i] = W_dot[i - 1] * R[i] + W[i - 1] * QR * qd[i - 1];
      W_ddot[i] = W_ddot[i - 1] * R[i] + S(2) * W_dot[i - 1] * QR * qd[i - 1]
                + W[i - 1] * (apply_Q3<S, 3>(QR) * qd2 + QR * qdd[i - 1]);
      p_ddot[i] = p_ddot_carried + S(2) * W_dot[i - 1] * Qp * qd[i - 1]
                + W[i - 1] * (apply_Q3<S, 1>(Qp) * qd2 + Qp * qdd[i - 1]);
      dW[i] = W[i - 1] * QR;
      dp[i] = W[i - 1] * Qp;
    } else {
      W_dot[i] = W_dot[i - 1] * R[i];
      W_ddot[i] = W_ddot[i - 1] * R[i];
      p_ddot[i] = p_ddot_carried + S(2) * W_dot[i - 1] * z0 * qd[i - 1] + W[i - 1] * z0 * qdd[i - 1];
      dW[i] = Mat3<S>::Zero();
      dp[i] = W[i - 1] * z0;
    }
  }
  const Vec3<S>& g = arm.gravity;
  JointVector<S> tau(n);
  S M = S(0);
  for (int i = n; i >= 1; --i) {  // tip to base
    begin_link<S>(i, "tip to base, a_i, D_i, c_i, tau_i (III-3)");
    const Link<S>& L = arm.link(i);
    const Vec3<S>& n_i = L.first_moment;  // m_i r-bar_i
    const Mat3<S> J = L.pseudo_inertia().template topLeftCorner<3, 3>();
    a[i] = W_ddot[i] * n_i + L.mass * p_ddot[i];
    D[i] = J * W_ddot[i].transpose() + n_i * p_ddot[i].transpose();
    c[i] = n_i;
    if (i < n) {
      D[i] += R[i + 1] * D[i + 1] + p[i + 1] * a[i + 1].transpose();
      c[i] += R[i + 1] * c[i + 1] + p[i + 1] * M;
      a[i] += a[i + 1];
    }
    M += L.mass;
    tau[i - 1] = (dW[i] * D[i]).trace() + a[i].dot(dp[i]) - g.dot(dW[i] * c[i] + dp[i] * M)
               + L.friction(qd[i - 1]) + L.armature * qdd[i - 1];  // friction and rotor inertia
  }
  return tau;
}

// Compiled once for double, in the runtime library (runtime/src/formulations.cpp).
extern template JointVector<double> recursive_lagrange_3x3<double>(const Model<double>&, const JointVector<double>&,
                                                                   const JointVector<double>&, const JointVector<double>&);

}  // namespace dyngen
