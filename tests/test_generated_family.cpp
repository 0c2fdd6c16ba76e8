// The generated dynamics family (issue #11) of every arm in the registry against its interpreted
// templates, and against the identities that tie the family together: D qdd + h + g + friction
// = tau, D D^-1 = I, FD(tau(qdd)) = qdd, C qd = h; the float twins against double with a
// tolerance per output row, scaled to that row's full scale over the states, so that a 1% error
// in the smallest wrist entry fails.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <random>

#include "dyngen/bias_forces.hpp"
#include "dyngen/composite_rigid_body.hpp"
#include "dyngen/forward_dynamics_derivatives.hpp"
#include "dyngen/inverse_dynamics_derivatives.hpp"
#include "dyngen/inverse_inertia_matrix.hpp"
#include "generated_support.hpp"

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

// One output of one function over many states: rows of `cols` entries each (a vector is a
// column of rows of one entry). Compares got with want row by row, each row scaled by its
// largest |want| over every state, so that a 1% error in a small wrist row (D_66 is 1e-5 of
// D_11 on the PUMA-600) is 1% of its scale.
struct Output {
  std::string name;
  int rows, cols;
  std::vector<std::vector<double>> got, want;  // per state, rows * cols row-major
  void add(const std::vector<double>& g, const std::vector<double>& w) {
    got.push_back(g);
    want.push_back(w);
  }
  // The largest error of any entry relative to its row's full scale.
  double worst(std::string* where = nullptr) const {
    std::vector<double> scale(static_cast<std::size_t>(rows), 0.0);
    for (const auto& w : want)
      for (int r = 0; r < rows; ++r)
        for (int c = 0; c < cols; ++c)
          scale[static_cast<std::size_t>(r)] = std::max(scale[static_cast<std::size_t>(r)], std::abs(w[static_cast<std::size_t>(r * cols + c)]));
    // A row that is zero but for rounding (g_1 of an arm whose first axis is vertical) has no
    // scale of its own: it is held to the output's; an output that is zero but for rounding (h
    // of a one-joint arm, 1e-17), to an absolute 1e-6, far below any entry that is not zero.
    const double full = std::max(*std::max_element(scale.begin(), scale.end()), 1e-6);
    for (double& s : scale) s = s < 1e-10 * full ? full : s;
    double worst = 0;
    for (std::size_t k = 0; k < got.size(); ++k)
      for (int r = 0; r < rows; ++r) {
        const double s = scale[static_cast<std::size_t>(r)];
        if (s == 0) continue;
        for (int c = 0; c < cols; ++c) {
          const auto e = static_cast<std::size_t>(r * cols + c);
          const double err = std::abs(got[k][e] - want[k][e]) / s;
          if (!(err <= worst)) {  // NaN is the worst
            worst = std::isnan(err) ? INFINITY : err;
            if (where) *where = name + " state " + std::to_string(k) + " row " + std::to_string(r + 1) + " col " + std::to_string(c + 1);
          }
        }
      }
    return worst;
  }
};

std::vector<double> flat(const Vec& v) { return {v.data(), v.data() + v.size()}; }
std::vector<double> flat(const Mat& M) {
  std::vector<double> out;
  for (int i = 0; i < M.rows(); ++i)
    for (int j = 0; j < M.cols(); ++j) out.push_back(M(i, j));
  return out;
}
template <class T> std::vector<double> widen(const std::vector<T>& v) { return {v.begin(), v.end()}; }
Mat matrix(const std::vector<double>& v, int n) {
  Mat M(n, n);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) M(i, j) = v[static_cast<std::size_t>(i * n + j)];
  return M;
}
Vec vec(const std::vector<double>& v) { return Eigen::Map<const Vec>(v.data(), static_cast<Eigen::Index>(v.size())); }

void expect_within(const Output& o, double bound, const std::string& arm) {
  std::string where;
  const double w = o.worst(&where);
  EXPECT_LT(w, bound) << arm << " " << where;
  std::printf("[  worst   ] %-12s %-36s %.2e\n", arm.c_str(), o.name.c_str(), w);
}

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

INSTANTIATE_TEST_SUITE_P(EveryArm, GeneratedFamily, ::testing::Range<std::size_t>(0, generated_arms().size()),
                         [](const auto& info) { return generated_arms()[info.param].name; });

}  // namespace
