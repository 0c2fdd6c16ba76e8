// NaN, +-inf and singular configurations (issue #13), against the README's policy ("NaN, inf and
// singular D" under "Using the generated code"): the generated functions of the PUMA-600, of a
// URDF arm (skew_arm) and of the PUMA-600 with massless wrist links (tests/data/singular), double
// and float, and the interpreted runtime.
//
// Which outputs a non-finite input reaches is measured, not listed: an output entry depends on an
// input when moving that input alone moves it (three moves, bit for bit). The policy is that a
// NaN in an input makes NaN every entry that depends on it, and leaves every other entry bit for
// bit as it was or NaN (an expression may carry the input in terms that cancel), never another
// number; +-inf makes the dependent entries inf or NaN, the others likewise; the forward
// dynamics' status is the first pivot whose leading block of D is not finite (0 for qd, qdd and
// tau, on which D does not depend); nothing traps.
#include <gtest/gtest.h>

#include <Eigen/Cholesky>
#include <cmath>
#include <cstring>
#include <limits>
#include <string>
#include <vector>

#include "dyngen/bias_forces.hpp"
#include "dyngen/composite_rigid_body.hpp"
#include "dyngen/forward_dynamics.hpp"
#include "dyngen/forward_dynamics_derivatives.hpp"
#include "dyngen/inverse_dynamics_derivatives.hpp"
#include "dyngen/inverse_inertia_matrix.hpp"
#include "dyngen/robot_file.hpp"
#include "dyngen/urdf_file.hpp"
#include "family_functions.hpp"
#include "puma600_dynamics.h"
#include "puma600_massless_wrist_dynamics.h"
#include "skew_arm_dynamics.h"
#include "test_support.hpp"

namespace dyngen_test {
namespace {

template <class T> struct Family {
  std::string name;
  int n;
  family_functions::FamilyFunctions<T> fn;
};

template <class T> Family<T> puma600_family();
template <> Family<double> puma600_family() {
  return {"puma600", 6, {puma600_improved_newton_euler_tau, puma600_inertia_matrix, puma600_inverse_inertia_matrix,
          puma600_coriolis_centrifugal, puma600_coriolis_matrix, puma600_gravity, puma600_forward_dynamics,
          puma600_inverse_dynamics_derivatives, puma600_forward_dynamics_derivatives}};
}
template <> Family<float> puma600_family() {
  return {"puma600 float", 6, {puma600_improved_newton_euler_tau_f, puma600_inertia_matrix_f,
          puma600_inverse_inertia_matrix_f, puma600_coriolis_centrifugal_f, puma600_coriolis_matrix_f, puma600_gravity_f,
          puma600_forward_dynamics_f, puma600_inverse_dynamics_derivatives_f, puma600_forward_dynamics_derivatives_f}};
}
template <class T> Family<T> skew_arm_family();
template <> Family<double> skew_arm_family() {
  return {"skew_arm", SKEW_ARM_DOF, {skew_arm_improved_newton_euler_tau, skew_arm_inertia_matrix,
          skew_arm_inverse_inertia_matrix, skew_arm_coriolis_centrifugal, skew_arm_coriolis_matrix, skew_arm_gravity,
          skew_arm_forward_dynamics, skew_arm_inverse_dynamics_derivatives, skew_arm_forward_dynamics_derivatives}};
}
template <> Family<float> skew_arm_family() {
  return {"skew_arm float", SKEW_ARM_DOF, {skew_arm_improved_newton_euler_tau_f, skew_arm_inertia_matrix_f,
          skew_arm_inverse_inertia_matrix_f, skew_arm_coriolis_centrifugal_f, skew_arm_coriolis_matrix_f, skew_arm_gravity_f,
          skew_arm_forward_dynamics_f, skew_arm_inverse_dynamics_derivatives_f, skew_arm_forward_dynamics_derivatives_f}};
}

RobotDescription skew_arm_robot() {
  dyngen::UrdfOptions o;  // as tests/CMakeLists.txt generates it
  o.locks = {{"side_joint", 0.7}};
  o.gravity = std::array<double, 3>{1.5, -2.0, -9.5};
  return dyngen::load_robot(std::string(DYNGEN_TEST_DATA) + "/urdf/skew_arm.urdf", o).robot;
}

// Every output of the family at one input, flattened, and the two statuses.
struct Outputs {
  std::vector<double> entries;
  std::vector<std::string> names;
  int status = -1, status_derivatives = -1;
};

enum Input { kQ, kQd, kQdd, kTau };
constexpr const char* kInputNames[] = {"q", "qd", "qdd", "tau"};

template <class T> Outputs evaluate(const Family<T>& family, const std::array<std::vector<double>, 4>& x) {
  const auto n = static_cast<std::size_t>(family.n);
  const family_functions::FamilyFunctions<T>& f = family.fn;
  std::array<std::vector<T>, 4> in;
  for (int k = 0; k < 4; ++k) in[k].assign(x[k].begin(), x[k].end());
  const T *q = in[kQ].data(), *qd = in[kQd].data(), *qdd = in[kQdd].data(), *tau = in[kTau].data();
  Outputs o;
  auto add = [&](const char* what, const std::vector<T>& v) {
    for (std::size_t i = 0; i < v.size(); ++i) {
      o.entries.push_back(static_cast<double>(v[i]));
      o.names.push_back(std::string(what) + "[" + std::to_string(i) + "]");
    }
  };
  std::vector<T> a(n), b(n * n), c(n * n), d(n * n);
  f.tau(q, qd, qdd, a.data());
  add("tau", a);
  f.inertia_matrix(q, b.data());
  add("D", b);
  f.inverse_inertia_matrix(q, b.data());
  add("Dinv", b);
  f.coriolis_centrifugal(q, qd, a.data());
  add("h", a);
  f.coriolis_matrix(q, qd, b.data());
  add("C", b);
  f.gravity(q, a.data());
  add("g", a);
  o.status = f.forward_dynamics(q, qd, tau, a.data());
  add("qdd", a);
  if (f.inverse_dynamics_derivatives) {
    f.inverse_dynamics_derivatives(q, qd, qdd, b.data(), c.data());
    add("dtau_dq", b);
    add("dtau_dqd", c);
  }
  o.status_derivatives = f.forward_dynamics_derivatives(q, qd, tau, b.data(), c.data(), d.data());
  add("dqdd_dq", b);
  add("dqdd_dqd", c);
  add("dqdd_dtau", d);
  return o;
}

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

std::array<std::vector<double>, 4> regular_state(const RobotDescription& r, std::mt19937& rng) {
  const State s = random_state(r, rng);
  const Model m = model_of(r);
  const Vec tau = dyngen::improved_newton_euler(m, s.q, s.qd, s.qdd);
  auto v = [](const Vec& x) { return std::vector<double>(x.data(), x.data() + x.size()); };
  return {v(s.q), v(s.qd), v(s.qdd), v(tau)};
}

// D's entry (a, b) of a flattened output set, 0-based.
std::size_t d_entry(int n, int a, int b) { return static_cast<std::size_t>(n + a * n + b); }

/// NaN, +inf and -inf in each input of each joint, at `states` regular states.
template <class T> void expect_policy(const Family<T>& f, const RobotDescription& robot, int states) {
  SCOPED_TRACE(f.name);
  Seeded seeded(1414u);
  const int n = f.n;
  ASSERT_EQ(n, robot.dof());
  int nan_entries = 0, untouched_entries = 0, cancelled_entries = 0, nonzero_statuses = 0;
  for (int k = 0; k < states; ++k) {
    const auto x = regular_state(robot, seeded.rng);
    const Outputs base = evaluate(f, x);
    ASSERT_EQ(base.status, 0) << "a regular state";
    for (double e : base.entries) ASSERT_TRUE(std::isfinite(e));
    for (int input = kQ; input <= kTau; ++input)
      for (int j = 0; j < n; ++j) {
        SCOPED_TRACE(std::string(kInputNames[input]) + "[" + std::to_string(j) + "], state " + std::to_string(k));
        // What depends on x_j: moved three times, bit for bit.
        std::vector<bool> depends(base.entries.size(), false);
        for (double step : {0.1, -0.37, 1.3}) {
          auto moved = x;
          moved[static_cast<std::size_t>(input)][static_cast<std::size_t>(j)] += step;
          const Outputs m = evaluate(f, moved);
          for (std::size_t e = 0; e < depends.size(); ++e) depends[e] = depends[e] || !same_bits(m.entries[e], base.entries[e]);
        }
        for (double bad : {std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity(),
                           -std::numeric_limits<double>::infinity()}) {
          auto poisoned = x;
          poisoned[static_cast<std::size_t>(input)][static_cast<std::size_t>(j)] = bad;
          const Outputs o = evaluate(f, poisoned);
          for (std::size_t e = 0; e < depends.size(); ++e) {
            if (depends[e]) {
              if (std::isnan(bad)) {
                ASSERT_TRUE(std::isnan(o.entries[e])) << o.names[e] << " = " << o.entries[e] << " with " << bad;
                ++nan_entries;
              } else {
                ASSERT_FALSE(std::isfinite(o.entries[e])) << o.names[e] << " = " << o.entries[e] << " with " << bad;
              }
            } else if (same_bits(o.entries[e], base.entries[e])) {
              ++untouched_entries;
            } else {
              // An expression may carry the input in terms that cancel (the PUMA-600's C_22
              // has q_2 in terms whose sum does not change with it): NaN then, never another number.
              ASSERT_TRUE(std::isnan(o.entries[e]))
                  << o.names[e] << " does not depend on the input but is " << o.entries[e] << " with " << bad
                  << ", not " << base.entries[e] << " or NaN";
              ++cancelled_entries;
            }
          }
          // The status: the first pivot d_p whose leading p x p block of D is not finite.
          int want_status = 0;
          for (int p = 0; p < n && want_status == 0; ++p)
            for (int a = 0; a <= p && want_status == 0; ++a)
              if (!std::isfinite(o.entries[d_entry(n, a, p)])) want_status = p + 1;
          ASSERT_EQ(o.status, want_status) << "forward dynamics' status with " << bad;
          ASSERT_EQ(o.status_derivatives, want_status) << "forward dynamics derivatives' status with " << bad;
          if (input != kQ) {
            ASSERT_EQ(o.status, 0) << "D depends on q only";
          }
          nonzero_statuses += o.status != 0;
        }
      }
  }
  std::printf("[ nonfinite] %-16s %d dependent entries NaN, %d others untouched, %d others NaN, %d non-zero statuses\n",
              f.name.c_str(), nan_entries, untouched_entries, cancelled_entries, nonzero_statuses);
  // The test sees both kinds of entry and of status (else it could not fail).
  EXPECT_GT(nan_entries, 0);
  EXPECT_GT(untouched_entries, 0);
  EXPECT_GT(nonzero_statuses, 0);
}

TEST(NonFinite, Puma600GeneratedDouble) { expect_policy(puma600_family<double>(), puma600(), 3); }
TEST(NonFinite, Puma600GeneratedFloat) { expect_policy(puma600_family<float>(), puma600(), 3); }
TEST(NonFinite, SkewArmUrdfGeneratedDouble) { expect_policy(skew_arm_family<double>(), skew_arm_robot(), 3); }
TEST(NonFinite, SkewArmUrdfGeneratedFloat) { expect_policy(skew_arm_family<float>(), skew_arm_robot(), 3); }

// The interpreted runtime: the templates multiply by the model's zeros and ones too, so a NaN
// reaches at least the entries it reaches in the generated code (0 * NaN is NaN); nothing throws.
TEST(NonFinite, InterpretedRuntimeIsNaNWhereTheGeneratedCodeIs) {
  Seeded seeded(1415u);
  const RobotDescription r = puma600();
  const Model m = model_of(r);
  const Family<double> f = puma600_family<double>();
  for (int input = kQ; input <= kTau; ++input)
    for (int j = 0; j < 6; ++j) {
      auto x = regular_state(r, seeded.rng);
      x[static_cast<std::size_t>(input)][static_cast<std::size_t>(j)] = std::numeric_limits<double>::quiet_NaN();
      SCOPED_TRACE(std::string(kInputNames[input]) + "[" + std::to_string(j) + "]");
      const Outputs g = evaluate(f, x);
      const Vec q = Eigen::Map<const Vec>(x[kQ].data(), 6), qd = Eigen::Map<const Vec>(x[kQd].data(), 6),
                qdd = Eigen::Map<const Vec>(x[kQdd].data(), 6), tau = Eigen::Map<const Vec>(x[kTau].data(), 6);
      Outputs i;
      auto add = [&](const auto& M) {
        for (int a = 0; a < M.rows(); ++a)
          for (int b = 0; b < M.cols(); ++b) i.entries.push_back(M(a, b));
      };
      ASSERT_NO_THROW({
        add(dyngen::improved_newton_euler(m, q, qd, qdd));
        add(dyngen::composite_rigid_body_inertia(m, q));
        add(dyngen::inverse_inertia_matrix(m, q));
        add(dyngen::coriolis_centrifugal_newton_euler(m, q, qd));
        add(dyngen::coriolis_matrix_newton_euler(m, q, qd));
        add(dyngen::gravity_newton_euler(m, q));
        add(dyngen::forward_dynamics(m, q, qd, tau));
        const auto id = dyngen::inverse_dynamics_derivatives(m, q, qd, qdd);
        add(id.dtau_dq);
        add(id.dtau_dqd);
        const auto fd = dyngen::forward_dynamics_derivatives(m, q, qd, tau);
        add(fd.dqdd_dq);
        add(fd.dqdd_dqd);
        add(fd.dqdd_dtau);
      });
      ASSERT_EQ(i.entries.size(), g.entries.size());
      for (std::size_t e = 0; e < g.entries.size(); ++e)
        if (std::isnan(g.entries[e])) {
          EXPECT_TRUE(std::isnan(i.entries[e])) << g.names[e];
        }
    }
}

// ---------------------------------------------------------------------------------------------
// Singular configurations of the PUMA-600: kinematic singularities, where D stays positive
// definite and everything is finite with status 0.

/// The wrist centre (the origin of frame 4, where axes 4, 5 and 6 meet: d5 = d6 = a4 = a5 = 0),
/// by test_support.hpp's independent kinematics.
Eigen::Vector3d wrist_centre(const Vec& q) { return forward_kinematics(puma600(), q).link[3].p; }

/// det of d(wrist centre)/d(q1, q2, q3), by central differences.
double position_jacobian_det(const Vec& q) {
  Eigen::Matrix3d J;
  for (int j = 0; j < 3; ++j) {
    Vec plus = q, minus = q;
    plus[j] += 1e-6;
    minus[j] -= 1e-6;
    J.col(j) = (wrist_centre(plus) - wrist_centre(minus)) / 2e-6;
  }
  return J.determinant();
}

/// A root in [lo, hi] of det as a function of q[j] (the others fixed), by bisection of a sign change.
double singular_angle(Vec q, int j, double lo, double hi) {
  auto f = [&](double v) {
    q[j] = v;
    return position_jacobian_det(q);
  };
  double flo = f(lo);
  EXPECT_LT(flo * f(hi), 0.0) << "no sign change of det J in [" << lo << ", " << hi << "] of q" << j + 1;
  for (int it = 0; it < 60; ++it) {
    const double mid = 0.5 * (lo + hi), fm = f(mid);
    if ((fm < 0) == (flo < 0)) lo = mid, flo = fm;
    else hi = mid;
  }
  return 0.5 * (lo + hi);
}

/// The roots of det over q[j] in [-pi, pi]: sign changes in 1 degree steps, bisected.
std::vector<double> singular_angles(const Vec& q0, int j) {
  Vec q = q0;
  std::vector<double> roots;
  double previous = NAN, at = -std::numbers::pi;
  for (double v = -std::numbers::pi; v <= std::numbers::pi; v += std::numbers::pi / 180) {
    q[j] = v;
    const double d = position_jacobian_det(q);
    if (!std::isnan(previous) && (d < 0) != (previous < 0)) roots.push_back(singular_angle(q0, j, at, v));
    previous = d, at = v;
  }
  return roots;
}

/// The elbow: a q3 where det vanishes whatever q2 (the forearm stretched or folded back); the
/// other roots in q3 are the shoulder's, which move with q2.
double elbow_angle(const Vec& q) {
  for (double root : singular_angles(q, 2)) {
    Vec moved = q;
    moved[2] = root;
    moved[1] += 0.5;
    if (std::abs(position_jacobian_det(moved)) < 1e-9) return root;
  }
  ADD_FAILURE() << "no elbow singularity at q = " << format_vector(q);
  return 0;
}

/// The shoulder: the first q2 where det vanishes (the wrist centre above the shoulder, in the
/// arm's plane).
double shoulder_angle(const Vec& q) {
  const std::vector<double> roots = singular_angles(q, 1);
  if (roots.empty()) ADD_FAILURE() << "no shoulder singularity at q = " << format_vector(q);
  return roots.empty() ? 0.0 : roots.front();
}

// At a configuration: tau finite and the interpreted one, D symmetric positive definite, the
// forward dynamics' status 0 and FD(tau(qdd)) = qdd, double and float.
void expect_regular_dynamics(const Vec& q, std::mt19937& rng, const std::string& what) {
  SCOPED_TRACE(what + " at q = " + format_vector(q));
  const RobotDescription r = puma600();
  const Model m = model_of(r);
  State s = random_state(r, rng);
  s.q = q;
  double tau[6], D[36], qdd[6];
  float qf[6], qdf[6], qddf[6], tauf[6], Df[36], out_f[6];
  puma600_improved_newton_euler_tau(s.q.data(), s.qd.data(), s.qdd.data(), tau);
  const Vec tau_v = Eigen::Map<const Vec>(tau, 6);
  for (int i = 0; i < 6; ++i) ASSERT_TRUE(std::isfinite(tau[i]));
  EXPECT_TRUE(vectors_near(dyngen::improved_newton_euler(m, s.q, s.qd, s.qdd), tau_v, 1e-10));
  puma600_inertia_matrix(s.q.data(), D);
  Mat Dm(6, 6);
  for (int i = 0; i < 36; ++i) Dm(i / 6, i % 6) = D[i];
  EXPECT_LE((Dm - Dm.transpose()).cwiseAbs().maxCoeff(), 1e-14 * Dm.cwiseAbs().maxCoeff()) << "D symmetric";
  const Vec pivots = dyngen::ldlt(Dm).d;
  for (int i = 0; i < 6; ++i) EXPECT_GT(pivots[i], 1e-6 * Dm(i, i)) << "pivot " << i + 1 << " of D:\n" << Dm;
  EXPECT_EQ(Eigen::LLT<Eigen::MatrixXd>(Dm).info(), Eigen::Success) << "D positive definite";
  ASSERT_EQ(puma600_forward_dynamics(s.q.data(), s.qd.data(), tau, qdd), 0);
  EXPECT_TRUE(vectors_near(s.qdd, Eigen::Map<const Vec>(qdd, 6), 1e-9)) << "FD(tau(qdd)) = qdd";
  for (int i = 0; i < 6; ++i) qf[i] = static_cast<float>(s.q[i]), qdf[i] = static_cast<float>(s.qd[i]),
                              qddf[i] = static_cast<float>(s.qdd[i]);
  puma600_improved_newton_euler_tau_f(qf, qdf, qddf, tauf);
  puma600_inertia_matrix_f(qf, Df);
  for (int i = 0; i < 6; ++i) ASSERT_TRUE(std::isfinite(tauf[i]));
  for (int i = 0; i < 36; ++i) ASSERT_TRUE(std::isfinite(Df[i]));
  EXPECT_EQ(puma600_forward_dynamics_f(qf, qdf, tauf, out_f), 0) << "float status";
  for (int i = 0; i < 6; ++i) EXPECT_TRUE(std::isfinite(out_f[i]));
}

TEST(Singular, Puma600WristShoulderAndElbowSingularitiesKeepDPositiveDefinite) {
  Seeded seeded(1416u);
  std::uniform_real_distribution<double> angle(-std::numbers::pi, std::numbers::pi);
  int configurations = 0;
  for (int k = 0; k < 10; ++k) {
    Vec q(6);
    for (int i = 0; i < 6; ++i) q[i] = angle(seeded.rng);
    const double scale = std::abs(position_jacobian_det(q));
    Vec elbow = q;
    elbow[2] = elbow_angle(q);
    EXPECT_LT(std::abs(position_jacobian_det(elbow)), 1e-8 * std::max(scale, 1e-3)) << "elbow";
    Vec shoulder = q;
    shoulder[1] = shoulder_angle(q);
    EXPECT_LT(std::abs(position_jacobian_det(shoulder)), 1e-8 * std::max(scale, 1e-3)) << "shoulder";
    // Wrist: q5 = 0, axes 4 and 6 in line.
    Vec wrist = q;
    wrist[4] = 0.0;
    for (const auto& [name, c] : {std::pair{"elbow", elbow}, {"shoulder", shoulder}, {"wrist", wrist}}) {
      expect_regular_dynamics(c, seeded.rng, name);
      ++configurations;
    }
    Vec shoulder_wrist = shoulder, elbow_wrist = elbow;
    shoulder_wrist[4] = elbow_wrist[4] = 0.0;
    expect_regular_dynamics(shoulder_wrist, seeded.rng, "shoulder and wrist");
    expect_regular_dynamics(elbow_wrist, seeded.rng, "elbow and wrist");
    configurations += 2;
    if (HasFailure()) return;
  }
  EXPECT_EQ(configurations, 50);
}

// The PUMA-600 with massless wrist links (tests/data/singular): at q5 = 0, D is singular, and the
// policy is the README's: tau finite, D finite, symmetric and positive semidefinite with its last
// pivot at rounding level, status 6 (double and float), the outputs finite, inf or NaN.
TEST(Singular, MasslessWristAtQ5ZeroHasStatus6AndFiniteTorques) {
  Seeded seeded(1417u);
  const RobotDescription r =
      dyngen::load_robot_file(std::string(DYNGEN_TEST_DATA) + "/singular/puma600_massless_wrist.toml").robot;
  const Model m = model_of(r);
  double largest_inverse = 0;
  int nonfinite_inverse = 0;
  for (int k = 0; k < 50; ++k) {
    State s = random_state(r, seeded.rng);
    s.q[4] = 0.0;
    SCOPED_TRACE(describe(r, s, k));
    double tau[6], D[36], Dinv[36], qdd[6], a[36], b[36], c[36];
    float qf[6], qdf[6], tauf[6], qddf[6], af[36], bf[36], cf[36];
    puma600_massless_wrist_improved_newton_euler_tau(s.q.data(), s.qd.data(), s.qdd.data(), tau);
    for (int i = 0; i < 6; ++i) ASSERT_TRUE(std::isfinite(tau[i]));
    EXPECT_TRUE(vectors_near(dyngen::improved_newton_euler(m, s.q, s.qd, s.qdd), Eigen::Map<const Vec>(tau, 6), 1e-10));
    puma600_massless_wrist_inertia_matrix(s.q.data(), D);
    Mat Dm(6, 6);
    for (int i = 0; i < 36; ++i) Dm(i / 6, i % 6) = D[i];
    for (int i = 0; i < 36; ++i) ASSERT_TRUE(std::isfinite(D[i]));
    EXPECT_LE((Dm - Dm.transpose()).cwiseAbs().maxCoeff(), 1e-14 * Dm.cwiseAbs().maxCoeff()) << "D symmetric";
    const Vec pivots = dyngen::ldlt(Dm).d;
    for (int i = 0; i < 5; ++i) EXPECT_GT(pivots[i], 1e-6 * Dm(i, i)) << "pivot " << i + 1;
    EXPECT_LE(std::abs(pivots[5]), 1e-12 * Dm(5, 5)) << "pivot 6 vanishes (to rounding)";
    EXPECT_EQ(puma600_massless_wrist_forward_dynamics(s.q.data(), s.qd.data(), tau, qdd), 6);
    EXPECT_EQ(puma600_massless_wrist_forward_dynamics_derivatives(s.q.data(), s.qd.data(), tau, a, b, c), 6);
    for (int i = 0; i < 6; ++i) qf[i] = static_cast<float>(s.q[i]), qdf[i] = static_cast<float>(s.qd[i]),
                                tauf[i] = static_cast<float>(tau[i]);
    EXPECT_EQ(puma600_massless_wrist_forward_dynamics_f(qf, qdf, tauf, qddf), 6);
    EXPECT_EQ(puma600_massless_wrist_forward_dynamics_derivatives_f(qf, qdf, tauf, af, bf, cf), 6);
    // D^-1 divides by the vanishing pivot without a status: entries inf, NaN, or of the order of
    // 1 / (rounding) where the pivot came out a rounding error rather than 0.
    puma600_massless_wrist_inverse_inertia_matrix(s.q.data(), Dinv);
    double largest = 0;
    for (int i = 0; i < 36; ++i) {
      largest = std::max(largest, std::isfinite(Dinv[i]) ? std::abs(Dinv[i]) : INFINITY);
      if (!std::isfinite(Dinv[i])) {
        ++nonfinite_inverse;
      } else {
        largest_inverse = std::max(largest_inverse, std::abs(Dinv[i]));
      }
    }
    EXPECT_GT(largest, 1e12) << "D^-1 at a singular D";
  }
  std::printf("[ singular ] D^-1 at q5 = 0: %d of %d entries inf or NaN, the largest finite |entry| %.3g\n",
              nonfinite_inverse, 50 * 36, largest_inverse);
}

}  // namespace
}  // namespace dyngen_test
