// The partial derivatives of the inverse dynamics, d tau / dq and d tau / dqd, analytically: the
// chain rule of the improved Newton-Euler (improved_newton_euler.hpp, seed paper section V) worked
// out by hand in link frames, after Carpentier & Mansard, "Analytical derivatives of rigid body
// dynamics algorithms" (RSS 2018), section III.
//
// Their key identity (eq. 12 and its acceleration twin, eq. 14), in the link frames of a serial
// chain: moving joint k turns every link i >= k about joint k's axis, so a vector x seen from
// frame i changes, in frame i's own coordinates, by the cross product with that axis of the part
// of x that joint k carries. With z_k the axis of joint k seen from frame k (z_{k-1} of the DH
// frames, {k}R_{k-1} (0, 0, 1)):
//   d omega_k / dq_k = omega_k x z_k,  d omega-dot_k / dq_k = omega-dot_k x z_k,
//   d (Rt v-dot_{k-1}) / dq_k = (Rt v-dot_{k-1}) x z_k,
// (joint k's own rate omega_{k-1} + z q-dot_k is parallel to its axis), and in qd_k
//   d omega_k / dqd_k = z_k,  d omega-dot_k / dqd_k = omega_k x z_k  (the same vector as in q_k).
// From link k on, a forward pass carries the tangents of omega, omega-dot, v-dot (each link's
// (V.1), (V.2), (V.4) differentiated), and the link's (V.5), (V.6) give those of F, N; a backward
// pass carries those of f, n ((V.9), (V.10)) to the base, with the rotation {k-1}R_k turning the
// wrench of link k: d (R_k x) / dq_k = z0 x (R_k x) in frame k-1. Links before k do not move with
// q_k, so their F, N have no tangent and the forward pass starts at k: n(n+1)/2 link steps per
// kind, O(n^2), with no generic 6x6 spatial algebra (Pinocchio's computeRNEADerivatives).
//
// A prismatic joint k moves nothing but origin k along z_k: d p*_k / dq_k = z_k, so only v-dot
// has a tangent, U_k z_k (U as in improved_newton_euler.hpp), and n_k gains z_k x f_k; in qd_k
// only the Coriolis term of (V.4), 2 omega_k x z_k.
//
// Friction as inverse_dynamics_derivatives.hpp has it: viscous b_i on the diagonal of
// d tau / dqd, Coulomb friction 0 away from qd = 0; the rotor inertia does not depend on q, qd.
#pragma once
#include <algorithm>
#include <array>

#include "dyngen/bias_forces.hpp"
#include "dyngen/improved_newton_euler.hpp"
#include "dyngen/inverse_dynamics_derivatives.hpp"

namespace dyngen {

/// With position = false only d tau / dqd is computed (d tau / dq is left zero).
template <class S>
InverseDynamicsDerivatives<S> rnea_derivatives(const Model<S>& arm, const JointVector<S>& q, const JointVector<S>& qd,
                                               const JointVector<S>& qdd, bool position = true) {
  const int n = arm.n;
  const Vec3<S> z0(S(0), S(0), S(1));
  using Vectors = std::array<Vec3<S>, kMaxDof + 2>;
  // The primal pass, exactly as improved_newton_euler() computes it (so that on the generator's
  // scalar every primal value is the torque function's, by name).
  std::array<Mat3<S>, kMaxDof + 2> R, Rt, U;  // R[i] = {i-1}R_i, Rt[i] its transpose
  Vectors omega, omega_dot, v_dot, p_star, F, N, f, n_, z, v_in;
  omega[0] = omega_dot[0] = Vec3<S>::Zero();
  v_dot[0] = -arm.gravity;
  for (int i = 1; i <= n; ++i) {
    begin_link<S>(i, "forward, V.1-V.8");
    const Link<S>& L = arm.link(i);
    R[i] = L.rotation(sin_cos(q[i - 1]));
    Rt[i] = R[i].transpose();
    p_star[i] = L.p_star(q[i - 1]);
    z[i] = Rt[i] * z0;  // joint i's axis seen from frame i
    if (L.revolute()) {
      omega[i] = Rt[i] * (omega[i - 1] + z0 * qd[i - 1]);                                               // (V.1)
      omega_dot[i] = Rt[i] * (omega_dot[i - 1] + z0 * qdd[i - 1] + omega[i - 1].cross(z0 * qd[i - 1]));  // (V.2)
    } else {
      omega[i] = Rt[i] * omega[i - 1];
      omega_dot[i] = Rt[i] * omega_dot[i - 1];
    }
    U[i] = skew(omega_dot[i]) + omega[i] * omega[i].transpose() - omega[i].squaredNorm() * Mat3<S>::Identity();
    if (L.revolute()) {
      v_in[i] = Rt[i] * v_dot[i - 1];
      v_dot[i] = U[i] * p_star[i] + v_in[i];  // (V.4)
    } else {
      v_dot[i] = Rt[i] * (z0 * qdd[i - 1] + v_dot[i - 1]) + U[i] * p_star[i] + S(2) * omega[i].cross(Rt[i] * (z0 * qd[i - 1]));
    }
    const Vec3<S>& h = L.first_moment;
    F[i] = U[i] * h + L.mass * v_dot[i];                                                    // (V.5), (V.8)
    N[i] = L.I_o * omega_dot[i] + omega[i].cross(L.I_o * omega[i]) + h.cross(v_dot[i]);  // (V.6)
  }
  Vectors f_next, n_next;  // {i}R_{i+1} f_{i+1}, {i}R_{i+1} n_{i+1}
  f[n + 1] = n_[n + 1] = Vec3<S>::Zero();
  for (int i = n; i >= 1; --i) {
    begin_link<S>(i, "backward, V.9-V.10");
    f_next[i] = i < n ? Vec3<S>(R[i + 1] * f[i + 1]) : Vec3<S>::Zero();
    n_next[i] = i < n ? Vec3<S>(R[i + 1] * n_[i + 1]) : Vec3<S>::Zero();
    f[i] = f_next[i] + F[i];                                 // (V.9)
    n_[i] = n_next[i] + p_star[i].cross(f[i]) + N[i];        // (V.10)
  }

  // Below link k-1 nothing moves with q_k or qd_k: the wrench tangent at k-1 is carried to the
  // base rigidly, and joint i's torque is its moment about joint i's line. With that line seen
  // from frame j (direction axis[i][j], and moment[i][j] = (o_{i-1} - o_{j-1}) x axis[i][j], the
  // moment of a unit force about it):  d tau_i = axis . d n_j + moment . d f_j  (revolute i),
  // axis . d f_j (prismatic i). The lines are the same for every k and for both kinds, so this
  // costs two dot products per (i, k) and kind, where carrying the wrench costs two rotations and
  // a cross product.
  std::array<Vectors, kMaxDof + 2> axis, moment;
  for (int i = 1; i + 1 < n; ++i) {
    axis[i][i] = z[i];
    moment[i][i] = Vec3<S>::Zero();
    for (int j = i; j + 2 <= n; ++j) {  // up to frame n-1, the last k-1 a tangent starts from
      axis[i][j + 1] = Rt[j + 1] * axis[i][j];
      moment[i][j + 1] = Rt[j + 1] * (moment[i][j] - p_star[j].cross(axis[i][j]));
    }
  }

  InverseDynamicsDerivatives<S> out{JointMatrix<S>::Zero(n, n), JointMatrix<S>(n, n)};
  // One tangent: in q_k (by_q) or in qd_k. d_* are the tangents of the primal vectors above.
  Vectors d_omega, d_omega_dot, d_v_dot, d_F, d_N;
  auto tangent = [&](int k, bool by_q) {
    const Link<S>& K = arm.link(k);
    // Seed at link k (the identities in the header comment).
    Vec3<S> d_p_star = Vec3<S>::Zero();
    Mat3<S> dU = Mat3<S>::Zero();
    if (K.revolute()) {
      d_omega[k] = by_q ? Vec3<S>(omega[k].cross(z[k])) : z[k];
      d_omega_dot[k] = by_q ? Vec3<S>(omega_dot[k].cross(z[k])) : Vec3<S>(omega[k].cross(z[k]));
    } else {
      d_omega[k] = d_omega_dot[k] = Vec3<S>::Zero();
    }
    begin_link<S>(k, by_q ? "d / dq_k, forward" : "d / dqd_k, forward");
    if (K.revolute()) {
      // d U = [d omega-dot]x + d omega omega^T + omega d omega^T - 2 (omega . d omega) 1
      dU = skew(d_omega_dot[k]) + d_omega[k] * omega[k].transpose() + omega[k] * d_omega[k].transpose()
         - S(2) * omega[k].dot(d_omega[k]) * Mat3<S>::Identity();
      d_v_dot[k] = dU * p_star[k];
      if (by_q) d_v_dot[k] += v_in[k].cross(z[k]);  // (V.4): the base acceleration turned by joint k
    } else if (by_q) {
      d_p_star = z[k];
      d_v_dot[k] = U[k] * z[k];
    } else {
      d_v_dot[k] = S(2) * omega[k].cross(z[k]);
    }
    auto link_forces = [&](int i) {  // (V.5), (V.6) differentiated
      const Link<S>& L = arm.link(i);
      const Vec3<S>& h = L.first_moment;
      d_F[i] = dU * h + L.mass * d_v_dot[i];
      d_N[i] = L.I_o * d_omega_dot[i] + d_omega[i].cross(L.I_o * omega[i]) + omega[i].cross(L.I_o * d_omega[i])
             + h.cross(d_v_dot[i]);
    };
    link_forces(k);
    for (int i = k + 1; i <= n; ++i) {  // (V.1), (V.2), (V.4) differentiated; R_i does not move with q_k
      begin_link<S>(i, by_q ? "d / dq_k, forward" : "d / dqd_k, forward");
      const Link<S>& L = arm.link(i);
      d_omega[i] = Rt[i] * d_omega[i - 1];
      if (L.revolute())
        d_omega_dot[i] = Rt[i] * (d_omega_dot[i - 1] + d_omega[i - 1].cross(z0 * qd[i - 1]));
      else
        d_omega_dot[i] = Rt[i] * d_omega_dot[i - 1];
      dU = skew(d_omega_dot[i]) + d_omega[i] * omega[i].transpose() + omega[i] * d_omega[i].transpose()
         - S(2) * omega[i].dot(d_omega[i]) * Mat3<S>::Identity();
      d_v_dot[i] = dU * p_star[i] + Rt[i] * d_v_dot[i - 1];
      if (!L.revolute()) d_v_dot[i] += S(2) * d_omega[i].cross(Rt[i] * (z0 * qd[i - 1]));
      link_forces(i);
    }
    // Backward, (V.9)-(V.11) differentiated: links i >= k add their forces' tangents, the rest
    // only carry the wrench; at k-1, {k-1}R_k itself turns with a revolute q_k.
    Vec3<S> d_f = Vec3<S>::Zero(), d_n = Vec3<S>::Zero();
    const int last = std::max(k - 1, 1);  // below it, by the axes' lines (above)
    for (int i = n; i >= last; --i) {
      begin_link<S>(i, by_q ? "d / dq_k, backward" : "d / dqd_k, backward");
      const Link<S>& L = arm.link(i);
      Vec3<S> df_next = Vec3<S>::Zero(), dn_next = Vec3<S>::Zero();
      if (i < n) {
        df_next = R[i + 1] * d_f;
        dn_next = R[i + 1] * d_n;
        if (by_q && i + 1 == k && K.revolute()) {
          df_next += z0.cross(f_next[i]);
          dn_next += z0.cross(n_next[i]);
        }
      }
      d_f = df_next;
      if (i >= k) d_f += d_F[i];
      d_n = dn_next + p_star[i].cross(d_f);
      if (i >= k) d_n += d_N[i];
      if (i == k) d_n += d_p_star.cross(f[i]);
      (by_q ? out.dtau_dq : out.dtau_dqd)(i - 1, k - 1) = L.revolute() ? d_n.dot(z[i]) : d_f.dot(z[i]);  // (V.11)
    }
    for (int i = last - 1; i >= 1; --i)  // (V.11) of the wrench at k-1, carried rigidly to joint i
      (by_q ? out.dtau_dq : out.dtau_dqd)(i - 1, k - 1) =
          arm.link(i).revolute() ? Vec3<S>(axis[i][last]).dot(d_n) + Vec3<S>(moment[i][last]).dot(d_f)
                                 : Vec3<S>(axis[i][last]).dot(d_f);
  };
  if (position)
    for (int k = 1; k <= n; ++k) tangent(k, true);
  for (int k = 1; k <= n; ++k) tangent(k, false);
  for (int i = 1; i <= n; ++i) out.dtau_dqd(i - 1, i - 1) += arm.link(i).viscous;  // b_i qd_i; Coulomb: 0
  return out;
}

/// C(q, qd) in the Christoffel form, as coriolis_matrix_newton_euler() (inverse_dynamics_derivatives.hpp)
/// defines it, half the Jacobian of h in qd, with that Jacobian taken analytically: the d / dqd
/// tangents above, on the rigid bodies at half their inertial parameters, without gravity, at qdd = 0.
template <class S>
JointMatrix<S> coriolis_matrix_analytical(const Model<S>& arm, const JointVector<S>& q, const JointVector<S>& qd) {
  Model<S> half = rigid_bodies(arm);
  half.gravity = Vec3<S>::Zero();
  for (Link<S>& L : half.links) {
    L.mass = S(0.5) * L.mass;
    L.first_moment = S(0.5) * L.first_moment;
    L.I_o = S(0.5) * L.I_o;
  }
  return rnea_derivatives(half, q, qd, JointVector<S>(JointVector<S>::Zero(arm.n)), false).dtau_dqd;
}

}  // namespace dyngen
