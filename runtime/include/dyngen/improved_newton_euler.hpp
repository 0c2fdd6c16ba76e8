// Improved Newton-Euler of Luh, Walker & Paul (1980): every vector in its own link's frame.
// Seed paper section V and algorithm VI-4. "(V.k)" numbers section V's equations in the order
// printed; the OCR's misprints are corrected as in ../shared/notes/seed-reading.md:
// {i+1}R_i printed for {i-1}R_i, p*_i = (a_i, d_i sin alpha_i, d_i cos alpha_i), b_i qd_i.
// Below, every vector written without a frame is "{i}R_0 x", the paper's link-frame form.
#pragma once
#include <array>

#include "dyngen/robot.hpp"

namespace dyngen {

/// tau = D(q) qdd + h(q, qd) + g(q) + friction(qd), in O(n) (D with the rotor inertias).
template <class S>
JointVector<S> improved_newton_euler(const Model<S>& arm, const JointVector<S>& q, const JointVector<S>& qd,
                                     const JointVector<S>& qdd) {
  const int n = arm.n;
  const Vec3<S> z0(S(0), S(0), S(1));
  std::array<Mat3<S>, kMaxDof + 2> R;  // R[i] = {i-1}R_i; R[n+1] = identity (free tip)
  std::array<Vec3<S>, kMaxDof + 2> omega, omega_dot, v_dot, p_star, F, N, f, n_;
  omega[0] = omega_dot[0] = Vec3<S>::Zero();
  v_dot[0] = -arm.gravity;  // VI-4 step 1: gravity as an acceleration of the base
  for (int i = 1; i <= n; ++i) {  // forward, base to tip (VI-4 steps 4-8)
    begin_link<S>(i, "forward, V.1-V.8");
    const Link<S>& L = arm.link(i);
    R[i] = L.rotation(sin_cos(q[i - 1]));
    const Mat3<S> Rt = R[i].transpose();  // {i}R_{i-1}
    p_star[i] = L.p_star(q[i - 1]);
    if (L.revolute()) {
      omega[i] = Rt * (omega[i - 1] + z0 * qd[i - 1]);                                        // (V.1)
      omega_dot[i] = Rt * (omega_dot[i - 1] + z0 * qdd[i - 1] + omega[i - 1].cross(z0 * qd[i - 1]));  // (V.2)
    } else {
      omega[i] = Rt * omega[i - 1];                                                            // (V.1)
      omega_dot[i] = Rt * omega_dot[i - 1];                                                    // (V.2)
    }
    // omega_dot x p + omega x (omega x p) = U p, with Khalil's U = [omega_dot]x + [omega]x^2
    // (Khalil & Kleinfinger 1987): its six products omega_a omega_b serve p*_i and s-bar_i alike.
    const Mat3<S> U = skew(omega_dot[i]) + omega[i] * omega[i].transpose() - omega[i].squaredNorm() * Mat3<S>::Identity();
    if (L.revolute())
      v_dot[i] = U * p_star[i] + Rt * v_dot[i - 1];                                            // (V.4)
    else
      v_dot[i] = Rt * (z0 * qdd[i - 1] + v_dot[i - 1]) + U * p_star[i]
               + S(2) * omega[i].cross(Rt * (z0 * qd[i - 1]));                                 // (V.4)
    // (V.5)-(V.8) with the link's ten parameters (robot.hpp): h = m_i s-bar_i, I_o about origin i.
    // F_i = m_i v-bar-dot_i, (V.8) multiplied out; N_i is (V.6) plus s-bar_i x F_i, the moment of
    // the inertial forces about origin i rather than about the centre of mass.
    const Vec3<S>& h = L.first_moment;
    F[i] = U * h + L.mass * v_dot[i];                                                       // (V.5), (V.8)
    N[i] = L.I_o * omega_dot[i] + omega[i].cross(L.I_o * omega[i]) + h.cross(v_dot[i]);     // (V.6)
  }
  JointVector<S> tau(n);
  f[n + 1] = n_[n + 1] = Vec3<S>::Zero();  // nothing held at the tip
  R[n + 1] = Mat3<S>::Identity();
  for (int i = n; i >= 1; --i) {  // backward, tip to base (VI-4 steps 9-10)
    begin_link<S>(i, "backward, V.9-V.11");
    const Link<S>& L = arm.link(i);
    const Vec3<S> f_next = R[i + 1] * f[i + 1];  // {i}R_{i+1} f_{i+1}
    f[i] = f_next + F[i];                                                                      // (V.9)
    n_[i] = R[i + 1] * n_[i + 1] + p_star[i].cross(f[i]) + N[i];  // (V.10), s-bar_i x F_i being in N_i
    const Vec3<S> z_axis = R[i].transpose() * z0;  // z_{i-1} seen from frame i
    tau[i - 1] = (L.revolute() ? n_[i].dot(z_axis) : f[i].dot(z_axis)) + L.friction(qd[i - 1])
               + L.armature * qdd[i - 1];  // (V.11); friction and rotor inertia
  }
  return tau;
}

// Compiled once for double, in the runtime library (runtime/src/formulations.cpp).
extern template JointVector<double> improved_newton_euler<double>(const Model<double>&, const JointVector<double>&,
                                                                  const JointVector<double>&, const JointVector<double>&);

}  // namespace dyngen
