// Newton-Euler with every vector in base coordinates: seed paper section IV and algorithm VI-3,
// after Luh, Walker & Paul (1980) and Walker & Orin (1982). (2)-(5) are the paper's equation
// numbers; "IV-1"/"IV-2" tag its unnumbered equations by subsection. Eq. (5) is read as
// n_i = n_{i+1} + p*_i x f_{i+1} + (p*_i + s_i) x F_i + N_i (the OCR's "n_{i-1} n_{i+1}" is a misprint, ../shared/notes/seed-reading.md).
// The geometric vectors p*_i, s_i and the inertia J_i change with the arm's pose, since they
// are in base coordinates: that is the cost section V removes.
#pragma once
#include <array>

#include "dyngen/robot.hpp"

namespace dyngen {

/// tau = D(q) qdd + h(q, qd) + g(q) + friction(qd), in O(n), all vectors in frame 0.
template <class S>
JointVector<S> newton_euler(const Model<S>& arm, const JointVector<S>& q, const JointVector<S>& qd,
                            const JointVector<S>& qdd) {
  const int n = arm.n;
  std::array<Mat3<S>, kMaxDof + 1> R0;  // {0}R_i
  std::array<Vec3<S>, kMaxDof + 2> z, omega, omega_dot, v_dot, p_star, s, F, N, f, n_;
  R0[0] = Mat3<S>::Identity();
  z[0] = Vec3<S>(S(0), S(0), S(1));
  omega[0] = omega_dot[0] = Vec3<S>::Zero();
  v_dot[0] = -arm.gravity;  // VI-3 step 1
  for (int i = 1; i <= n; ++i) {  // forward, base to tip (VI-3 steps 4-8)
    begin_link<S>(i, "forward, IV-1 and (3)");
    const Link<S>& L = arm.link(i);
    R0[i] = R0[i - 1] * L.rotation(sin_cos(q[i - 1]));
    z[i] = R0[i].col(2);
    p_star[i] = R0[i] * L.p_star(q[i - 1]);
    // The link's ten parameters (robot.hpp) in base axes: s_i = m_i s-bar_i, J about origin i.
    s[i] = R0[i] * L.first_moment;
    const Mat3<S> J = R0[i] * L.I_o * R0[i].transpose();
    const Vec3<S> zq = z[i - 1] * qd[i - 1];
    if (L.revolute()) {
      omega[i] = omega[i - 1] + zq;                                                         // IV-1
      omega_dot[i] = omega_dot[i - 1] + z[i - 1] * qdd[i - 1] + omega[i - 1].cross(zq);      // IV-1
      v_dot[i] = omega_dot[i].cross(p_star[i]) + omega[i].cross(omega[i].cross(p_star[i]))
               + v_dot[i - 1];                                                              // (3)
    } else {
      omega[i] = omega[i - 1];                                                              // IV-1
      omega_dot[i] = omega_dot[i - 1];                                                      // IV-1
      v_dot[i] = z[i - 1] * qdd[i - 1] + omega_dot[i].cross(p_star[i]) + S(2) * omega[i].cross(zq)
               + omega[i].cross(omega[i].cross(p_star[i])) + v_dot[i - 1];                  // (3)
    }
    // IV-2 multiplied out: F_i = m_i v-bar-dot_i, and N_i the moment about origin i (N_i of the
    // paper plus s-bar_i x F_i), so that (5) needs one cross product.
    F[i] = omega_dot[i].cross(s[i]) + omega[i].cross(omega[i].cross(s[i])) + L.mass * v_dot[i];  // IV-2
    N[i] = J * omega_dot[i] + omega[i].cross(J * omega[i]) + s[i].cross(v_dot[i]);             // IV-2
  }
  JointVector<S> tau(n);
  f[n + 1] = n_[n + 1] = Vec3<S>::Zero();
  for (int i = n; i >= 1; --i) {  // backward, tip to base (VI-3 steps 9-10)
    begin_link<S>(i, "backward, (4) and (5)");
    const Link<S>& L = arm.link(i);
    f[i] = F[i] + f[i + 1];                                                                  // (4)
    n_[i] = n_[i + 1] + p_star[i].cross(f[i]) + N[i];  // (5), s-bar_i x F_i being in N_i
    tau[i - 1] = (L.revolute() ? n_[i].dot(z[i - 1]) : f[i].dot(z[i - 1])) + L.friction(qd[i - 1])
               + L.armature * qdd[i - 1];  // IV-2; friction and rotor inertia
  }
  return tau;
}

// Compiled once for double, in the runtime library (runtime/src/formulations.cpp).
extern template JointVector<double> newton_euler<double>(const Model<double>&, const JointVector<double>&,
                                                         const JointVector<double>&, const JointVector<double>&);

}  // namespace dyngen
