// Issue #14: the generated improved N-E torques and forward dynamics with --trig builtin (the
// sincos kernel of runtime/include/dyngen/sincos.hpp) against --trig libm and against the
// interpreted templates, in double and float, for the PUMA-600 and an arm with modified DH and
// prismatic joints (generated as <arm>_libm and <arm>_builtin: tests/CMakeLists.txt).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <string>
#include <vector>

#include "dyngen/forward_dynamics.hpp"
#include "dyngen/formulations.hpp"
#include "dyngen/robot_file.hpp"
#include "mdh_prismatic_builtin_dynamics.h"
#include "mdh_prismatic_libm_dynamics.h"
#include "puma600_builtin_dynamics.h"
#include "puma600_libm_dynamics.h"
#ifdef DYNGEN_TRIG_FMA
#include "puma600_builtin_fma_dynamics.h"
#endif
#include "test_support.hpp"

namespace {

using Vec = dyngen::JointVector<double>;
template <class T> using Tau = void (*)(const T*, const T*, const T*, T*);
template <class T> using Forward = int (*)(const T*, const T*, const T*, T*);

struct TrigArm {
  const char* name;
  const char* file;  // relative to the repository
  Tau<double> tau_libm, tau_builtin;
  Tau<float> tau_libm_f, tau_builtin_f;
  Forward<double> fd_libm, fd_builtin;
  Forward<float> fd_libm_f, fd_builtin_f;
};

const TrigArm kArms[] = {
    {"puma600", "robots/puma600.toml", puma600_libm_improved_newton_euler_tau, puma600_builtin_improved_newton_euler_tau,
     puma600_libm_improved_newton_euler_tau_f, puma600_builtin_improved_newton_euler_tau_f, puma600_libm_forward_dynamics,
     puma600_builtin_forward_dynamics, puma600_libm_forward_dynamics_f, puma600_builtin_forward_dynamics_f},
    {"mdh_prismatic", "tests/data/arms/mdh_prismatic.toml", mdh_prismatic_libm_improved_newton_euler_tau,
     mdh_prismatic_builtin_improved_newton_euler_tau, mdh_prismatic_libm_improved_newton_euler_tau_f,
     mdh_prismatic_builtin_improved_newton_euler_tau_f, mdh_prismatic_libm_forward_dynamics,
     mdh_prismatic_builtin_forward_dynamics, mdh_prismatic_libm_forward_dynamics_f,
     mdh_prismatic_builtin_forward_dynamics_f},
};

// The tolerances of the other generated-code tests: double to 1e-10 of max(1, |x|), float to 1e-4.
constexpr double kDouble = 1e-10, kFloat = 1e-4;

// max |a - b| / max(1, max |a|); NaN or inf in b counts as infinitely far.
template <class T> double relative(const std::vector<double>& a, const std::vector<T>& b) {
  double scale = 1, err = 0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    scale = std::max(scale, std::abs(a[i]));
    const double d = std::abs(a[i] - static_cast<double>(b[i]));
    err = std::isfinite(static_cast<double>(b[i])) ? std::max(err, d) : INFINITY;
  }
  return err / scale;
}

template <class T> std::vector<T> as(const Vec& v) { return std::vector<T>(v.data(), v.data() + v.size()); }

struct Outputs {
  std::vector<double> tau_libm, tau_builtin, qdd_libm, qdd_builtin;
  std::vector<float> tau_libm_f, tau_builtin_f, qdd_libm_f, qdd_builtin_f;
};

// Both variants at one state, in double and float; qdd from the interpreted torques.
Outputs evaluate(const TrigArm& a, const Vec& q, const Vec& qd, const Vec& qdd, const Vec& tau) {
  const std::size_t n = static_cast<std::size_t>(q.size());
  Outputs o{std::vector<double>(n), std::vector<double>(n), std::vector<double>(n), std::vector<double>(n),
            std::vector<float>(n), std::vector<float>(n), std::vector<float>(n), std::vector<float>(n)};
  a.tau_libm(q.data(), qd.data(), qdd.data(), o.tau_libm.data());
  a.tau_builtin(q.data(), qd.data(), qdd.data(), o.tau_builtin.data());
  EXPECT_EQ(a.fd_libm(q.data(), qd.data(), tau.data(), o.qdd_libm.data()), 0);
  EXPECT_EQ(a.fd_builtin(q.data(), qd.data(), tau.data(), o.qdd_builtin.data()), 0);
  const auto qf = as<float>(q), qdf = as<float>(qd), qddf = as<float>(qdd), tauf = as<float>(tau);
  a.tau_libm_f(qf.data(), qdf.data(), qddf.data(), o.tau_libm_f.data());
  a.tau_builtin_f(qf.data(), qdf.data(), qddf.data(), o.tau_builtin_f.data());
  EXPECT_EQ(a.fd_libm_f(qf.data(), qdf.data(), tauf.data(), o.qdd_libm_f.data()), 0);
  EXPECT_EQ(a.fd_builtin_f(qf.data(), qdf.data(), tauf.data(), o.qdd_builtin_f.data()), 0);
  return o;
}

// 1000 states with q in [-pi, pi], then 200 with revolute angles up to 1e4 rad, where the
// kernel's range reduction does real work: there float is held to float libm only, since q
// itself, rounded to float, moves the torques by more than 1e-4.
TEST(GeneratedTrig, BuiltinAgreesWithLibmAndTheInterpretedTemplates) {
  dyngen_test::Seeded seeded(1414);
  std::uniform_real_distribution<double> far(-1e4, 1e4);
  for (const TrigArm& a : kArms) {
    const dyngen::RobotDescription r = dyngen::load_robot_file(std::string(DYNGEN_SOURCE_DIR) + "/" + a.file).robot;
    const dyngen::Model<double> m = dyngen::build_model<double>(r);
    double worst[6] = {};
    for (int k = 0; k < 1200; ++k) {
      dyngen_test::State s = dyngen_test::random_state(r, seeded.rng);
      const bool wide = k >= 1000;
      if (wide)
        for (int i = 0; i < r.dof(); ++i)
          if (r.links[static_cast<std::size_t>(i)].joint == dyngen::JointType::revolute) s.q[i] = far(seeded.rng);
      const Vec tau = dyngen::improved_newton_euler(m, s.q, s.qd, s.qdd);
      const std::vector<double> tau_ref = as<double>(tau), qdd_ref = as<double>(s.qdd);
      const Outputs o = evaluate(a, s.q, s.qd, s.qdd, tau);
      const std::string where = std::string(a.name) + " state " + std::to_string(k) + " q " + dyngen_test::format_vector(s.q);
      const double float_vs_libm = relative(std::vector<double>(o.tau_libm_f.begin(), o.tau_libm_f.end()), o.tau_builtin_f);
      const double e[6] = {relative(tau_ref, o.tau_builtin), relative(o.tau_libm, o.tau_builtin),
                           relative(qdd_ref, o.qdd_builtin), wide ? float_vs_libm : relative(tau_ref, o.tau_builtin_f),
                           float_vs_libm, wide ? 0.0 : relative(qdd_ref, o.qdd_builtin_f)};
      const double bound[6] = {kDouble, kDouble, kDouble, kFloat, kFloat, kFloat};
      const char* what[6] = {"double builtin tau vs interpreted", "double builtin tau vs libm",
                             "double builtin forward dynamics vs interpreted", "float builtin tau vs double",
                             "float builtin tau vs float libm", "float builtin forward dynamics vs interpreted"};
      for (int j = 0; j < 6; ++j) {
        EXPECT_LE(e[j], bound[j]) << what[j] << ", " << where;
        worst[j] = std::max(worst[j], e[j]);
      }
    }
    std::printf("%s: worst relative differences: tau %.2g (interpreted) %.2g (libm), forward dynamics %.2g; "
                "float tau %.2g (double) %.2g (float libm), forward dynamics %.2g\n",
                a.name, worst[0], worst[1], worst[2], worst[3], worst[4], worst[5]);
  }
}

// The comparison can fail: libm's torques a hair away in q are outside the double tolerance.
TEST(GeneratedTrig, TheComparisonSeesASmallDifference) {
  const TrigArm& a = kArms[0];
  const int n = 6;
  Vec q(n), qd(n), qdd(n), q2(n);
  for (int i = 0; i < n; ++i) q[i] = 0.3 + 0.1 * i, qd[i] = 0.5 - 0.2 * i, qdd[i] = 1.0 - 0.3 * i;
  q2 = q;
  q2[1] += 1e-8;
  std::vector<double> t1(n), t2(n);
  a.tau_builtin(q.data(), qd.data(), qdd.data(), t1.data());
  a.tau_libm(q2.data(), qd.data(), qdd.data(), t2.data());
  EXPECT_GT(relative(t2, t1), kDouble);
}

// Beyond the kernel's range (1e6 rad in double, 1.25e4 in float) builtin falls back to libm.
TEST(GeneratedTrig, BeyondTheKernelsRangeBuiltinIsLibm) {
  const TrigArm& a = kArms[0];
  const int n = 6;
  std::vector<double> q(n, 2e6), qd(n, 0.5), qdd(n, -1.0), t1(n), t2(n);
  a.tau_libm(q.data(), qd.data(), qdd.data(), t1.data());
  a.tau_builtin(q.data(), qd.data(), qdd.data(), t2.data());
  EXPECT_LE(relative(t1, t2), 1e-13);
  std::vector<float> qf(n, 2e4f), qdf(n, 0.5f), qddf(n, -1.0f), f1(n), f2(n);
  a.tau_libm_f(qf.data(), qdf.data(), qddf.data(), f1.data());
  a.tau_builtin_f(qf.data(), qdf.data(), qddf.data(), f2.data());
  EXPECT_LE(relative(std::vector<double>(f1.begin(), f1.end()), f2), 1e-6);
}

// The kernel's FMA reduction in generated code (the same builtin text compiled with -mfma,
// tests/CMakeLists.txt): within the tolerances of the exact reduction's code, against libm and
// the interpreted templates, and not bit-identical to it on every state (else -mfma did not
// reach the kernel and this test would see the exact reduction twice).
TEST(GeneratedTrig, TheFusedMultiplyAddReductionAgreesToo) {
#ifndef DYNGEN_TRIG_FMA
  GTEST_SKIP() << "not built: the compiler has no -mfma or the target is not x86-64";
#else
  if (!__builtin_cpu_supports("fma")) GTEST_SKIP() << "this CPU has no FMA";
  dyngen_test::Seeded seeded(1415);
  const dyngen::RobotDescription r = dyngen::load_robot_file(std::string(DYNGEN_SOURCE_DIR) + "/robots/puma600.toml").robot;
  const dyngen::Model<double> m = dyngen::build_model<double>(r);
  const std::size_t n = 6;
  int differing = 0;
  for (int k = 0; k < 1000; ++k) {
    const dyngen_test::State s = dyngen_test::random_state(r, seeded.rng);
    const Vec tau = dyngen::improved_newton_euler(m, s.q, s.qd, s.qdd);
    std::vector<double> t_exact(n), t_fma(n), t_libm(n), qdd_fma(n);
    puma600_builtin_improved_newton_euler_tau(s.q.data(), s.qd.data(), s.qdd.data(), t_exact.data());
    puma600_builtin_fma_improved_newton_euler_tau(s.q.data(), s.qd.data(), s.qdd.data(), t_fma.data());
    puma600_libm_improved_newton_euler_tau(s.q.data(), s.qd.data(), s.qdd.data(), t_libm.data());
    EXPECT_EQ(puma600_builtin_fma_forward_dynamics(s.q.data(), s.qd.data(), tau.data(), qdd_fma.data()), 0);
    const auto qf = as<float>(s.q), qdf = as<float>(s.qd), qddf = as<float>(s.qdd);
    std::vector<float> f_fma(n), f_libm(n);
    puma600_builtin_fma_improved_newton_euler_tau_f(qf.data(), qdf.data(), qddf.data(), f_fma.data());
    puma600_libm_improved_newton_euler_tau_f(qf.data(), qdf.data(), qddf.data(), f_libm.data());
    const std::string where = "state " + std::to_string(k);
    EXPECT_LE(relative(as<double>(tau), t_fma), kDouble) << "FMA builtin tau vs interpreted, " << where;
    EXPECT_LE(relative(t_libm, t_fma), kDouble) << "FMA builtin tau vs libm, " << where;
    EXPECT_LE(relative(as<double>(s.qdd), qdd_fma), kDouble) << "FMA builtin forward dynamics, " << where;
    EXPECT_LE(relative(std::vector<double>(f_libm.begin(), f_libm.end()), f_fma), kFloat) << "float, " << where;
    differing += t_exact != t_fma;
  }
  std::printf("FMA reduction: %d of 1000 states not bit-identical to the exact reduction's torques\n", differing);
  EXPECT_GT(differing, 0);
#endif
}

}  // namespace
