// The articulated-body algorithm (articulated_body.hpp) against forward_dynamics.hpp (D(q)^-1
// (tau - b), b = tau(q, qd, 0) of the improved Newton-Euler): the same qdd on every robot
// file and on random arms (prismatic joints, modified DH, arbitrary twists, rotors, viscous and
// Coulomb friction); it inverts the improved Newton-Euler; its pivots are positive and are the
// trailing Schur complements of Lagrange-Euler's D(q) (D = L^T diag(pivots) L), so that their
// product is det D(q).
#include <Eigen/LU>
#include <cstdio>

#include "dyngen/articulated_body.hpp"
#include "dyngen/forward_dynamics.hpp"
#include "dyngen/op_counter.hpp"
#include "dyngen/robot_file.hpp"
#include "test_support.hpp"

namespace dyngen_test {
namespace {

constexpr double kRel = 1e-9;  // relative to the largest |qdd| (or to det D)

/// |expected - got|_inf <= rel * |expected|_inf.
::testing::AssertionResult near_relative_to_largest(const Vec& expected, const Vec& got, double rel) {
  if (expected.size() != got.size())
    return ::testing::AssertionFailure() << "size " << got.size() << " != " << expected.size();
  const double tol = rel * expected.cwiseAbs().maxCoeff();
  const double err = (expected - got).cwiseAbs().maxCoeff();
  if (err <= tol) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << "max error " << err << " > " << tol << "\n  expected " << format_vector(expected)
                                       << "\n  got      " << format_vector(got);
}

/// robots/*.toml and the test arms of tests/data/arms (prismatic first, modified DH with a
/// prismatic joint, one joint).
std::vector<RobotDescription> robot_file_arms() {
  std::vector<RobotDescription> arms;
  for (const auto& file : robot_files()) arms.push_back(dyngen::load_robot_file(file.string()).robot);
  std::vector<std::filesystem::path> extra;
  for (const auto& e : std::filesystem::directory_iterator(std::filesystem::path(DYNGEN_TEST_DATA) / "arms"))
    if (e.is_regular_file() && e.path().extension() == ".toml") extra.push_back(e.path());
  std::sort(extra.begin(), extra.end());
  for (const auto& file : extra) arms.push_back(dyngen::load_robot_file(file.string()).robot);
  return arms;
}

/// 40 random arms, half standard and half modified DH, and one of kMaxDof joints made of their links.
std::vector<RobotDescription> random_arms(std::mt19937& rng) {
  std::vector<RobotDescription> arms;
  for (Convention c : {Convention::standard, Convention::modified})
    for (int a = 0; a < 20; ++a) arms.push_back(random_arm(rng, c, a));
  RobotDescription longest = arms.front();
  longest.name = "random-longest";
  for (std::size_t k = 1; longest.dof() < dyngen::kMaxDof; ++k)
    for (const LinkDescription& l : arms[k].links)
      if (longest.dof() < dyngen::kMaxDof) longest.links.push_back(l);
  arms.push_back(longest);
  return arms;
}

/// Random torques: half of them those of a random acceleration, half uniform in [-20, 20].
Vec random_torques(const RobotDescription& r, const Model& m, const State& s, std::mt19937& rng, int k) {
  if (k % 2 == 0) return dyngen::improved_newton_euler(m, s.q, s.qd, s.qdd);
  std::uniform_real_distribution<double> u(-20.0, 20.0);
  Vec tau(r.dof());
  for (int i = 0; i < r.dof(); ++i) tau[i] = u(rng);
  return tau;
}

void expect_matches_forward_dynamics(const RobotDescription& r, std::mt19937& rng, int states) {
  SCOPED_TRACE(describe_arm(r));
  const Model m = model_of(r);
  for (int k = 0; k < states; ++k) {
    const State s = random_state(r, rng);
    const Vec tau = random_torques(r, m, s, rng, k);
    const Vec want = dyngen::forward_dynamics(m, s.q, s.qd, tau);
    const auto got = dyngen::articulated_body(m, s.q, s.qd, tau);
    ASSERT_TRUE(near_relative_to_largest(want, got.qdd, kRel)) << describe(r, s, k) << ", tau = " << format_vector(tau);
  }
}

void expect_inverts_inverse_dynamics(const RobotDescription& r, std::mt19937& rng, int states) {
  SCOPED_TRACE(describe_arm(r));
  const Model m = model_of(r);
  for (int k = 0; k < states; ++k) {
    const State s = random_state(r, rng);
    const Vec tau = dyngen::improved_newton_euler(m, s.q, s.qd, s.qdd);
    ASSERT_TRUE(near_relative_to_largest(s.qdd, dyngen::articulated_body(m, s.q, s.qd, tau).qdd, kRel))
        << describe(r, s, k);
  }
}

/// pivots > 0; pivots[k] = det D[k:, k:] / det D[k+1:, k+1:] (the trailing Schur complements:
/// D = L^T diag(pivots) L); their product is det D.
void expect_pivots_factor_the_inertia_matrix(const RobotDescription& r, std::mt19937& rng, int states) {
  SCOPED_TRACE(describe_arm(r));
  const Model m = model_of(r);
  const int n = r.dof();
  for (int k = 0; k < states; ++k) {
    const State s = random_state(r, rng);
    const Mat D = dyngen::inertia_matrix(m, s.q);
    const Vec pivots = dyngen::articulated_body(m, s.q, s.qd, zeros(n)).pivots;
    ASSERT_EQ(pivots.size(), n);
    double product = 1.0;
    for (int i = 0; i < n; ++i) {
      ASSERT_GT(pivots[i], 0.0) << "joint " << i + 1 << ", " << describe(r, s, k);
      product *= pivots[i];
      const int rest = n - i;
      const double minor = Eigen::MatrixXd(D.bottomRightCorner(rest, rest)).determinant();
      const double inner = rest > 1 ? Eigen::MatrixXd(D.bottomRightCorner(rest - 1, rest - 1)).determinant() : 1.0;
      EXPECT_NEAR(pivots[i], minor / inner, kRel * std::abs(minor / inner)) << "joint " << i + 1 << ", " << describe(r, s, k);
    }
    const double det = Eigen::MatrixXd(D).determinant();
    ASSERT_NEAR(product, det, kRel * std::abs(det)) << describe(r, s, k);
  }
}

TEST(ArticulatedBody, MatchesForwardDynamicsOnEveryRobotFile) {
  Seeded seeded(1401);
  for (const RobotDescription& r : robot_file_arms()) expect_matches_forward_dynamics(r, seeded.rng, 1000);
}

TEST(ArticulatedBody, MatchesForwardDynamicsOnRandomArms) {
  Seeded seeded(1402);
  // What the random arms must exercise, so that a pass of this test means something.
  int prismatic = 0, skew_twists = 0, rotors = 0, coulomb = 0, viscous = 0, modified = 0;
  for (const RobotDescription& r : random_arms(seeded.rng)) {
    modified += r.convention == Convention::modified;
    for (const LinkDescription& l : r.links) {
      prismatic += l.joint == JointType::prismatic;
      skew_twists += std::fmod(std::abs(l.alpha_deg), 90.0) != 0.0;
      rotors += l.armature != 0.0;
      coulomb += l.coulomb[0] != 0.0 || l.coulomb[1] != 0.0;
      viscous += l.viscous != 0.0;
    }
    expect_matches_forward_dynamics(r, seeded.rng, 100);
  }
  EXPECT_GT(prismatic, 10);
  EXPECT_GT(skew_twists, 10);
  EXPECT_GT(rotors, 10);
  EXPECT_GT(coulomb, 10);
  EXPECT_GT(viscous, 10);
  EXPECT_GT(modified, 10);
}

TEST(ArticulatedBody, InvertsImprovedNewtonEuler) {
  Seeded seeded(1403);
  for (const RobotDescription& r : robot_file_arms()) expect_inverts_inverse_dynamics(r, seeded.rng, 1000);
  for (const RobotDescription& r : random_arms(seeded.rng)) expect_inverts_inverse_dynamics(r, seeded.rng, 100);
}

TEST(ArticulatedBody, PivotsArePositiveAndFactorTheInertiaMatrix) {
  Seeded seeded(1404);
  for (const RobotDescription& r : robot_file_arms()) expect_pivots_factor_the_inertia_matrix(r, seeded.rng, 200);
  for (const RobotDescription& r : random_arms(seeded.rng)) expect_pivots_factor_the_inertia_matrix(r, seeded.rng, 50);
}

TEST(ArticulatedBody, TipPivotIsTheLastDiagonalEntryOfD) {
  // Nothing is outboard of the last joint: D_n = S_n^T I_n S_n + armature = D(q)(n, n).
  Seeded seeded(1405);
  for (const RobotDescription& r : random_arms(seeded.rng)) {
    const Model m = model_of(r);
    const State s = random_state(r, seeded.rng);
    const int n = r.dof();
    const double want = dyngen::inertia_matrix(m, s.q)(n - 1, n - 1);
    EXPECT_NEAR(dyngen::articulated_body(m, s.q, s.qd, zeros(n)).pivots[n - 1], want, 1e-12 * want) << describe(r, s, 0);
  }
}

TEST(ArticulatedBody, RunsOnTheCountingScalarWithTheSameValues) {
  using dyngen::OpCount;
  const RobotDescription r = dyngen::load_robot_file(std::string(DYNGEN_SOURCE_DIR) + "/robots/puma600.toml").robot;
  const Model m = model_of(r);
  const dyngen::Model<OpCount> mc = dyngen::build_model<OpCount>(r);
  std::mt19937 rng(1406);
  dyngen::OpTally first{};
  for (int k = 0; k < 3; ++k) {
    const State s = random_state(r, rng);
    const Vec tau = dyngen::improved_newton_euler(m, s.q, s.qd, s.qdd);
    const dyngen::JointVector<OpCount> q = s.q.cast<OpCount>(), qd = s.qd.cast<OpCount>(), t = tau.cast<OpCount>();
    dyngen::ArticulatedBodyResult<OpCount> aba;
    dyngen::JointVector<OpCount> fd;
    const dyngen::OpTally aba_ops = dyngen::count_ops([&] { aba = dyngen::articulated_body(mc, q, qd, t); });
    const dyngen::OpTally fd_ops = dyngen::count_ops([&] { fd = dyngen::forward_dynamics(mc, q, qd, t); });
    const Vec got = aba.qdd.cast<double>();
    // The same arithmetic (Eigen vectorizes double, not OpCount, so the order of some sums differs).
    EXPECT_TRUE(near_relative_to_largest(dyngen::articulated_body(m, s.q, s.qd, tau).qdd, got, 1e-13));
    EXPECT_TRUE(near_relative_to_largest(Vec(fd.cast<double>()), got, kRel));
    if (k == 0) {
      first = aba_ops;
      std::printf("[   ops    ] puma600 articulated_body: %ld mul, %ld add, %ld div, %ld neg, %ld sin, %ld cos\n",
                  aba_ops.mul, aba_ops.add, aba_ops.div, aba_ops.neg, aba_ops.sin, aba_ops.cos);
      std::printf("[   ops    ] puma600 forward_dynamics: %ld mul, %ld add, %ld div, %ld neg, %ld sin, %ld cos\n",
                  fd_ops.mul, fd_ops.add, fd_ops.div, fd_ops.neg, fd_ops.sin, fd_ops.cos);
    }
    EXPECT_TRUE(aba_ops == first);  // the count does not depend on the state
    EXPECT_EQ(aba_ops.div, r.dof());  // one division a joint
  }
}

}  // namespace
}  // namespace dyngen_test
