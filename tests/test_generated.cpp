// The generated code is the interpreted code: every generated function of every arm in
// robots/ against the templated formulation it came from, at seeded random states.
#include <gtest/gtest.h>

#include <random>

#include <Eigen/SVD>

#include "dyngen/coriolis_matrix.hpp"
#include "dyngen/forward_dynamics.hpp"
#include "dyngen/regressor.hpp"
#include "dyngen/formulations.hpp"
#include "dyngen/urdf_file.hpp"
#include "generated_registry.hpp"
#include "generated_support.hpp"

namespace {

using dyngen::JointVector;
using Vec = JointVector<double>;
using namespace generated_support;

constexpr int kStates = 1000;
constexpr double kGeneratedTolerance = 1e-10;  // relative to max(1, |tau|)
// Float against double, relative to the output row's full scale over the states (Output in
// generated_support.hpp), so that a 1% error in the smallest wrist entry fails. The largest seen
// over every arm is printed by each test ("worst"); each bound is about ten times that.
// Seen: 4.7e-7 (tau_f, tau_sc_f), 7.7e-7 (tau_p_f), 6.2e-7 (the Lagrange-Euler terms of the UR5),
// 1.5e-5 (forward dynamics of the Panda, through D^-1, whose condition number amplifies rounding).
constexpr double kFloatTau = 1e-5;
constexpr double kFloatSolve = 1e-4;

double scaled_error(double got, double want) { return std::abs(got - want) / std::max(1.0, std::abs(want)); }


class Generated : public ::testing::TestWithParam<std::size_t> {
 protected:
  Arm arm() const { return load(generated_arms()[GetParam()]); }
};

TEST_P(Generated, EveryTauFunctionEqualsItsInterpretedFormulation) {
  const Arm a = arm();
  const int n = a.robot.dof();
  std::mt19937 rng(20261213);
  for (int k = 0; k < kStates; ++k) {
    const State s = random_state(a.robot, rng);
    for (std::size_t f = 0; f < dyngen::kFormulations.size(); ++f) {
      const Vec want = dyngen::inverse_dynamics(dyngen::kFormulations[f], a.model, s.q, s.qd, s.qdd);
      std::vector<double> got(static_cast<std::size_t>(n));
      a.generated->d.tau[f](s.q.data(), s.qd.data(), s.qdd.data(), got.data());
      for (int i = 0; i < n; ++i)
        ASSERT_LT(scaled_error(got[static_cast<std::size_t>(i)], want[i]), kGeneratedTolerance)
            << a.robot.name << " " << dyngen::name(dyngen::kFormulations[f]) << " joint " << i + 1 << " state " << k
            << ": generated " << got[static_cast<std::size_t>(i)] << ", interpreted " << want[i];
    }
  }
}

TEST_P(Generated, PrecomputedSinCosEntryPointsEqualTheQEntryPoints) {
  const Arm a = arm();
  const int n = a.robot.dof();
  const auto un = static_cast<std::size_t>(n);
  std::mt19937 rng(5);
  std::vector<Output> sc_float;
  for (dyngen::Formulation f : dyngen::kFormulations)
    sc_float.push_back({std::string(dyngen::name(f)) + " tau_sc_f", n, 1, {}, {}});
  for (int k = 0; k < kStates; ++k) {
    const State st = random_state(a.robot, rng);
    std::vector<double> s(un), c(un, 0.0);
    std::vector<float> sf(un), cf(un);
    for (std::size_t i = 0; i < un; ++i) {
      const bool revolute = a.robot.links[i].joint == dyngen::JointType::revolute;
      s[i] = revolute ? std::sin(st.q[static_cast<int>(i)]) : st.q[static_cast<int>(i)];  // prismatic: s carries q
      c[i] = revolute ? std::cos(st.q[static_cast<int>(i)]) : 0.0;
      sf[i] = static_cast<float>(s[i]);
      cf[i] = static_cast<float>(c[i]);
    }
    const auto qf = as<float>(st.q), qdf = as<float>(st.qd), qddf = as<float>(st.qdd);
    for (std::size_t f = 0; f < dyngen::kFormulations.size(); ++f) {
      std::vector<double> by_q(un), by_sc(un);
      std::vector<float> by_q_f(un), by_sc_f(un);
      a.generated->d.tau[f](st.q.data(), st.qd.data(), st.qdd.data(), by_q.data());
      a.generated->d.tau_sc[f](s.data(), c.data(), st.qd.data(), st.qdd.data(), by_sc.data());
      a.generated->f.tau[f](qf.data(), qdf.data(), qddf.data(), by_q_f.data());
      a.generated->f.tau_sc[f](sf.data(), cf.data(), qdf.data(), qddf.data(), by_sc_f.data());
      for (std::size_t i = 0; i < un; ++i)
        ASSERT_LT(scaled_error(by_sc[i], by_q[i]), 1e-13) << a.robot.name << " " << dyngen::name(dyngen::kFormulations[f]);
      // The float _sc against the double one: the float _sc and the float q entry point differ by
      // the rounding of sin and cos alone, which this would not see.
      sc_float[f].add(widen(by_sc_f), by_sc);
    }
  }
  for (const Output& o : sc_float) expect_within(o, kFloatTau, a.robot.name);
}

TEST_P(Generated, FloatTwinsAgreeWithDouble) {
  const Arm a = arm();
  const int n = a.robot.dof();
  std::mt19937 rng(7);
  std::vector<Output> tau_float;
  for (dyngen::Formulation f : dyngen::kFormulations)
    tau_float.push_back({std::string(dyngen::name(f)) + " tau_f", n, 1, {}, {}});
  for (int k = 0; k < kStates; ++k) {
    const State s = random_state(a.robot, rng);
    const auto qf = as<float>(s.q), qdf = as<float>(s.qd), qddf = as<float>(s.qdd);
    // The double function on the float inputs, so that only the arithmetic differs.
    const auto q = widen(qf), qd = widen(qdf), qdd = widen(qddf);
    for (std::size_t f = 0; f < dyngen::kFormulations.size(); ++f) {
      std::vector<double> d(static_cast<std::size_t>(n));
      std::vector<float> fl(static_cast<std::size_t>(n));
      a.generated->d.tau[f](q.data(), qd.data(), qdd.data(), d.data());
      a.generated->f.tau[f](qf.data(), qdf.data(), qddf.data(), fl.data());
      tau_float[f].add(widen(fl), d);
    }
  }
  for (const Output& o : tau_float) expect_within(o, kFloatTau, a.robot.name);
}

TEST_P(Generated, LagrangeEulerTermsMatchInterpretedAndRecombineToTau) {
  const Arm a = arm();
  const int n = a.robot.dof();
  const auto un = static_cast<std::size_t>(n);
  std::mt19937 rng(11);
  for (int k = 0; k < kStates; ++k) {
    const State s = random_state(a.robot, rng);
    std::vector<double> D(un * un), h(un), g(un), tau(un);
    a.generated->d.lagrange_euler_inertia_matrix(s.q.data(), D.data());
    a.generated->d.lagrange_euler_coriolis_centrifugal(s.q.data(), s.qd.data(), h.data());
    a.generated->d.lagrange_euler_gravity(s.q.data(), g.data());
    a.generated->d.tau[0](s.q.data(), s.qd.data(), s.qdd.data(), tau.data());
    const auto D_want = dyngen::inertia_matrix(a.model, s.q);
    const Vec h_want = dyngen::coriolis_centrifugal(a.model, s.q, s.qd);
    const Vec g_want = dyngen::gravity_loading(a.model, s.q);
    for (int i = 0; i < n; ++i) {
      const auto ui = static_cast<std::size_t>(i);
      double recombined = h[ui] + g[ui] + a.model.link(i + 1).friction(s.qd[i]);
      for (int j = 0; j < n; ++j) {
        const double Dij = D[ui * un + static_cast<std::size_t>(j)];
        ASSERT_LT(scaled_error(Dij, D_want(i, j)), kGeneratedTolerance) << a.robot.name << " D" << i + 1 << j + 1;
        recombined += Dij * s.qdd[j];
      }
      ASSERT_LT(scaled_error(h[ui], h_want[i]), kGeneratedTolerance) << a.robot.name << " h" << i + 1;
      ASSERT_LT(scaled_error(g[ui], g_want[i]), kGeneratedTolerance) << a.robot.name << " g" << i + 1;
      ASSERT_LT(scaled_error(recombined, tau[ui]), kGeneratedTolerance) << a.robot.name << " joint " << i + 1;
    }
  }
}

TEST_P(Generated, CoriolisMatrixMatchesInterpretedMultipliesQdToHAndHasAFloatTwin) {
  const Arm a = arm();
  const int n = a.robot.dof();
  const auto un = static_cast<std::size_t>(n);
  std::mt19937 rng(17);
  Output C_float{"Lagrange-Euler C float", n, n, {}, {}};
  for (int k = 0; k < kStates; ++k) {
    const State s = random_state(a.robot, rng);
    std::vector<double> C(un * un), h(un), C_at_float(un * un);
    std::vector<float> Cf(un * un);
    a.generated->d.lagrange_euler_coriolis_matrix(s.q.data(), s.qd.data(), C.data());
    a.generated->d.lagrange_euler_coriolis_centrifugal(s.q.data(), s.qd.data(), h.data());
    const auto qf = as<float>(s.q), qdf = as<float>(s.qd);
    a.generated->f.lagrange_euler_coriolis_matrix(qf.data(), qdf.data(), Cf.data());
    a.generated->d.lagrange_euler_coriolis_matrix(widen(qf).data(), widen(qdf).data(), C_at_float.data());
    C_float.add(widen(Cf), C_at_float);
    const auto C_want = dyngen::coriolis_matrix(a.model, s.q, s.qd);
    for (int i = 0; i < n; ++i) {
      const auto ui = static_cast<std::size_t>(i);
      double C_qd = 0;
      for (int j = 0; j < n; ++j) {
        const std::size_t ij = ui * un + static_cast<std::size_t>(j);
        ASSERT_LT(scaled_error(C[ij], C_want(i, j)), kGeneratedTolerance) << a.robot.name << " C" << i + 1 << j + 1;
        C_qd += C[ij] * s.qd[j];
      }
      ASSERT_LT(scaled_error(C_qd, h[ui]), kGeneratedTolerance) << a.robot.name << " (C qd)" << i + 1;
    }
  }
  expect_within(C_float, kFloatTau, a.robot.name);
}

TEST_P(Generated, LagrangeEulerFloatTermsAgreeWithDouble) {
  const Arm a = arm();
  const auto un = static_cast<std::size_t>(a.robot.dof());
  std::mt19937 rng(13);
  const int n = a.robot.dof();
  Output D_float{"Lagrange-Euler D float", n, n, {}, {}}, h_float{"Lagrange-Euler h float", n, 1, {}, {}},
      g_float{"Lagrange-Euler g float", n, 1, {}, {}};
  for (int k = 0; k < kStates; ++k) {
    const State s = random_state(a.robot, rng);
    const auto qf = as<float>(s.q), qdf = as<float>(s.qd);
    const auto q = widen(qf), qd = widen(qdf);
    std::vector<double> D(un * un), h(un), g(un);
    std::vector<float> Df(un * un), hf(un), gf(un);
    a.generated->d.lagrange_euler_inertia_matrix(q.data(), D.data());
    a.generated->f.lagrange_euler_inertia_matrix(qf.data(), Df.data());
    a.generated->d.lagrange_euler_coriolis_centrifugal(q.data(), qd.data(), h.data());
    a.generated->f.lagrange_euler_coriolis_centrifugal(qf.data(), qdf.data(), hf.data());
    a.generated->d.lagrange_euler_gravity(q.data(), g.data());
    a.generated->f.lagrange_euler_gravity(qf.data(), gf.data());
    D_float.add(widen(Df), D);
    h_float.add(widen(hf), h);
    g_float.add(widen(gf), g);
  }
  for (const Output* o : {&D_float, &h_float, &g_float}) expect_within(*o, kFloatTau, a.robot.name);
}

// ---- issue #6: forward dynamics, the regressor and base parameters, runtime parameters ----

TEST_P(Generated, ForwardDynamicsInvertsTheTorquesAndMatchesInterpreted) {
  const Arm a = arm();
  const int n = a.robot.dof();
  const auto un = static_cast<std::size_t>(n);
  std::mt19937 rng(6);
  Output qdd_float{"forward_dynamics float", n, 1, {}, {}};
  for (int k = 0; k < 300; ++k) {
    const State s = random_state(a.robot, rng);
    std::vector<double> tau(un), qdd(un);
    a.generated->d.tau[4](s.q.data(), s.qd.data(), s.qdd.data(), tau.data());
    a.generated->d.forward_dynamics(s.q.data(), s.qd.data(), tau.data(), qdd.data());
    const Vec want = dyngen::forward_dynamics(a.model, s.q, s.qd, Vec(Eigen::Map<const Vec>(tau.data(), n)));
    for (int i = 0; i < n; ++i) {
      const auto u = static_cast<std::size_t>(i);
      ASSERT_LT(scaled_error(qdd[u], s.qdd[i]), 1e-8) << a.robot.name << " forward(tau(qdd)) joint " << i + 1;
      ASSERT_LT(scaled_error(qdd[u], want[i]), 1e-8) << a.robot.name << " generated vs interpreted joint " << i + 1;
    }
    const auto qf = as<float>(s.q), qdf = as<float>(s.qd), tauf = as<float>(Eigen::Map<const Vec>(tau.data(), n));
    std::vector<float> qddf(un);
    std::vector<double> qdd_at_float(un);
    a.generated->f.forward_dynamics(qf.data(), qdf.data(), tauf.data(), qddf.data());
    a.generated->d.forward_dynamics(widen(qf).data(), widen(qdf).data(), widen(tauf).data(), qdd_at_float.data());
    qdd_float.add(widen(qddf), qdd_at_float);
  }
  expect_within(qdd_float, kFloatSolve, a.robot.name);
}

TEST_P(Generated, RegressorTimesTheFilesParametersIsTau) {
  const Arm a = arm();
  const int n = a.robot.dof(), p = a.generated->parameters;
  ASSERT_EQ(p, dyngen::kParametersPerLink * n);
  std::vector<double> pi(static_cast<std::size_t>(p));
  a.generated->d.parameters(pi.data());
  const dyngen::ParameterVector<double> own = dyngen::parameter_vector(a.model);
  for (int k = 0; k < p; ++k)
    ASSERT_NEAR(pi[static_cast<std::size_t>(k)], own[k], 1e-12 * std::max(1.0, std::abs(own[k]))) << dyngen::parameter_name(k);
  std::mt19937 rng(7);
  for (int k = 0; k < 300; ++k) {
    State s = random_state(a.robot, rng);
    if (k % 3 == 0) s.qd[k % n] = 0;  // Coulomb friction: nothing at rest
    std::vector<double> Y(static_cast<std::size_t>(n * p)), tau(static_cast<std::size_t>(n));
    a.generated->d.regressor(s.q.data(), s.qd.data(), s.qdd.data(), Y.data());
    a.generated->d.tau[4](s.q.data(), s.qd.data(), s.qdd.data(), tau.data());
    const dyngen::RegressorMatrix<double> want = dyngen::regressor(a.model, s.q, s.qd, s.qdd);
    for (int i = 0; i < n; ++i) {
      double Ypi = 0;
      for (int j = 0; j < p; ++j) {
        const double y = Y[static_cast<std::size_t>(i * p + j)];
        ASSERT_LT(scaled_error(y, want(i, j)), kGeneratedTolerance) << a.robot.name << " Y" << i + 1 << "," << dyngen::parameter_name(j);
        Ypi += y * pi[static_cast<std::size_t>(j)];
      }
      ASSERT_LT(scaled_error(Ypi, tau[static_cast<std::size_t>(i)]), 1e-9) << a.robot.name << " (Y pi - tau) joint " << i + 1;
    }
  }
}

TEST_P(Generated, BaseRegressorHasFullRankAndGivesTauWithTheBaseParameters) {
  const Arm a = arm();
  const int n = a.robot.dof(), p = a.generated->parameters, r = a.generated->base_parameters;
  ASSERT_GT(r, 0);
  ASSERT_LE(r, p);
  std::mt19937 rng(8);
  std::uniform_real_distribution<double> u(-1, 1);
  // Any pi, physical or not: tau is linear in it. The runtime-parameter torques say what tau is.
  std::vector<double> pi(static_cast<std::size_t>(p)), piB(static_cast<std::size_t>(r));
  const int states = 3 * r / n + 4;
  Eigen::MatrixXd stacked(states * n, r);
  for (int k = 0; k < states; ++k) {
    State s = random_state(a.robot, rng);
    // Joints at rest now and then: only there does Coulomb friction (fc+ + fc- = 1 while moving)
    // differ from a constant torque, such as gravity along a prismatic axis.
    if (k % 2 == 0) s.qd[(k / 2) % n] = 0;
    for (double& x : pi) x = u(rng);
    a.generated->d.base_parameters(pi.data(), piB.data());
    std::vector<double> YB(static_cast<std::size_t>(n * r)), tau(static_cast<std::size_t>(n));
    a.generated->d.base_regressor(s.q.data(), s.qd.data(), s.qdd.data(), YB.data());
    a.generated->d.tau_p[4](pi.data(), s.q.data(), s.qd.data(), s.qdd.data(), tau.data());
    for (int i = 0; i < n; ++i) {
      double YBpiB = 0;
      for (int b = 0; b < r; ++b) {
        YBpiB += YB[static_cast<std::size_t>(i * r + b)] * piB[static_cast<std::size_t>(b)];
        stacked(k * n + i, b) = YB[static_cast<std::size_t>(i * r + b)];
      }
      // K is rounded to 10 digits (base_parameters.hpp), and random pi cancel: 1e-7, not 1e-10.
      ASSERT_LT(scaled_error(YBpiB, tau[static_cast<std::size_t>(i)]), 1e-7) << a.robot.name << " joint " << i + 1;
    }
  }
  for (int b = 0; b < r; ++b) stacked.col(b).normalize();
  const Eigen::VectorXd sv = Eigen::JacobiSVD<Eigen::MatrixXd>(stacked).singularValues();
  EXPECT_GT(sv(r - 1) / sv(0), 1e-8) << a.robot.name << ": the base regressor is rank-deficient";
}

TEST_P(Generated, RuntimeParametersGiveTheBakedTorquesAndFollowNewParameters) {
  const Arm a = arm();
  const int n = a.robot.dof(), p = a.generated->parameters;
  const auto un = static_cast<std::size_t>(n);
  std::vector<double> pi(static_cast<std::size_t>(p));
  a.generated->d.parameters(pi.data());
  // A payload-like change: every link 30% heavier, its friction and rotor inertia too.
  std::vector<double> heavier(pi);
  for (double& x : heavier) x *= 1.3;
  dyngen::ParameterVector<double> heavier_v(p);
  for (int k = 0; k < p; ++k) heavier_v[k] = heavier[static_cast<std::size_t>(k)];
  const dyngen::Model<double> heavier_model = dyngen::with_parameters(a.model, heavier_v);
  // A point mass of 2 kg held off the last link's origin: a physical pi, so D stays definite.
  std::vector<double> payload(pi);
  const double m = 2, r[3] = {0.03, -0.02, 0.05}, rr = r[0] * r[0] + r[1] * r[1] + r[2] * r[2];
  const std::size_t last = static_cast<std::size_t>(dyngen::kParametersPerLink * (n - 1));
  payload[last] += m;
  for (std::size_t c = 0; c < 3; ++c) payload[last + 1 + c] += m * r[c];
  const std::size_t inertia[3][3] = {{dyngen::kIxx, dyngen::kIxy, dyngen::kIxz},
                                   {dyngen::kIxy, dyngen::kIyy, dyngen::kIyz},
                                   {dyngen::kIxz, dyngen::kIyz, dyngen::kIzz}};
  for (std::size_t i = 0; i < 3; ++i)
    for (std::size_t j = i; j < 3; ++j) payload[last + inertia[i][j]] += m * ((i == j ? rr : 0) - r[i] * r[j]);
  dyngen::ParameterVector<double> payload_v(p);
  for (int j = 0; j < p; ++j) payload_v[j] = payload[static_cast<std::size_t>(j)];
  const dyngen::Model<double> payload_model = dyngen::with_parameters(a.model, payload_v);
  std::uniform_real_distribution<double> u(-1, 1);
  std::mt19937 rng(9);
  std::vector<Output> tau_p_float;
  for (dyngen::Formulation f : dyngen::kFormulations)
    tau_p_float.push_back({std::string(dyngen::name(f)) + " tau_p_f", n, 1, {}, {}});
  for (int k = 0; k < 300; ++k) {
    const State s = random_state(a.robot, rng);
    for (std::size_t f = 0; f < dyngen::kFormulations.size(); ++f) {
      if (!a.generated->d.tau_p[f]) continue;
      std::vector<double> baked(un), runtime(un), moved(un);
      a.generated->d.tau[f](s.q.data(), s.qd.data(), s.qdd.data(), baked.data());
      a.generated->d.tau_p[f](pi.data(), s.q.data(), s.qd.data(), s.qdd.data(), runtime.data());
      a.generated->d.tau_p[f](heavier.data(), s.q.data(), s.qd.data(), s.qdd.data(), moved.data());
      const Vec want = dyngen::inverse_dynamics(dyngen::kFormulations[f], heavier_model, s.q, s.qd, s.qdd);
      for (std::size_t i = 0; i < un; ++i) {
        ASSERT_LT(scaled_error(runtime[i], baked[i]), kGeneratedTolerance)
            << a.robot.name << " " << dyngen::name(dyngen::kFormulations[f]) << " joint " << i + 1;
        ASSERT_LT(scaled_error(moved[i], want[static_cast<int>(i)]), kGeneratedTolerance)
            << a.robot.name << " " << dyngen::name(dyngen::kFormulations[f]) << " heavier, joint " << i + 1;
      }
      const std::vector<float> pf(pi.begin(), pi.end());
      const auto qf = as<float>(s.q), qdf = as<float>(s.qd), qddf = as<float>(s.qdd);
      std::vector<float> runtime_f(un);
      std::vector<double> runtime_at_float(un);
      a.generated->f.tau_p[f](pf.data(), qf.data(), qdf.data(), qddf.data(), runtime_f.data());
      a.generated->d.tau_p[f](widen(pf).data(), widen(qf).data(), widen(qdf).data(), widen(qddf).data(),
                              runtime_at_float.data());
      tau_p_float[f].add(widen(runtime_f), runtime_at_float);
    }
    // Any pi, each entry on its own: a wrong index, or a constant left baked in, shows.
    std::vector<double> any(static_cast<std::size_t>(p));
    for (double& x : any) x = u(rng);
    dyngen::ParameterVector<double> any_v(p);
    for (int j = 0; j < p; ++j) any_v[j] = any[static_cast<std::size_t>(j)];
    const dyngen::Model<double> any_model = dyngen::with_parameters(a.model, any_v);
    for (std::size_t f = 0; f < dyngen::kFormulations.size(); ++f) {
      if (!a.generated->d.tau_p[f]) continue;
      std::vector<double> got(un);
      a.generated->d.tau_p[f](any.data(), s.q.data(), s.qd.data(), s.qdd.data(), got.data());
      const Vec want = dyngen::inverse_dynamics(dyngen::kFormulations[f], any_model, s.q, s.qd, s.qdd);
      for (std::size_t i = 0; i < un; ++i)
        ASSERT_LT(scaled_error(got[i], want[static_cast<int>(i)]), kGeneratedTolerance)
            << a.robot.name << " " << dyngen::name(dyngen::kFormulations[f]) << " random pi, joint " << i + 1;
    }
    std::vector<double> tau(un), qdd(un), qdd_p(un);
    a.generated->d.tau[4](s.q.data(), s.qd.data(), s.qdd.data(), tau.data());
    a.generated->d.forward_dynamics(s.q.data(), s.qd.data(), tau.data(), qdd.data());
    a.generated->d.forward_dynamics_p(pi.data(), s.q.data(), s.qd.data(), tau.data(), qdd_p.data());
    for (std::size_t i = 0; i < un; ++i) ASSERT_LT(scaled_error(qdd_p[i], qdd[i]), 1e-8) << a.robot.name << " qdd";
    a.generated->d.forward_dynamics_p(payload.data(), s.q.data(), s.qd.data(), tau.data(), qdd_p.data());
    const Vec want = dyngen::forward_dynamics(payload_model, s.q, s.qd, Vec(Eigen::Map<const Vec>(tau.data(), n)));
    for (std::size_t i = 0; i < un; ++i)
      ASSERT_LT(scaled_error(qdd_p[i], want[static_cast<int>(i)]), 1e-8) << a.robot.name << " qdd with a payload";
  }
  for (std::size_t f = 0; f < dyngen::kFormulations.size(); ++f)
    if (a.generated->d.tau_p[f]) expect_within(tau_p_float[f], kFloatTau, a.robot.name);
}

INSTANTIATE_TEST_SUITE_P(EveryArm, Generated, ::testing::Range<std::size_t>(0, generated_arms().size()),
                         [](const ::testing::TestParamInfo<std::size_t>& info) {
                           return generated_arms()[info.param].name;
                         });

}  // namespace
