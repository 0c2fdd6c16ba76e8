// The generated dynamics family (issue #11) of every arm in the registry against its interpreted
// templates, and against the identities that tie the family together: D qdd + h + g + friction
// = tau, D D^-1 = I, FD(tau(qdd)) = qdd, C qd = h; the float twins against double with a
// tolerance per output row, scaled to that row's full scale over the states, so that a 1% error
// in the smallest wrist entry fails.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <functional>
#include <random>

#include "dyngen/bias_forces.hpp"
#include "dyngen/composite_rigid_body.hpp"
#include "dyngen/forward_dynamics_derivatives.hpp"
#include "dyngen/inverse_dynamics_derivatives.hpp"
#include "dyngen/inverse_inertia_matrix.hpp"
#include "dyngen/parameters.hpp"
#include "generated_support.hpp"
#ifdef DYNGEN_RUNTIME_FAMILY_PUMA600
#include "puma600_dynamics_p.h"
#endif
#ifdef DYNGEN_RUNTIME_FAMILY_MDH_PRISMATIC
#include "mdh_prismatic_dynamics_p.h"
#endif

namespace {

using namespace generated_support;
using Mat = dyngen::JointMatrix<double>;

constexpr int kStates = 1000;
// Generated double against interpreted, relative to the row's scale; the largest seen is 4e-14
// (through D^-1, the Panda), 7e-12 where an output is zero but for rounding (h of one joint).
constexpr double kGenerated = 1e-10;
// Float against double, relative to the row's full scale: the largest seen over every arm is
// 1.0e-6 (dtau_dq, prismatic_first), and 1.6e-5 through D^-1 (forward dynamics, the Panda),
// whose condition number amplifies float rounding. Each bound is about ten times that: a 1% error
// fails in every entry above 1e-3 (1e-2 through D^-1) of its row's largest, which holds for the
// wrist's diagonal entries and torques (D_66 is the largest of D's row 6).
constexpr double kFloat = 1e-5;
constexpr double kFloatSolve = 1e-4;

std::vector<double> flat(const Vec& v) { return {v.data(), v.data() + v.size()}; }
std::vector<double> flat(const Mat& M) {
  std::vector<double> out;
  for (int i = 0; i < M.rows(); ++i)
    for (int j = 0; j < M.cols(); ++j) out.push_back(M(i, j));
  return out;
}
Mat matrix(const std::vector<double>& v, int n) {
  Mat M(n, n);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) M(i, j) = v[static_cast<std::size_t>(i * n + j)];
  return M;
}
Vec vec(const std::vector<double>& v) { return Eigen::Map<const Vec>(v.data(), static_cast<Eigen::Index>(v.size())); }

class GeneratedFamily : public ::testing::TestWithParam<std::size_t> {
 protected:
  Arm arm() const { return load(generated_arms()[GetParam()]); }
};

// Generated double = interpreted template, and the identities, at kStates states.
TEST_P(GeneratedFamily, EqualsInterpretedAndHoldsTheIdentities) {
  const Arm a = arm();
  const int n = a.robot.dof();
  const auto un = static_cast<std::size_t>(n), nn = un * un;
  const auto& g = a.generated->d;
  std::mt19937 rng(11);
  Output D{"D", n, n, {}, {}}, Dinv{"Dinv", n, n, {}, {}}, h{"h", n, 1, {}, {}}, grav{"g", n, 1, {}, {}},
      C{"C", n, n, {}, {}}, qdd{"forward_dynamics", n, 1, {}, {}}, dq{"dtau_dq", n, n, {}, {}},
      dqd{"dtau_dqd", n, n, {}, {}}, fq{"dqdd_dq", n, n, {}, {}}, fqd{"dqdd_dqd", n, n, {}, {}},
      ftau{"dqdd_dtau", n, n, {}, {}};
  Output tau_sum{"D qdd + h + g + friction vs tau", n, 1, {}, {}}, identity{"D Dinv vs I", n, n, {}, {}},
      inverts{"FD(tau(qdd)) vs qdd", n, 1, {}, {}}, Cqd{"C qd vs h", n, 1, {}, {}},
      le_D{"D vs Lagrange-Euler D", n, n, {}, {}};
  for (int k = 0; k < kStates; ++k) {
    const State s = random_state(a.robot, rng);
    std::vector<double> vD(nn), vDinv(nn), vh(un), vg(un), vC(nn), vtau(un), vqdd(un), vdq(nn), vdqd(nn), vfq(nn),
        vfqd(nn), vftau(nn), vleD(nn);
    g.inertia_matrix(s.q.data(), vD.data());
    g.inverse_inertia_matrix(s.q.data(), vDinv.data());
    g.coriolis_centrifugal(s.q.data(), s.qd.data(), vh.data());
    g.gravity(s.q.data(), vg.data());
    g.coriolis_matrix(s.q.data(), s.qd.data(), vC.data());
    g.tau[4](s.q.data(), s.qd.data(), s.qdd.data(), vtau.data());
    ASSERT_EQ(g.forward_dynamics(s.q.data(), s.qd.data(), vtau.data(), vqdd.data()), 0) << a.robot.name;
    g.inverse_dynamics_derivatives(s.q.data(), s.qd.data(), s.qdd.data(), vdq.data(), vdqd.data());
    ASSERT_EQ(g.forward_dynamics_derivatives(s.q.data(), s.qd.data(), vtau.data(), vfq.data(), vfqd.data(), vftau.data()), 0);
    g.lagrange_euler_inertia_matrix(s.q.data(), vleD.data());

    const Vec tau = vec(vtau);
    D.add(vD, flat(dyngen::composite_rigid_body_inertia(a.model, s.q)));
    Dinv.add(vDinv, flat(dyngen::inverse_inertia_matrix(a.model, s.q)));
    h.add(vh, flat(dyngen::coriolis_centrifugal_newton_euler(a.model, s.q, s.qd)));
    grav.add(vg, flat(dyngen::gravity_newton_euler(a.model, s.q)));
    C.add(vC, flat(dyngen::coriolis_matrix_newton_euler(a.model, s.q, s.qd)));
    qdd.add(vqdd, flat(dyngen::forward_dynamics(a.model, s.q, s.qd, tau)));
    const auto id = dyngen::inverse_dynamics_derivatives(a.model, s.q, s.qd, s.qdd);
    dq.add(vdq, flat(id.dtau_dq));
    dqd.add(vdqd, flat(id.dtau_dqd));
    const auto fd = dyngen::forward_dynamics_derivatives(a.model, s.q, s.qd, tau);
    fq.add(vfq, flat(fd.dqdd_dq));
    fqd.add(vfqd, flat(fd.dqdd_dqd));
    ftau.add(vftau, flat(fd.dqdd_dtau));

    Vec friction(n);
    for (int i = 1; i <= n; ++i) friction[i - 1] = a.model.link(i).friction(s.qd[i - 1]);
    tau_sum.add(flat(Vec(matrix(vD, n) * s.qdd + vec(vh) + vec(vg) + friction)), vtau);
    identity.add(flat(Mat(matrix(vD, n) * matrix(vDinv, n))), flat(Mat(Mat::Identity(n, n))));
    inverts.add(vqdd, flat(s.qdd));
    Cqd.add(flat(Vec(matrix(vC, n) * s.qd)), vh);
    le_D.add(vD, vleD);
  }
  for (const Output* o : {&D, &h, &grav, &C, &dq, &dqd, &tau_sum, &Cqd, &le_D}) expect_within(*o, kGenerated, a.robot.name);
  // Through D^-1, whose condition number amplifies rounding.
  for (const Output* o : {&Dinv, &qdd, &fq, &fqd, &ftau, &identity, &inverts}) expect_within(*o, kGenerated, a.robot.name);
}

// The float twins against the double functions, per row.
TEST_P(GeneratedFamily, FloatTwinsAgreeWithDoublePerRow) {
  const Arm a = arm();
  const int n = a.robot.dof();
  const auto un = static_cast<std::size_t>(n), nn = un * un;
  const auto& g = a.generated->d;
  const auto& f = a.generated->f;
  std::mt19937 rng(12);
  Output D{"D float", n, n, {}, {}}, Dinv{"Dinv float", n, n, {}, {}}, h{"h float", n, 1, {}, {}},
      grav{"g float", n, 1, {}, {}}, C{"C float", n, n, {}, {}}, qdd{"forward_dynamics float", n, 1, {}, {}},
      dq{"dtau_dq float", n, n, {}, {}}, dqd{"dtau_dqd float", n, n, {}, {}}, fq{"dqdd_dq float", n, n, {}, {}},
      fqd{"dqdd_dqd float", n, n, {}, {}}, ftau{"dqdd_dtau float", n, n, {}, {}};
  for (int k = 0; k < kStates; ++k) {
    const State s = random_state(a.robot, rng);
    std::vector<double> tau(un);
    g.tau[4](s.q.data(), s.qd.data(), s.qdd.data(), tau.data());
    // The double functions run on the float inputs, so that only the arithmetic differs.
    const auto qf = as<float>(s.q), qdf = as<float>(s.qd), qddf = as<float>(s.qdd), tauf = as<float>(vec(tau));
    const auto q = widen(qf), qd = widen(qdf), qdd_in = widen(qddf), tau_in = widen(tauf);
    auto both = [&](Output& o, std::size_t size, const std::function<void(double*)>& dbl, const std::function<void(float*)>& flt) {
      std::vector<double> d(size);
      std::vector<float> fl(size);
      dbl(d.data());
      flt(fl.data());
      o.add(widen(fl), d);
    };
    both(D, nn, [&](double* o) { g.inertia_matrix(q.data(), o); }, [&](float* o) { f.inertia_matrix(qf.data(), o); });
    both(Dinv, nn, [&](double* o) { g.inverse_inertia_matrix(q.data(), o); },
         [&](float* o) { f.inverse_inertia_matrix(qf.data(), o); });
    both(h, un, [&](double* o) { g.coriolis_centrifugal(q.data(), qd.data(), o); },
         [&](float* o) { f.coriolis_centrifugal(qf.data(), qdf.data(), o); });
    both(grav, un, [&](double* o) { g.gravity(q.data(), o); }, [&](float* o) { f.gravity(qf.data(), o); });
    both(C, nn, [&](double* o) { g.coriolis_matrix(q.data(), qd.data(), o); },
         [&](float* o) { f.coriolis_matrix(qf.data(), qdf.data(), o); });
    both(qdd, un, [&](double* o) { EXPECT_EQ(g.forward_dynamics(q.data(), qd.data(), tau_in.data(), o), 0); },
         [&](float* o) { EXPECT_EQ(f.forward_dynamics(qf.data(), qdf.data(), tauf.data(), o), 0); });
    std::vector<double> a1(nn), a2(nn), a3(nn);
    std::vector<float> b1(nn), b2(nn), b3(nn);
    g.inverse_dynamics_derivatives(q.data(), qd.data(), qdd_in.data(), a1.data(), a2.data());
    f.inverse_dynamics_derivatives(qf.data(), qdf.data(), qddf.data(), b1.data(), b2.data());
    dq.add(widen(b1), a1);
    dqd.add(widen(b2), a2);
    EXPECT_EQ(g.forward_dynamics_derivatives(q.data(), qd.data(), tau_in.data(), a1.data(), a2.data(), a3.data()), 0);
    EXPECT_EQ(f.forward_dynamics_derivatives(qf.data(), qdf.data(), tauf.data(), b1.data(), b2.data(), b3.data()), 0);
    fq.add(widen(b1), a1);
    fqd.add(widen(b2), a2);
    ftau.add(widen(b3), a3);
  }
  for (const Output* o : {&D, &h, &grav, &C, &dq, &dqd}) expect_within(*o, kFloat, a.robot.name);
  for (const Output* o : {&Dinv, &qdd, &fq, &fqd, &ftau}) expect_within(*o, kFloatSolve, a.robot.name);
}

// ---- The family with the parameters an argument (--parameters runtime, suffix _p) ----

template <class T> struct RuntimeFamily {
  void (*inertia_matrix)(const T*, const T*, T*);
  void (*inverse_inertia_matrix)(const T*, const T*, T*);
  void (*coriolis_centrifugal)(const T*, const T*, const T*, T*);
  void (*gravity)(const T*, const T*, T*);
  void (*coriolis_matrix)(const T*, const T*, const T*, T*);
  int (*forward_dynamics)(const T*, const T*, const T*, const T*, T*);
  void (*inverse_dynamics_derivatives)(const T*, const T*, const T*, const T*, T*, T*);
  int (*forward_dynamics_derivatives)(const T*, const T*, const T*, const T*, T*, T*, T*);
  void (*inverse_dynamics_derivatives_batch)(size_t, const T*, const T*, const T*, const T*, T*, T*);
};
struct RuntimeFamilyArm {
  std::string name;
  RuntimeFamily<double> d;
  RuntimeFamily<float> f;
};
#define DYNGEN_FAMILY_P(arm, t)                                                                                 \
  {arm##_inertia_matrix_p##t, arm##_inverse_inertia_matrix_p##t, arm##_coriolis_centrifugal_p##t,              \
   arm##_gravity_p##t, arm##_coriolis_matrix_p##t, arm##_forward_dynamics_p##t,                                \
   arm##_inverse_dynamics_derivatives_p##t, arm##_forward_dynamics_derivatives_p##t,                            \
   arm##_inverse_dynamics_derivatives_p_batch##t}

std::vector<RuntimeFamilyArm> runtime_family_arms() {
  std::vector<RuntimeFamilyArm> arms;
#ifdef DYNGEN_RUNTIME_FAMILY_PUMA600
  arms.push_back({"puma600", DYNGEN_FAMILY_P(puma600, ), DYNGEN_FAMILY_P(puma600, _f)});
#endif
#ifdef DYNGEN_RUNTIME_FAMILY_MDH_PRISMATIC
  arms.push_back({"mdh_prismatic", DYNGEN_FAMILY_P(mdh_prismatic, ), DYNGEN_FAMILY_P(mdh_prismatic, _f)});
#endif
  return arms;
}

// Each _p function, given the robot file's pi, is the interpreted template of the robot file's
// model; given another pi (the last link carrying a 2 kg point mass, every other parameter 20%
// larger), the template of that model. The float twins against the double _p per row.
TEST(GeneratedRuntimeFamily, FollowsTheParametersItIsGiven) {
  const std::vector<RuntimeFamilyArm> arms = runtime_family_arms();
  if (arms.size() < 2) {
#ifdef DYNGEN_TEST_ARMS_LIMITED
    GTEST_SKIP() << "DYNGEN_TEST_ARMS leaves out an arm of the runtime-parameter family";
#else
    FAIL() << "the runtime-parameter family of puma600 and mdh_prismatic was not built";
#endif
  }
  for (const RuntimeFamilyArm& rf : arms) {
    const auto it = std::find_if(generated_arms().begin(), generated_arms().end(),
                                 [&](const GeneratedArm& g) { return g.name == rf.name; });
    ASSERT_NE(it, generated_arms().end()) << rf.name;
    const Arm a = load(*it);
    const int n = a.robot.dof();
    const auto un = static_cast<std::size_t>(n), nn = un * un;
    const dyngen::ParameterVector<double> pi0 = dyngen::parameter_vector(a.model);
    dyngen::ParameterVector<double> pi1 = 1.2 * pi0;
    const int last = dyngen::kParametersPerLink * (n - 1);
    const double m = 2, r[3] = {0.03, -0.02, 0.05}, rr = r[0] * r[0] + r[1] * r[1] + r[2] * r[2];
    const int inertia[3][3] = {{dyngen::kIxx, dyngen::kIxy, dyngen::kIxz},
                                   {dyngen::kIxy, dyngen::kIyy, dyngen::kIyz},
                                   {dyngen::kIxz, dyngen::kIyz, dyngen::kIzz}};
    pi1[last] += m;
    for (int c = 0; c < 3; ++c) pi1[last + 1 + c] += m * r[c];
    for (int i = 0; i < 3; ++i)
      for (int j = i; j < 3; ++j) pi1[last + inertia[i][j]] += m * ((i == j ? rr : 0) - r[i] * r[j]);
    std::mt19937 rng(13);
    for (int which = 0; which < 2; ++which) {
      const dyngen::ParameterVector<double>& pi = which == 0 ? pi0 : pi1;
      const dyngen::Model<double> model = dyngen::with_parameters(a.model, pi);
      const std::vector<double> p(pi.data(), pi.data() + pi.size());
      const std::vector<float> pf(p.begin(), p.end());
      const std::string tag = rf.name + (which == 0 ? " (robot file's pi)" : " (other pi)");
      Output D{"D_p", n, n, {}, {}}, Dinv{"Dinv_p", n, n, {}, {}}, h{"h_p", n, 1, {}, {}}, grav{"g_p", n, 1, {}, {}},
          C{"C_p", n, n, {}, {}}, qdd{"forward_dynamics_p", n, 1, {}, {}}, dq{"dtau_dq_p", n, n, {}, {}},
          dqd{"dtau_dqd_p", n, n, {}, {}}, fq{"dqdd_dq_p", n, n, {}, {}}, fqd{"dqdd_dqd_p", n, n, {}, {}},
          ftau{"dqdd_dtau_p", n, n, {}, {}}, Df{"D_p_f", n, n, {}, {}}, hf{"h_p_f", n, 1, {}, {}},
          Cf{"C_p_f", n, n, {}, {}}, dqf{"dtau_dq_p_f", n, n, {}, {}}, qdd_float{"forward_dynamics_p_f", n, 1, {}, {}},
          fqf{"dqdd_dq_p_f", n, n, {}, {}};
      for (int k = 0; k < 300; ++k) {
        const State s = random_state(a.robot, rng);
        const Vec tau = dyngen::improved_newton_euler(model, s.q, s.qd, s.qdd);
        std::vector<double> v1(nn), v2(nn), v3(nn), w(un);
        rf.d.inertia_matrix(p.data(), s.q.data(), v1.data());
        D.add(v1, flat(dyngen::composite_rigid_body_inertia(model, s.q)));
        rf.d.inverse_inertia_matrix(p.data(), s.q.data(), v1.data());
        Dinv.add(v1, flat(dyngen::inverse_inertia_matrix(model, s.q)));
        rf.d.coriolis_centrifugal(p.data(), s.q.data(), s.qd.data(), w.data());
        h.add(w, flat(dyngen::coriolis_centrifugal_newton_euler(model, s.q, s.qd)));
        rf.d.gravity(p.data(), s.q.data(), w.data());
        grav.add(w, flat(dyngen::gravity_newton_euler(model, s.q)));
        rf.d.coriolis_matrix(p.data(), s.q.data(), s.qd.data(), v1.data());
        C.add(v1, flat(dyngen::coriolis_matrix_newton_euler(model, s.q, s.qd)));
        ASSERT_EQ(rf.d.forward_dynamics(p.data(), s.q.data(), s.qd.data(), tau.data(), w.data()), 0) << tag;
        qdd.add(w, flat(s.qdd));
        rf.d.inverse_dynamics_derivatives(p.data(), s.q.data(), s.qd.data(), s.qdd.data(), v1.data(), v2.data());
        const auto id = dyngen::inverse_dynamics_derivatives(model, s.q, s.qd, s.qdd);
        dq.add(v1, flat(id.dtau_dq));
        dqd.add(v2, flat(id.dtau_dqd));
        ASSERT_EQ(rf.d.forward_dynamics_derivatives(p.data(), s.q.data(), s.qd.data(), tau.data(), v1.data(), v2.data(),
                                                    v3.data()), 0) << tag;
        const auto fd = dyngen::forward_dynamics_derivatives(model, s.q, s.qd, tau);
        fq.add(v1, flat(fd.dqdd_dq));
        fqd.add(v2, flat(fd.dqdd_dqd));
        ftau.add(v3, flat(fd.dqdd_dtau));
        // The float twins, on the float inputs, against the double _p on the same inputs.
        const auto qf = as<float>(s.q), qdf = as<float>(s.qd), qddf = as<float>(s.qdd), tauf = as<float>(tau);
        const auto q = widen(qf), qd = widen(qdf), qdd_in = widen(qddf), tau_in = widen(tauf);
        std::vector<float> f1(nn), f2(nn), f3(nn), fw(un);
        rf.d.inertia_matrix(p.data(), q.data(), v1.data());
        rf.f.inertia_matrix(pf.data(), qf.data(), f1.data());
        Df.add(widen(f1), v1);
        rf.d.coriolis_centrifugal(p.data(), q.data(), qd.data(), w.data());
        rf.f.coriolis_centrifugal(pf.data(), qf.data(), qdf.data(), fw.data());
        hf.add(widen(fw), w);
        rf.d.coriolis_matrix(p.data(), q.data(), qd.data(), v1.data());
        rf.f.coriolis_matrix(pf.data(), qf.data(), qdf.data(), f1.data());
        Cf.add(widen(f1), v1);
        rf.d.inverse_dynamics_derivatives(p.data(), q.data(), qd.data(), qdd_in.data(), v1.data(), v2.data());
        rf.f.inverse_dynamics_derivatives(pf.data(), qf.data(), qdf.data(), qddf.data(), f1.data(), f2.data());
        dqf.add(widen(f1), v1);
        EXPECT_EQ(rf.d.forward_dynamics(p.data(), q.data(), qd.data(), tau_in.data(), w.data()), 0);
        EXPECT_EQ(rf.f.forward_dynamics(pf.data(), qf.data(), qdf.data(), tauf.data(), fw.data()), 0);
        qdd_float.add(widen(fw), w);
        EXPECT_EQ(rf.d.forward_dynamics_derivatives(p.data(), q.data(), qd.data(), tau_in.data(), v1.data(), v2.data(),
                                                    v3.data()), 0);
        EXPECT_EQ(rf.f.forward_dynamics_derivatives(pf.data(), qf.data(), qdf.data(), tauf.data(), f1.data(), f2.data(),
                                                    f3.data()), 0);
        fqf.add(widen(f1), v1);
      }
      for (const Output* o : {&D, &h, &grav, &C, &dq, &dqd, &Dinv, &qdd, &fq, &fqd, &ftau})
        expect_within(*o, kGenerated, tag);
      for (const Output* o : {&Df, &hf, &Cf, &dqf}) expect_within(*o, kFloat, tag);
      // With the payload, D of the PUMA-600 is worse conditioned: 7.0e-5 seen in its float
      // forward dynamics (4.1e-6 with the file's pi), hence three times kFloatSolve there.
      for (const Output* o : {&qdd_float, &fqf}) expect_within(*o, which == 0 ? kFloatSolve : 3 * kFloatSolve, tag);
    }
  }
}

// The _p batch of the inverse-dynamics derivatives (the one _p batch that exists only in the full
// runtime-parameter family) against its single call, bit for bit as test_generated_batch.cpp
// holds the others (same statements, same values, no FMA to contract differently), with one pi
// for every state, at counts around a block of 8 states, and nothing written past the rows.
template <class T> void expect_derivatives_batch_is_single(const RuntimeFamily<T>& f, const std::vector<T>& pi, int n,
                                                           const std::string& tag) {
  const auto un = static_cast<std::size_t>(n), nn = un * un;
  std::mt19937 rng(141);
  std::uniform_real_distribution<double> u(-1, 1);
  for (std::size_t count : {std::size_t{0}, std::size_t{1}, std::size_t{7}, std::size_t{8}, std::size_t{9}, std::size_t{37}}) {
    std::vector<T> q(count * un), qd(count * un), qdd(count * un);
    for (std::size_t i = 0; i < count * un; ++i)
      q[i] = static_cast<T>(3.14159 * u(rng)), qd[i] = static_cast<T>(2 * u(rng)), qdd[i] = static_cast<T>(5 * u(rng));
    const T sentinel = static_cast<T>(-1234.5);
    std::vector<T> dq(count * nn + 8, sentinel), dqd(count * nn + 8, sentinel), one(2 * nn);
    f.inverse_dynamics_derivatives_batch(count, pi.data(), q.data(), qd.data(), qdd.data(), dq.data(), dqd.data());
    int bad = 0;
    for (std::size_t k = 0; k < count; ++k) {
      f.inverse_dynamics_derivatives(pi.data(), &q[k * un], &qd[k * un], &qdd[k * un], one.data(), one.data() + nn);
      bad += std::memcmp(one.data(), &dq[k * nn], nn * sizeof(T)) != 0;
      bad += std::memcmp(one.data() + nn, &dqd[k * nn], nn * sizeof(T)) != 0;
    }
    EXPECT_EQ(bad, 0) << tag << " count " << count << ": states whose batch derivatives differ from the single call";
    for (std::size_t i = count * nn; i < count * nn + 8; ++i)
      EXPECT_TRUE(dq[i] == sentinel && dqd[i] == sentinel) << tag << " count " << count << ": written past the rows";
  }
}

TEST(GeneratedRuntimeFamily, DerivativesBatchIsTheSingleCall) {
  const std::vector<RuntimeFamilyArm> arms = runtime_family_arms();
  if (arms.empty()) {
#ifdef DYNGEN_TEST_ARMS_LIMITED
    GTEST_SKIP() << "DYNGEN_TEST_ARMS leaves out the arms of the runtime-parameter family";
#else
    FAIL() << "the runtime-parameter family of puma600 and mdh_prismatic was not built";
#endif
  }
  for (const RuntimeFamilyArm& rf : arms) {
    const auto it = std::find_if(generated_arms().begin(), generated_arms().end(),
                                 [&](const GeneratedArm& g) { return g.name == rf.name; });
    ASSERT_NE(it, generated_arms().end()) << rf.name;
    const Arm a = load(*it);
    const dyngen::ParameterVector<double> pi = 1.1 * dyngen::parameter_vector(a.model);
    const std::vector<double> p(pi.data(), pi.data() + pi.size());
    expect_derivatives_batch_is_single(rf.d, p, a.robot.dof(), rf.name);
    expect_derivatives_batch_is_single(rf.f, std::vector<float>(p.begin(), p.end()), a.robot.dof(), rf.name + " float");
  }
}

INSTANTIATE_TEST_SUITE_P(EveryArm, GeneratedFamily, ::testing::Range<std::size_t>(0, generated_arms().size()),
                         [](const auto& info) { return generated_arms()[info.param].name; });

}  // namespace
