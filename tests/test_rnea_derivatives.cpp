// The analytical inverse-dynamics derivatives (rnea_derivatives.hpp) against two independent
// references, on every robot file (robots/, tests/data/arms/), the skew_arm URDF and random arms
// of both DH conventions with prismatic joints, general twists, rotor inertia, viscous and Coulomb
// friction:
//   - central differences of the improved Newton-Euler in binary128, the analytical derivatives
//     also in binary128. The difference's truncation (~1e-20 of the scale) and rounding (~1e-24)
//     are far below what is left, up to 8e-15 of a row's scale whatever the step (1e-10 to 1e-13
//     tried): the model's rotations are orthogonal only to double precision (a twist's sine and
//     cosine, a URDF's rpy, are doubles), and the analytical form uses R^T R = 1 where the
//     recursion differentiated does not. Hence 1e-13; a wrong or missing term shows at 1e-3 or more;
//   - the forward-mode (dual-number) derivatives of inverse_dynamics_derivatives.hpp in double.
#include "dyngen/quad.hpp"  // first: NumTraits<__float128> before any use of it

#include <algorithm>
#include <filesystem>

#include "dyngen/bias_forces.hpp"
#include "dyngen/improved_newton_euler.hpp"
#include "dyngen/inverse_dynamics_derivatives.hpp"
#include "dyngen/rnea_derivatives.hpp"
#include "dyngen/robot_file.hpp"
#include "dyngen/urdf_file.hpp"
#include "test_support.hpp"

namespace dyngen_test {
namespace {

using Q = __float128;
using QVec = dyngen::JointVector<Q>;
using QMat = dyngen::JointMatrix<Q>;

/// robots/*.toml, tests/data/arms/*.toml, skew_arm.urdf; then stanford_like and modified_dh_arm
/// with rotors and Coulomb friction, and 12 random arms (half standard, half modified DH).
std::vector<RobotDescription> arms(std::mt19937& rng) {
  std::vector<std::filesystem::path> files = robot_files();
  for (const auto& e : std::filesystem::directory_iterator(std::filesystem::path(DYNGEN_TEST_DATA) / "arms"))
    if (e.is_regular_file() && e.path().extension() == ".toml") files.push_back(e.path());
  std::sort(files.begin() + static_cast<std::ptrdiff_t>(robot_files().size()), files.end());
  std::vector<RobotDescription> out;
  for (const auto& f : files) out.push_back(dyngen::load_robot_file(f.string()).robot);
  dyngen::UrdfOptions skew;
  skew.locks = {{"side_joint", 0.7}};
  skew.gravity = std::array<double, 3>{1.5, -2.0, -9.5};
  out.push_back(dyngen::load_robot((std::filesystem::path(DYNGEN_TEST_DATA) / "urdf" / "skew_arm.urdf").string(), skew).robot);
  for (RobotDescription r : {stanford_like(), modified_dh_arm()}) {
    for (std::size_t i = 0; i < r.links.size(); ++i) {
      r.links[i].armature = 0.01 * static_cast<double>(i + 1);
      r.links[i].coulomb = {0.3 + 0.1 * static_cast<double>(i), -0.2 - 0.05 * static_cast<double>(i)};
    }
    r.name += "+rotors+coulomb";
    out.push_back(r);
  }
  for (Convention c : {Convention::standard, Convention::modified})
    for (int a = 0; a < 6; ++a) out.push_back(random_arm(rng, c, a));
  return out;
}

/// A state with every |qd_i| >= 0.05: the differences in qd (step 1e-10) stay on one side of
/// Coulomb friction's step.
State away_from_rest(const RobotDescription& r, std::mt19937& rng) {
  State s = random_state(r, rng);
  for (int i = 0; i < s.qd.size(); ++i)
    if (std::abs(s.qd[i]) < 0.05) s.qd[i] = s.qd[i] < 0 ? -0.05 - std::abs(s.qd[i]) : 0.05 + s.qd[i];
  return s;
}

/// Row by row, |expected_i. - got_i.|_max <= rel * max(|expected_i.|_max, 1e-3 |expected|_max, floor);
/// the worst ratio to the row's scale is kept in *worst.
::testing::AssertionResult near_by_row(const Mat& expected, const Mat& got, double rel, double floor, double* worst) {
  const double whole = expected.cwiseAbs().maxCoeff();
  for (int i = 0; i < expected.rows(); ++i) {
    const double scale = std::max({expected.row(i).cwiseAbs().maxCoeff(), 1e-3 * whole, floor});
    const double err = (expected.row(i) - got.row(i)).cwiseAbs().maxCoeff();
    *worst = std::max(*worst, err / scale);
    if (!(err <= rel * scale))
      return ::testing::AssertionFailure() << "row " << i + 1 << ": error " << err << " > " << rel * scale
                                           << "\n  expected\n" << expected << "\n  got\n" << got;
  }
  return ::testing::AssertionSuccess();
}

/// 1e-6 of the arm's weight times a metre: a floor for rows that vanish identically.
double torque_floor(const RobotDescription& r) {
  double mass = 0;
  for (const auto& l : r.links) mass += l.mass;
  return 1e-6 * std::max(1.0, mass * gravity_of(r).norm());
}

constexpr double kStep = 1e-10;

template <class F> QVec central(const F& f, const QVec& x, int j) {
  QVec plus = x, minus = x;
  plus[j] += Q(kStep);
  minus[j] -= Q(kStep);
  return QVec((f(plus) - f(minus)) / Q(2 * kStep));
}

TEST(RneaDerivatives, ArmsCoverEveryFeature) {
  Seeded seeded(7101u);
  bool standard = false, modified = false, prismatic = false, general_twist = false, rotor = false, viscous = false,
       coulomb = false;
  for (const RobotDescription& r : arms(seeded.rng)) {
    standard |= r.convention == Convention::standard;
    modified |= r.convention == Convention::modified;
    for (const LinkDescription& l : r.links) {
      prismatic |= l.joint == JointType::prismatic;
      general_twist |= std::fmod(std::abs(l.alpha_deg), 90.0) != 0.0;
      rotor |= l.armature > 0;
      viscous |= l.viscous > 0;
      coulomb |= l.coulomb[0] != 0 || l.coulomb[1] != 0;
    }
  }
  EXPECT_TRUE(standard && modified && prismatic && general_twist && rotor && viscous && coulomb);
}

TEST(RneaDerivatives, MatchBinary128DifferencesAndTheDualNumbers) {
  Seeded seeded(7101u);
  double worst_q = 0, worst_qd = 0, worst_dual = 0;
  int checked = 0;
  for (const RobotDescription& r : arms(seeded.rng)) {
    SCOPED_TRACE("arm " + describe_arm(r));
    const Model model = dyngen::build_model<double>(r);
    const dyngen::Model<Q> quad = dyngen::build_model<Q>(r);
    const int n = r.dof();
    const double floor = torque_floor(r);
    for (int k = 0; k < 8; ++k) {
      const State s = away_from_rest(r, seeded.rng);
      SCOPED_TRACE(describe(r, s, k));
      const QVec q = s.q.cast<Q>(), qd = s.qd.cast<Q>(), qdd = s.qdd.cast<Q>();
      const auto analytical = dyngen::rnea_derivatives(quad, q, qd, qdd);
      QMat want_q(n, n), want_qd(n, n);
      for (int j = 0; j < n; ++j) {
        want_q.col(j) = central([&](const QVec& x) { return dyngen::improved_newton_euler(quad, x, qd, qdd); }, q, j);
        want_qd.col(j) = central([&](const QVec& x) { return dyngen::improved_newton_euler(quad, q, x, qdd); }, qd, j);
      }
      ASSERT_TRUE(near_by_row(want_q.cast<double>(), analytical.dtau_dq.cast<double>(), 1e-13, floor, &worst_q))
          << "d tau / dq, binary128";
      ASSERT_TRUE(near_by_row(want_qd.cast<double>(), analytical.dtau_dqd.cast<double>(), 1e-13, floor, &worst_qd))
          << "d tau / dqd, binary128";
      // In double, against the dual numbers: the two round differently, by about 1e-15 of the scale.
      const auto a = dyngen::rnea_derivatives(model, s.q, s.qd, s.qdd);
      const auto dual = dyngen::inverse_dynamics_derivatives(model, s.q, s.qd, s.qdd);
      ASSERT_TRUE(near_by_row(dual.dtau_dq, a.dtau_dq, 1e-11, floor, &worst_dual)) << "d tau / dq vs dual numbers";
      ASSERT_TRUE(near_by_row(dual.dtau_dqd, a.dtau_dqd, 1e-11, floor, &worst_dual)) << "d tau / dqd vs dual numbers";
      ++checked;
    }
  }
  std::printf("[  worst   ] %d states: d tau/dq %.2e, d tau/dqd %.2e of scale (binary128, tolerance 1e-13); "
              "vs dual numbers %.2e (tolerance 1e-11)\n",
              checked, worst_q, worst_qd, worst_dual);
}

// C from the analytical d / dqd: the same matrix as the dual numbers' C, and C qd = h in binary128.
TEST(RneaDerivatives, CoriolisMatrixIsTheDualNumbersAndGivesH) {
  Seeded seeded(7102u);
  double worst_dual = 0, worst_h = 0;
  for (const RobotDescription& r : arms(seeded.rng)) {
    SCOPED_TRACE("arm " + describe_arm(r));
    const Model model = dyngen::build_model<double>(r);
    const dyngen::Model<Q> quad = dyngen::build_model<Q>(r);
    for (int k = 0; k < 8; ++k) {
      const State s = random_state(r, seeded.rng);
      SCOPED_TRACE(describe(r, s, k));
      const Mat C = dyngen::coriolis_matrix_analytical(model, s.q, s.qd);
      const Mat C_dual = dyngen::coriolis_matrix_newton_euler(model, s.q, s.qd);
      ASSERT_TRUE(near_by_row(C_dual, C, 1e-11, 1e-12, &worst_dual)) << "C vs the dual numbers' C";
      const QVec qd = s.qd.cast<Q>();
      const QVec h = dyngen::coriolis_centrifugal_newton_euler(quad, QVec(s.q.cast<Q>()), qd);
      const QVec Cqd = dyngen::coriolis_matrix_analytical(quad, QVec(s.q.cast<Q>()), qd) * qd;
      const double h_floor = 1e-6 * std::max(1.0, h.cast<double>().cwiseAbs().maxCoeff());
      ASSERT_TRUE(near_by_row(Mat(h.cast<double>()), Mat(Cqd.cast<double>()), 1e-13, h_floor, &worst_h)) << "C qd = h";
    }
  }
  std::printf("[  worst   ] C vs dual numbers %.2e (tolerance 1e-11), C qd = h in binary128 %.2e (tolerance 1e-13)\n",
              worst_dual, worst_h);
}

}  // namespace
}  // namespace dyngen_test
