// dyngen-bench, the dynamics family of puma600_dynamics.h: D (composite rigid body), D^-1, h, C,
// g, forward dynamics and the derivatives of the inverse and forward dynamics, generated and
// interpreted (the templates on double), beside KDL's ChainDynParam and ChainFdSolver_RNE; and the
// paper's Lagrange-Euler terms (section II-4), generated and interpreted, so that they stay visible.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "bench.hpp"
#include "family_timing.hpp"
#include "dyngen/bias_forces.hpp"
#include "dyngen/composite_rigid_body.hpp"
#include "dyngen/coriolis_matrix.hpp"
#include "dyngen/forward_dynamics.hpp"
#include "dyngen/forward_dynamics_derivatives.hpp"
#include "dyngen/inverse_dynamics_derivatives.hpp"
#include "dyngen/inverse_inertia_matrix.hpp"
#include "dyngen/lagrange_euler.hpp"
#include "dyngen/rnea_derivatives.hpp"

namespace dyngen_bench {
namespace {

using Mat = dyngen::JointMatrix<double>;

// ---- interpreted ----------------------------------------------------------------------------

template <class Call> void bm_interp(benchmark::State& st, const Bench& b, Call&& call) {
  const States& s = b.states;
  timed(st, [&](std::size_t k) {
    auto out = call(b.model, s.vq[k], s.vqd[k], s.vqdd[k]);
    benchmark::DoNotOptimize(out);
  });
}
#define DYNGEN_INTERP(NAME, EXPR)                                                                        \
  void NAME(benchmark::State& st, const Bench& b) {                                                      \
    bm_interp(st, b, [](const dyngen::Model<double>& m, const Vec& q, const Vec& qd, const Vec& qdd) {   \
      (void)qd, (void)qdd;                                                                               \
      return EXPR;                                                                                       \
    });                                                                                                  \
  }
DYNGEN_INTERP(bm_i_inertia_matrix, dyngen::composite_rigid_body_inertia(m, q))
DYNGEN_INTERP(bm_i_inverse_inertia_matrix, dyngen::inverse_inertia_matrix(m, q))
DYNGEN_INTERP(bm_i_coriolis_centrifugal, dyngen::coriolis_centrifugal_newton_euler(m, q, qd))
// C and the derivatives: the analytical recursion (rnea_derivatives.hpp), the algorithm the generator
// keeps for the PUMA-600 (dyngen ops prints both counts); the dual numbers are the tests' cross-check.
DYNGEN_INTERP(bm_i_coriolis_matrix, dyngen::coriolis_matrix_analytical(m, q, qd))
DYNGEN_INTERP(bm_i_gravity, dyngen::gravity_newton_euler(m, q))
DYNGEN_INTERP(bm_i_forward_dynamics, dyngen::forward_dynamics(m, q, qd, qdd))
DYNGEN_INTERP(bm_i_inverse_dynamics_derivatives, dyngen::rnea_derivatives(m, q, qd, qdd))
DYNGEN_INTERP(bm_i_forward_dynamics_derivatives,
              dyngen::forward_dynamics_derivatives(m, q, qd, qdd, [](const auto&... x) { return dyngen::rnea_derivatives(x...); }))
DYNGEN_INTERP(bm_i_le_inertia_matrix, dyngen::inertia_matrix(m, q))
DYNGEN_INTERP(bm_i_le_coriolis_centrifugal, dyngen::coriolis_centrifugal(m, q, qd))
DYNGEN_INTERP(bm_i_le_coriolis_matrix, dyngen::coriolis_matrix(m, q, qd))
DYNGEN_INTERP(bm_i_le_gravity, dyngen::gravity_loading(m, q))
#undef DYNGEN_INTERP

// ---- KDL ------------------------------------------------------------------------------------

void bm_kdl_mass(benchmark::State& st, const Bench& b) {
  Kdl& kdl = *b.kdl;
  timed(st, [&](std::size_t k) {
    int rc = kdl.dynparam.JntToMass(b.states.kq[k], kdl.M);
    benchmark::DoNotOptimize(rc);
    benchmark::DoNotOptimize(kdl.M.data.data());
  });
}

void bm_kdl_coriolis(benchmark::State& st, const Bench& b) {
  Kdl& kdl = *b.kdl;
  timed(st, [&](std::size_t k) {
    int rc = kdl.dynparam.JntToCoriolis(b.states.kq[k], b.states.kqd[k], kdl.out);
    benchmark::DoNotOptimize(rc);
    benchmark::DoNotOptimize(kdl.out.data.data());
  });
}

void bm_kdl_gravity(benchmark::State& st, const Bench& b) {
  Kdl& kdl = *b.kdl;
  timed(st, [&](std::size_t k) {
    int rc = kdl.dynparam.JntToGravity(b.states.kq[k], kdl.out);
    benchmark::DoNotOptimize(rc);
    benchmark::DoNotOptimize(kdl.out.data.data());
  });
}

void bm_kdl_fd(benchmark::State& st, const Bench& b) {
  Kdl& kdl = *b.kdl;
  timed(st, [&](std::size_t k) {
    int rc = kdl.fd.CartToJnt(b.states.kq[k], b.states.kqd[k], b.states.kqdd[k], kdl.f_ext, kdl.out);
    benchmark::DoNotOptimize(rc);
    benchmark::DoNotOptimize(kdl.out.data.data());
  });
}

// ---- the check before timing ----------------------------------------------------------------

M6 row_major(const Mat& m) {
  M6 out;
  for (int i = 0; i < kDof; ++i)
    for (int j = 0; j < kDof; ++j) out[static_cast<std::size_t>(i * kDof + j)] = m(i, j);
  return out;
}
D6 array(const Vec& v) {
  D6 out;
  for (int i = 0; i < kDof; ++i) out[static_cast<std::size_t>(i)] = v[i];
  return out;
}

}  // namespace

void add_family_generated(const Add& add) {
  const std::string p = "puma600_";
  add("generated/inertia_matrix", Kind::generated, "", p + "inertia_matrix", bm_q<puma600_inertia_matrix, kMat>);
  add("generated/inverse_inertia_matrix", Kind::generated, "", p + "inverse_inertia_matrix",
      bm_q<puma600_inverse_inertia_matrix, kMat>);
  add("generated/coriolis_centrifugal", Kind::generated, "", p + "coriolis_centrifugal",
      bm_q_qd<puma600_coriolis_centrifugal, kDof>);
  add("generated/coriolis_matrix", Kind::generated, "", p + "coriolis_matrix", bm_q_qd<puma600_coriolis_matrix, kMat>);
  add("generated/gravity", Kind::generated, "", p + "gravity", bm_q<puma600_gravity, kDof>);
  add("generated/forward_dynamics", Kind::generated, "", p + "forward_dynamics", bm_forward_dynamics<puma600_forward_dynamics>);
  add("generated/inverse_dynamics_derivatives", Kind::generated, "", p + "inverse_dynamics_derivatives",
      bm_inverse_dynamics_derivatives<puma600_inverse_dynamics_derivatives>);
  add("generated/forward_dynamics_derivatives", Kind::generated, "", p + "forward_dynamics_derivatives",
      bm_forward_dynamics_derivatives<puma600_forward_dynamics_derivatives>);
  add("generated/lagrange_euler_inertia_matrix", Kind::generated, "", p + "lagrange_euler_inertia_matrix",
      bm_q<puma600_lagrange_euler_inertia_matrix, kMat>);
  add("generated/lagrange_euler_coriolis_centrifugal", Kind::generated, "", p + "lagrange_euler_coriolis_centrifugal",
      bm_q_qd<puma600_lagrange_euler_coriolis_centrifugal, kDof>);
  add("generated/lagrange_euler_coriolis_matrix", Kind::generated, "", p + "lagrange_euler_coriolis_matrix",
      bm_q_qd<puma600_lagrange_euler_coriolis_matrix, kMat>);
  add("generated/lagrange_euler_gravity", Kind::generated, "", p + "lagrange_euler_gravity",
      bm_q<puma600_lagrange_euler_gravity, kDof>);
}

void add_family_interpreted(const Add& add) {
  add("interpreted/inertia_matrix", Kind::interpreted, "", "", bm_i_inertia_matrix);
  add("interpreted/inverse_inertia_matrix", Kind::interpreted, "", "", bm_i_inverse_inertia_matrix);
  add("interpreted/coriolis_centrifugal", Kind::interpreted, "", "", bm_i_coriolis_centrifugal);
  add("interpreted/coriolis_matrix", Kind::interpreted, "", "", bm_i_coriolis_matrix);
  add("interpreted/gravity", Kind::interpreted, "", "", bm_i_gravity);
  add("interpreted/forward_dynamics", Kind::interpreted, "", "", bm_i_forward_dynamics);
  add("interpreted/inverse_dynamics_derivatives", Kind::interpreted, "", "", bm_i_inverse_dynamics_derivatives);
  add("interpreted/forward_dynamics_derivatives", Kind::interpreted, "", "", bm_i_forward_dynamics_derivatives);
  add("interpreted/lagrange_euler_inertia_matrix", Kind::interpreted, "", "", bm_i_le_inertia_matrix);
  add("interpreted/lagrange_euler_coriolis_centrifugal", Kind::interpreted, "", "", bm_i_le_coriolis_centrifugal);
  add("interpreted/lagrange_euler_coriolis_matrix", Kind::interpreted, "", "", bm_i_le_coriolis_matrix);
  add("interpreted/lagrange_euler_gravity", Kind::interpreted, "", "", bm_i_le_gravity);
}

void add_family_kdl(const Add& add) {
  add("kdl/ChainDynParam_JntToMass", Kind::kdl, "", "", bm_kdl_mass);
  add("kdl/ChainDynParam_JntToCoriolis", Kind::kdl, "", "", bm_kdl_coriolis);
  add("kdl/ChainDynParam_JntToGravity", Kind::kdl, "", "", bm_kdl_gravity);
  add("kdl/ChainFdSolver_RNE", Kind::kdl, "", "", bm_kdl_fd);
}

int family_disagreements(const Bench& b) {
  const States& s = b.states;
  const dyngen::Model<double>& m = b.model;
  Checker expect;
  for (std::size_t k = 0; k < kStates; ++k) {
    const double *q = s.q[k].data(), *qd = s.qd[k].data(), *qdd = s.qdd[k].data();
    const Vec &vq = s.vq[k], &vqd = s.vqd[k], &vqdd = s.vqdd[k];
    M6 D, Dinv, C, A, B, E;
    D6 h, g, x;

    puma600_inertia_matrix(q, D.data());
    const M6 D_ref = row_major(dyngen::composite_rigid_body_inertia(m, vq));
    expect("generated inertia_matrix vs composite_rigid_body_inertia", k, D_ref.data(), D.data(), kMat, 1e-9);
    puma600_inverse_inertia_matrix(q, Dinv.data());
    const M6 Dinv_ref = row_major(dyngen::inverse_inertia_matrix(m, vq));
    expect("generated inverse_inertia_matrix vs inverse_inertia_matrix", k, Dinv_ref.data(), Dinv.data(), kMat, 1e-9);
    M6 I{}, P{};  // Dinv D = I, to the accuracy D's condition allows
    double dmax = 0, imax = 0;
    for (std::size_t i = 0; i < kMat; ++i) dmax = std::max(dmax, std::abs(D[i])), imax = std::max(imax, std::abs(Dinv[i]));
    for (int i = 0; i < kDof; ++i) {
      I[static_cast<std::size_t>(i * kDof + i)] = 1;
      for (int j = 0; j < kDof; ++j)
        for (int l = 0; l < kDof; ++l)
          P[static_cast<std::size_t>(i * kDof + j)] += Dinv[static_cast<std::size_t>(i * kDof + l)] * D[static_cast<std::size_t>(l * kDof + j)];
    }
    expect("generated Dinv * D vs the identity", k, I.data(), P.data(), kMat, 1e-12 * kDof * dmax * imax);

    puma600_coriolis_centrifugal(q, qd, h.data());
    expect("generated coriolis_centrifugal vs coriolis_centrifugal_newton_euler", k,
           array(dyngen::coriolis_centrifugal_newton_euler(m, vq, vqd)).data(), h.data(), kDof, 1e-9);
    puma600_coriolis_matrix(q, qd, C.data());
    expect("generated coriolis_matrix vs coriolis_matrix_newton_euler", k,
           row_major(dyngen::coriolis_matrix_newton_euler(m, vq, vqd)).data(), C.data(), kMat, 1e-9);
    for (int i = 0; i < kDof; ++i) {  // C qd = h
      x[static_cast<std::size_t>(i)] = 0;
      for (int j = 0; j < kDof; ++j) x[static_cast<std::size_t>(i)] += C[static_cast<std::size_t>(i * kDof + j)] * qd[j];
    }
    expect("generated coriolis_matrix * qd vs coriolis_centrifugal", k, h.data(), x.data(), kDof, 1e-9);
    puma600_gravity(q, g.data());
    expect("generated gravity vs gravity_newton_euler", k, array(dyngen::gravity_newton_euler(m, vq)).data(), g.data(), kDof, 1e-9);

    // The states' qdd as tau, as the timed loop does.
    const int fd_status = puma600_forward_dynamics(q, qd, qdd, x.data());
    if (fd_status != 0 && expect.messages++ < 8)
      std::fprintf(stderr, "dyngen-bench: generated forward_dynamics returned %d at state %zu\n", fd_status, k);
    expect.bad += fd_status != 0;
    expect("generated forward_dynamics vs forward_dynamics", k, array(dyngen::forward_dynamics(m, vq, vqd, vqdd)).data(),
           x.data(), kDof, 1e-9);

    puma600_inverse_dynamics_derivatives(q, qd, qdd, A.data(), B.data());
    const auto id = dyngen::inverse_dynamics_derivatives(m, vq, vqd, vqdd);
    expect("generated inverse_dynamics_derivatives dtau_dq vs interpreted", k, row_major(id.dtau_dq).data(), A.data(), kMat, 1e-9);
    expect("generated inverse_dynamics_derivatives dtau_dqd vs interpreted", k, row_major(id.dtau_dqd).data(), B.data(), kMat, 1e-9);
    const int fdd_status = puma600_forward_dynamics_derivatives(q, qd, qdd, A.data(), B.data(), E.data());
    if (fdd_status != 0 && expect.messages++ < 8)
      std::fprintf(stderr, "dyngen-bench: generated forward_dynamics_derivatives returned %d at state %zu\n", fdd_status, k);
    expect.bad += fdd_status != 0;
    const auto fdd = dyngen::forward_dynamics_derivatives(m, vq, vqd, vqdd);
    expect("generated forward_dynamics_derivatives dqdd_dq vs interpreted", k, row_major(fdd.dqdd_dq).data(), A.data(), kMat, 1e-9);
    expect("generated forward_dynamics_derivatives dqdd_dqd vs interpreted", k, row_major(fdd.dqdd_dqd).data(), B.data(), kMat, 1e-9);
    expect("generated forward_dynamics_derivatives dqdd_dtau vs interpreted", k, row_major(fdd.dqdd_dtau).data(), E.data(), kMat, 1e-9);
    expect("generated forward_dynamics_derivatives dqdd_dtau vs inverse_inertia_matrix", k, Dinv.data(), E.data(), kMat, 1e-9);

    // The paper's Lagrange-Euler terms against their templates (lagrange_euler.hpp, coriolis_matrix.hpp).
    const dyngen::LagrangeEulerKinematics<double> K(m, vq);
    puma600_lagrange_euler_inertia_matrix(q, A.data());
    expect("generated lagrange_euler_inertia_matrix vs inertia_matrix", k, row_major(dyngen::inertia_matrix(m, K)).data(),
           A.data(), kMat, 1e-9);
    expect("generated lagrange_euler_inertia_matrix vs composite_rigid_body_inertia", k, D_ref.data(), A.data(), kMat, 1e-9);
    puma600_lagrange_euler_coriolis_centrifugal(q, qd, x.data());
    expect("generated lagrange_euler_coriolis_centrifugal vs coriolis_centrifugal", k,
           array(dyngen::coriolis_centrifugal(m, K, vqd)).data(), x.data(), kDof, 1e-9);
    puma600_lagrange_euler_coriolis_matrix(q, qd, A.data());
    expect("generated lagrange_euler_coriolis_matrix vs coriolis_matrix", k, row_major(dyngen::coriolis_matrix(m, K, vqd)).data(),
           A.data(), kMat, 1e-9);
    puma600_lagrange_euler_gravity(q, x.data());
    expect("generated lagrange_euler_gravity vs gravity_loading", k, array(dyngen::gravity_loading(m, K)).data(), x.data(), kDof, 1e-9);

    // KDL has no rotor inertia: its mass matrix is D less the armatures. A mismatch only warns
    // (KDL is timed, not trusted); the generated code is what must be right.
    Kdl& kdl = *b.kdl;
    M6 Dk = D;
    for (int i = 0; i < kDof; ++i) Dk[static_cast<std::size_t>(i * kDof + i)] -= m.links[static_cast<std::size_t>(i)].armature;
    if (kdl.dynparam.JntToMass(s.kq[k], kdl.M) >= 0) {
      M6 got;
      for (int i = 0; i < kDof; ++i)
        for (int j = 0; j < kDof; ++j) got[static_cast<std::size_t>(i * kDof + j)] = kdl.M(static_cast<unsigned>(i), static_cast<unsigned>(j));
      expect("KDL JntToMass vs D - armature", k, Dk.data(), got.data(), kMat, 1e-9, true);
    }
    auto kdl_vec = [&] {
      D6 v;
      for (int i = 0; i < kDof; ++i) v[static_cast<std::size_t>(i)] = kdl.out(static_cast<unsigned>(i));
      return v;
    };
    if (kdl.dynparam.JntToCoriolis(s.kq[k], s.kqd[k], kdl.out) >= 0)
      expect("KDL JntToCoriolis vs h", k, h.data(), kdl_vec().data(), kDof, 1e-9, true);
    if (kdl.dynparam.JntToGravity(s.kq[k], kdl.out) >= 0)
      expect("KDL JntToGravity vs g", k, g.data(), kdl_vec().data(), kDof, 1e-9, true);
  }
  return expect.bad;
}

}  // namespace dyngen_bench
