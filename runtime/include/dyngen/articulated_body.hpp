// Forward dynamics in O(n): Featherstone's articulated-body algorithm (Featherstone 1983;
// Rigid Body Dynamics Algorithms, 2008, section 7.3, table 7.1), on the arm of robot.hpp.
// "(T7.1 k)" below is the k-th line of table 7.1's loops.
//
// Spatial vectors are kept as (angular, linear) pairs of Vec3: a motion (omega, v_O) and a force
// (n_O, f) refer to a point O. A spatial inertia [[A, B], [B^T, C]] (A, C symmetric, B^T the
// fourth block) is three Mat3; a rigid link's, about origin i in frame i, is
// [[I_o, h x], [-h x, m 1]], h = m r-bar (the first moment of robot.hpp).
//   Link i's velocity, bias force and articulated inertia (v_i, pA_i, IA_i) are about origin i, in
// frame i, as the improved Newton-Euler keeps its vectors. Joint i is projected where its motion
// subspace is a unit vector: about origin i-1, on frame i-1's axes, where S_i = (z0, 0) (revolute)
// or (0, z0) (prismatic). So U_i = IA S_i is a column of IA, D_i = S^T IA S an entry, and c_i,
// U_i, a'_i are about origin i-1 in frame i-1. The transform from link i to there (Featherstone's
// {i-1}X*_i) is the shift by p*_i, then the rotation {i-1}R_i.
//   The arm's torques are tau = D(q) qdd + h + g + friction(qd) + armature qdd: friction is taken off
// tau_i in u_i, and the rotor inertia (which turns with joint i only) is added to D_i. The pivots
// D_i factor D(q) = L^T diag(D_i) L, L unit lower triangular (ABA is that factorization, tip
// first), so that their product is det D(q).
//   Plain loops, fixed-size arrays, no branch on a scalar's value, one division per joint: the
// generator runs the same template on its symbolic scalar.
#pragma once
#include <array>

#include "dyngen/robot.hpp"

namespace dyngen {

template <class S> struct ArticulatedBodyResult {
  JointVector<S> qdd;     // joint accelerations
  JointVector<S> pivots;  // pivots[i] = D_{i+1} = S^T IA S + armature of joint i+1, what qdd divides by
};

namespace detail {

/// [[A, B], [B^T, C]], a spatial inertia about a point.
template <class S> struct AbaInertia {
  Mat3<S> A = Mat3<S>::Zero(), B = Mat3<S>::Zero(), C = Mat3<S>::Zero();
};

/// [p x] M, column by column.
template <class S> Mat3<S> aba_cross_left(const Vec3<S>& p, const Mat3<S>& M) {
  Mat3<S> r;
  for (int j = 0; j < 3; ++j) r.col(j) = p.cross(Vec3<S>(M.col(j)));
  return r;
}

/// M [p x], row by row: x^T [p x] = (x cross p)^T.
template <class S> Mat3<S> aba_cross_right(const Mat3<S>& M, const Vec3<S>& p) {
  Mat3<S> r;
  for (int k = 0; k < 3; ++k) r.row(k) = Vec3<S>(M.row(k).transpose()).cross(p).transpose();
  return r;
}

/// R M R^T for a symmetric M: the upper triangle, mirrored.
template <class S> Mat3<S> aba_rotate_symmetric(const Mat3<S>& R, const Mat3<S>& M) {
  const Mat3<S> RM = R * M;
  Mat3<S> r;
  for (int k = 0; k < 3; ++k)
    for (int l = k; l < 3; ++l) r(k, l) = r(l, k) = RM.row(k).dot(R.row(l));
  return r;
}

}  // namespace detail

/// qdd with tau = D(q) qdd + h(q, qd) + g(q) + friction(qd), and the pivots D_i.
template <class S>
ArticulatedBodyResult<S> articulated_body(const Model<S>& arm, const JointVector<S>& q, const JointVector<S>& qd,
                                          const JointVector<S>& tau) {
  const int n = arm.n;
  constexpr std::size_t N = kMaxDof + 2;
  std::array<Mat3<S>, N> R;                  // R[i] = {i-1}R_i
  std::array<Vec3<S>, N> p_star;             // origin i-1 to origin i, frame i
  std::array<Vec3<S>, N> omega, v;           // v_i = (omega_i, v_i): about origin i, frame i
  std::array<Vec3<S>, N> c_ang, c_lin;       // c_i: about origin i-1, frame i-1
  std::array<Vec3<S>, N> pA_n, pA_f;         // pA_i: about origin i, frame i
  std::array<detail::AbaInertia<S>, N> IA;   // IA_i: about origin i, frame i
  std::array<Vec3<S>, N> U_ang, U_lin;       // U_i: about origin i-1, frame i-1
  std::array<S, N> u, inv_D;
  ArticulatedBodyResult<S> result{JointVector<S>(n), JointVector<S>(n)};

  // Pass 1, base to tip (T7.1 first loop): velocities, velocity-product accelerations, bias forces.
  omega[0] = v[0] = Vec3<S>::Zero();  // v_0 = 0: a fixed base
  for (int i = 1; i <= n; ++i) {
    begin_link<S>(i, "articulated body, pass 1: v, c, IA, pA");
    const Link<S>& L = arm.link(i);
    R[i] = L.rotation(sin_cos(q[i - 1]));
    const Mat3<S> Rt = R[i].transpose();  // {i}R_{i-1}
    p_star[i] = L.p_star(q[i - 1]);
    // v_J = S_i qd_i about origin i-1, frame i-1; c_i = v_i x v_J = v_{i-1} x v_J (c_J = 0: S_i is
    // fixed in link i). Then v_i = {i}X_{i-1} v_{i-1} + v_J, shifted to origin i.
    const Vec3<S> vJ(S(0), S(0), qd[i - 1]);  // z0 qd_i
    Vec3<S> w = omega[i - 1], vo = v[i - 1];  // link i about origin i-1, frame i-1
    if (L.revolute()) {
      c_ang[i] = omega[i - 1].cross(vJ);  // (T7.1 c_i = v_i x S_i qd_i)
      c_lin[i] = v[i - 1].cross(vJ);
      w += vJ;  // (T7.1 v_i = X v_lambda + S qd)
    } else {
      c_ang[i] = Vec3<S>::Zero();
      c_lin[i] = omega[i - 1].cross(vJ);
      vo += vJ;
    }
    omega[i] = Rt * w;
    v[i] = Rt * vo + omega[i].cross(p_star[i]);  // about origin i
    // IA_i = I_i (T7.1); pA_i = v_i x* I_i v_i (no external forces).
    const Vec3<S>& h = L.first_moment;
    IA[i].A = L.I_o;
    IA[i].B << S(0), -h(2), h(1), h(2), S(0), -h(0), -h(1), h(0), S(0);  // h x
    IA[i].C = L.mass * Mat3<S>::Identity();
    const Vec3<S> In = L.I_o * omega[i] + h.cross(v[i]);  // I_i v_i
    const Vec3<S> If = L.mass * v[i] - h.cross(omega[i]);
    pA_n[i] = omega[i].cross(In) + v[i].cross(If);
    pA_f[i] = omega[i].cross(If);
  }

  // Pass 2, tip to base (T7.1 second loop): articulated inertias and bias forces.
  for (int i = n; i >= 1; --i) {
    begin_link<S>(i, "articulated body, pass 2: U, D, u, IA, pA");
    const Link<S>& L = arm.link(i);
    const Vec3<S>& p = p_star[i];
    // IA_i and pA_i about origin i-1 (still frame i): {i-1}X*_i's shift, P = [p*_i x].
    const detail::AbaInertia<S>& I = IA[i];
    detail::AbaInertia<S> J;
    J.B = I.B + detail::aba_cross_left(p, I.C);                                                 // B + P C
    J.A = I.A - detail::aba_cross_right(I.B, p) + detail::aba_cross_left(p, Mat3<S>(J.B.transpose()));  // A - B P + P B'^T
    const Vec3<S> n_o = pA_n[i] + p.cross(pA_f[i]);
    if (i == 1) {  // the base takes what is left: only U_1, D_1, u_1 are needed, S_1 = z = {1}R_0 z0 in frame 1
      const Vec3<S> z = R[1].row(2).transpose();
      const Vec3<S> Ua = L.revolute() ? Vec3<S>(J.A * z) : Vec3<S>(J.B * z);                          // IA_1 S_1
      const Vec3<S> Ul = L.revolute() ? Vec3<S>(J.B.transpose() * z) : Vec3<S>(I.C * z);
      U_ang[1] = R[1] * Ua;  // on frame 0's axes, as pass 3 uses it
      U_lin[1] = R[1] * Ul;
      const S D = (L.revolute() ? z.dot(Ua) : z.dot(Ul)) + L.armature;
      u[1] = tau[0] - L.friction(qd[0]) - (L.revolute() ? z.dot(n_o) : z.dot(pA_f[1]));
      inv_D[1] = S(1) / D;
      result.pivots[0] = D;
      break;
    }
    // ... then on frame i-1's axes.
    J.A = detail::aba_rotate_symmetric(R[i], J.A);
    J.B = R[i] * J.B * R[i].transpose();
    J.C = detail::aba_rotate_symmetric(R[i], I.C);
    const Vec3<S> pn = R[i] * n_o, pf = R[i] * pA_f[i];
    // U_i = IA_i S_i, D_i = S_i^T U_i (+ rotor), u_i = tau_i - S_i^T pA_i (- friction).
    S D;
    if (L.revolute()) {
      U_ang[i] = J.A.col(2);
      U_lin[i] = J.B.row(2).transpose();
      D = J.A(2, 2) + L.armature;
      u[i] = tau[i - 1] - L.friction(qd[i - 1]) - pn(2);
    } else {
      U_ang[i] = J.B.col(2);
      U_lin[i] = J.C.col(2);
      D = J.C(2, 2) + L.armature;
      u[i] = tau[i - 1] - L.friction(qd[i - 1]) - pf(2);
    }
    inv_D[i] = S(1) / D;
    result.pivots[i - 1] = D;
    // Ia = IA_i - U_i D_i^-1 U_i^T;  pa = pA_i + Ia c_i + U_i D_i^-1 u_i;
    // IA_lambda += {lambda}X*_i Ia {i}X_lambda;  pA_lambda += {lambda}X*_i pa: X* was applied
    // to IA_i and pA_i above, so Ia and pa are already about origin i-1 on frame i-1's axes.
    const Vec3<S> W_ang = U_ang[i] * inv_D[i], W_lin = U_lin[i] * inv_D[i];  // U_i D_i^-1
    J.A -= W_ang * U_ang[i].transpose();
    J.B -= W_ang * U_lin[i].transpose();
    J.C -= W_lin * U_lin[i].transpose();
    IA[i - 1].A += J.A;
    IA[i - 1].B += J.B;
    IA[i - 1].C += J.C;
    pA_n[i - 1] += pn + J.A * c_ang[i] + J.B * c_lin[i] + W_ang * u[i];
    pA_f[i - 1] += pf + J.B.transpose() * c_ang[i] + J.C * c_lin[i] + W_lin * u[i];
  }

  // Pass 3, base to tip (T7.1 third loop): accelerations. a_0 = -a_g: gravity as a base acceleration.
  Vec3<S> a_ang = Vec3<S>::Zero(), a_lin = -arm.gravity;  // a_{i-1}: about origin i-1, frame i-1
  for (int i = 1; i <= n; ++i) {
    begin_link<S>(i, "articulated body, pass 3: a, qdd");
    const Link<S>& L = arm.link(i);
    a_ang += c_ang[i];  // a'_i = {i}X_lambda a_lambda + c_i
    a_lin += c_lin[i];
    const S qdd = inv_D[i] * (u[i] - U_ang[i].dot(a_ang) - U_lin[i].dot(a_lin));  // qdd_i = D^-1 (u - U^T a')
    result.qdd[i - 1] = qdd;
    if (i == n) break;  // no link beyond the tip needs a_n
    if (L.revolute())   // a_i = a'_i + S_i qdd_i
      a_ang(2) += qdd;
    else
      a_lin(2) += qdd;
    const Mat3<S> Rt = R[i].transpose();
    a_ang = Rt * a_ang;  // to frame i, then about origin i
    a_lin = Rt * a_lin + a_ang.cross(p_star[i]);
  }
  return result;
}

}  // namespace dyngen
