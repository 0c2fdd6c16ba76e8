// Recursive Lagrange-Euler with 4x4 matrices, Hollerbach (1980): seed paper sections III-1 and
// III-2 and algorithm VI-2. W_i = {0}A_i and its time derivatives run from base to tip; D_i and
// c_i gather the links beyond i from tip to base, so that
//   tau_i = Tr(dW_i/dq_i D_i) - g^T (dW_i/dq_i) c_i + b_i qd_i.
// The paper calls the base-to-tip pass "backward" and the tip-to-base pass "forward".
#pragma once
#include <array>

#include "dyngen/lagrange_euler.hpp"  // apply_Q

namespace dyngen {

template <class S>
JointVector<S> recursive_lagrange(const Model<S>& arm, const JointVector<S>& q, const JointVector<S>& qd,
                                  const JointVector<S>& qdd) {
  const int n = arm.n;
  std::array<Mat4<S>, kMaxDof + 2> A, dA, W, W_dot, W_ddot, D;  // A[i] = {i-1}A_i, dA[i] = dA_i/dq_i
  std::array<Vec4<S>, kMaxDof + 2> c;
  W[0] = Mat4<S>::Identity();
  W_dot[0] = W_ddot[0] = Mat4<S>::Zero();
  for (int i = 1; i <= n; ++i) {  // III-1: base to tip
    begin_link<S>(i, "base to tip, W, W-dot, W-ddot (III-1)");
    const Link<S>& L = arm.link(i);
    A[i] = L.transform(q[i - 1], sin_cos(q[i - 1]));
    dA[i] = apply_Q(L.joint, A[i]);                   // dA_i/dq_i = Q_i A_i
    const Mat4<S> ddA = apply_Q(L.joint, dA[i]);      // d2A_i/dq_i2 = Q_i Q_i A_i
    W[i] = W[i - 1] * A[i];                                                             // W_j = W_{j-1} A_j
    W_dot[i] = W_dot[i - 1] * A[i] + W[i - 1] * dA[i] * qd[i - 1];                      // W-dot_j
    W_ddot[i] = W_ddot[i - 1] * A[i] + S(2) * W_dot[i - 1] * dA[i] * qd[i - 1]
              + W[i - 1] * ddA * (qd[i - 1] * qd[i - 1]) + W[i - 1] * dA[i] * qdd[i - 1];  // W-ddot_j
  }
  const Vec4<S> g = homogeneous_direction(arm.gravity);
  JointVector<S> tau(n);
  for (int i = n; i >= 1; --i) {  // III-2: tip to base
    begin_link<S>(i, "tip to base, D_i, c_i, F_i (III-2)");
    const Link<S>& L = arm.link(i);
    D[i] = L.pseudo_inertia() * W_ddot[i].transpose();                   // D_i = J_i W-ddot_i^T + A_{i+1} D_{i+1}
    c[i] = L.homogeneous_first_moment();                                 // c_i = m_i r-bar_i + A_{i+1} c_{i+1}
    if (i < n) {
      D[i] += A[i + 1] * D[i + 1];
      c[i] += A[i + 1] * c[i + 1];
    }
    const Mat4<S> dW = W[i - 1] * dA[i];                                 // dW_i/dq_i
    tau[i - 1] = (dW * D[i]).trace() - g.dot(dW * c[i]) + L.friction(qd[i - 1])
               + L.armature * qdd[i - 1];  // F_i, III-2; friction and rotor inertia
  }
  return tau;
}

// Compiled once for double, in the runtime library (runtime/src/formulations.cpp).
extern template JointVector<double> recursive_lagrange<double>(const Model<double>&, const JointVector<double>&,
                                                               const JointVector<double>&, const JointVector<double>&);

}  // namespace dyngen
