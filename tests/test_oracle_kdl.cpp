// An independent oracle: Orocos KDL's recursive Newton-Euler (ChainIdSolver_RNE), with the chain
// built from the RobotDescription (the robot file as written), never from dyngen's Model. Every
// dyngen formulation must give KDL's torques to 1e-9 relative to max(1, |tau|).
//
// The chain is built by tests/kdl_chain.hpp, whose header states KDL's conventions; they are
// pinned down by the analytic tests below.
// KDL models no friction and no rotor inertia in its RNE, so the arms are compared without them.
#include <kdl/chain.hpp>
#include <kdl/chainidsolver_recursive_newton_euler.hpp>
#include <kdl/jntarray.hpp>

#include <memory>

#include "dyngen/robot_file.hpp"
#include "kdl_chain.hpp"
#include "test_support.hpp"

namespace dyngen_test {
namespace {

constexpr double kRel = 1e-9;

/// A KDL chain and its solver (the solver keeps a reference to the chain: not movable).
class KdlArm {
 public:
  explicit KdlArm(const RobotDescription& r, CraigBuild craig = CraigBuild::fixed_segments)
      : chain_(kdl_chain(r, craig)),
        solver_(chain_, KDL::Vector(r.gravity[0], r.gravity[1], r.gravity[2])),
        n_(r.dof()) {}
  KdlArm(const KdlArm&) = delete;
  KdlArm& operator=(const KdlArm&) = delete;

  Vec torques(const Vec& q, const Vec& qd, const Vec& qdd) {
    KDL::JntArray Q(n_), QD(n_), QDD(n_), T(n_);
    for (int i = 0; i < n_; ++i) {
      Q(i) = q[i];
      QD(i) = qd[i];
      QDD(i) = qdd[i];
    }
    KDL::Wrenches f_ext(chain_.getNrOfSegments(), KDL::Wrench::Zero());
    const int rc = solver_.CartToJnt(Q, QD, QDD, f_ext, T);
    EXPECT_GE(rc, 0) << "ChainIdSolver_RNE failed: " << rc;
    Vec tau(n_);
    for (int i = 0; i < n_; ++i) tau[i] = T(i);
    return tau;
  }
  unsigned joints() const { return chain_.getNrOfJoints(); }

 private:
  KDL::Chain chain_;
  KDL::ChainIdSolver_RNE solver_;
  int n_;
};

/// Every formulation against KDL at `states` random states; stops at the first failing state.
void expect_matches_kdl(const RobotDescription& described, std::mt19937& rng, int states,
                        CraigBuild craig = CraigBuild::fixed_segments) {
  const RobotDescription r = without_friction_and_armature(described);
  const Model model = model_of(r);
  KdlArm kdl(r, craig);
  ASSERT_EQ(kdl.joints(), static_cast<unsigned>(r.dof())) << r.name;
  SCOPED_TRACE("arm " + describe_arm(r));
  for (int k = 0; k < states; ++k) {
    const State s = random_state(r, rng);
    SCOPED_TRACE(describe(r, s, k));
    const Vec expected = kdl.torques(s.q, s.qd, s.qdd);
    bool ok = true;
    for (dyngen::Formulation f : dyngen::kFormulations) {
      const Vec got = dyngen::inverse_dynamics(f, model, s.q, s.qd, s.qdd);
      const auto result = vectors_near(expected, got, kRel);
      EXPECT_TRUE(result) << "formulation " << dyngen::name(f) << " vs KDL";
      ok = ok && result;
    }
    if (!ok) return;
  }
}

// --- The oracle itself, against closed forms ------------------------------------------------

// A point mass m on a massless rod of length l plus Izz about the COM, joint about z, gravity g
// along +x (straight down is q = 0): tau = (m l^2 + Izz) qdd + m g l sin q.
TEST(KdlOracle, SinglePendulumMatchesAnalyticTorque) {
  const double m = 2.5, l = 0.7, Izz = 0.03, g = 9.81;
  RobotDescription r;
  r.name = "pendulum";
  r.gravity = {g, 0.0, 0.0};
  r.links = {make_link(R, 0.0, l, 0.0, 0.0, m, {0.0, 0.0, 0.0}, {0.01, 0.02, Izz, 0.0, 0.0, 0.0}, 0.0)};
  KdlArm kdl(r);
  const Model model = model_of(r);
  for (double q : {-2.0, -0.5, 0.0, 0.3, 1.2, 3.0})
    for (double qd : {0.0, 1.5})
      for (double qdd : {0.0, -2.0}) {
        Vec Q(1), QD(1), QDD(1), expected(1);
        Q << q;
        QD << qd;
        QDD << qdd;
        expected << (m * l * l + Izz) * qdd + m * g * l * std::sin(q);
        SCOPED_TRACE("q = " + std::to_string(q) + ", qd = " + std::to_string(qd) + ", qdd = " + std::to_string(qdd));
        EXPECT_TRUE(vectors_near(expected, kdl.torques(Q, QD, QDD), 1e-12)) << "KDL";
        for (dyngen::Formulation f : dyngen::kFormulations)
          EXPECT_TRUE(vectors_near(expected, dyngen::inverse_dynamics(f, model, Q, QD, QDD), 1e-12)) << dyngen::name(f);
      }
}

// A vertical prismatic joint lifting mass m against gravity: tau = m (qdd + g) (+ b qd in dyngen).
TEST(KdlOracle, VerticalPrismaticJointMatchesAnalyticForce) {
  const double m = 3.0, g = 9.80665, b = 0.7;
  for (Convention conv : {Convention::standard, Convention::modified}) {
    RobotDescription r;
    r.name = conv == Convention::standard ? "lift-standard" : "lift-modified";
    r.convention = conv;
    r.links = {make_link(P, 0.0, 0.0, 0.2, 35.0, m, {0.1, -0.2, 0.05}, {0.1, 0.2, 0.3, 0.01, 0.0, 0.0}, b)};
    KdlArm kdl(r);
    const Model model = model_of(r);
    Vec Q(1), QD(1), QDD(1), expected(1);
    Q << 0.4;
    QD << -1.3;
    QDD << 2.2;
    expected << m * (QDD[0] + g);
    SCOPED_TRACE(r.name);
    EXPECT_TRUE(vectors_near(expected, kdl.torques(Q, QD, QDD), 1e-12)) << "KDL";
    expected[0] += b * QD[0];
    for (dyngen::Formulation f : dyngen::kFormulations)
      EXPECT_TRUE(vectors_near(expected, dyngen::inverse_dynamics(f, model, Q, QD, QDD), 1e-12)) << dyngen::name(f);
  }
}

// The planar two-link arm of Spong, Hutchinson & Vidyasagar (ch. 7), in a vertical plane, written
// in both DH conventions: link lengths l1, l2, COMs lc1, lc2 from the joints, Izz about the COMs.
TEST(KdlOracle, TwoLinkPlanarArmMatchesTextbookFormula) {
  const double m1 = 3.0, m2 = 2.0, l1 = 0.8, l2 = 0.6, lc1 = 0.35, lc2 = 0.25, I1 = 0.12, I2 = 0.07, g = 9.81;
  RobotDescription std_arm;
  std_arm.name = "planar2-standard";
  std_arm.gravity = {0.0, -g, 0.0};
  std_arm.links = {make_link(R, 0.0, l1, 0.0, 0.0, m1, {lc1 - l1, 0.0, 0.0}, {0.01, 0.02, I1, 0.0, 0.0, 0.0}, 0.0),
                   make_link(R, 0.0, l2, 0.0, 0.0, m2, {lc2 - l2, 0.0, 0.0}, {0.01, 0.02, I2, 0.0, 0.0, 0.0}, 0.0)};
  RobotDescription craig_arm;
  craig_arm.name = "planar2-modified";
  craig_arm.convention = Convention::modified;
  craig_arm.gravity = {0.0, -g, 0.0};
  craig_arm.links = {make_link(R, 0.0, 0.0, 0.0, 0.0, m1, {lc1, 0.0, 0.0}, {0.01, 0.02, I1, 0.0, 0.0, 0.0}, 0.0),
                     make_link(R, 0.0, l1, 0.0, 0.0, m2, {lc2, 0.0, 0.0}, {0.01, 0.02, I2, 0.0, 0.0, 0.0}, 0.0)};
  Seeded seeded(20240601u);
  std::mt19937& rng = seeded.rng;
  for (const RobotDescription* r : {&std_arm, &craig_arm}) {
    KdlArm kdl(*r);
    KdlArm kdl_t(*r, CraigBuild::transformed_inertia);
    const Model model = model_of(*r);
    for (int k = 0; k < 50; ++k) {
      const State s = random_state(*r, rng);
      SCOPED_TRACE(describe(*r, s, k));
      const double c2 = std::cos(s.q[1]);
      const double d11 = m1 * lc1 * lc1 + m2 * (l1 * l1 + lc2 * lc2 + 2 * l1 * lc2 * c2) + I1 + I2;
      const double d12 = m2 * (lc2 * lc2 + l1 * lc2 * c2) + I2;
      const double d22 = m2 * lc2 * lc2 + I2;
      const double h = -m2 * l1 * lc2 * std::sin(s.q[1]);
      const double phi1 = (m1 * lc1 + m2 * l1) * g * std::cos(s.q[0]) + m2 * lc2 * g * std::cos(s.q[0] + s.q[1]);
      const double phi2 = m2 * lc2 * g * std::cos(s.q[0] + s.q[1]);
      Vec expected(2);
      expected << d11 * s.qdd[0] + d12 * s.qdd[1] + 2 * h * s.qd[0] * s.qd[1] + h * s.qd[1] * s.qd[1] + phi1,
          d12 * s.qdd[0] + d22 * s.qdd[1] - h * s.qd[0] * s.qd[0] + phi2;
      EXPECT_TRUE(vectors_near(expected, kdl.torques(s.q, s.qd, s.qdd), 1e-12)) << "KDL";
      EXPECT_TRUE(vectors_near(expected, kdl_t.torques(s.q, s.qd, s.qdd), 1e-12)) << "KDL (transformed inertia)";
      for (dyngen::Formulation f : dyngen::kFormulations)
        EXPECT_TRUE(vectors_near(expected, dyngen::inverse_dynamics(f, model, s.q, s.qd, s.qdd), 1e-12))
            << dyngen::name(f);
      if (HasFailure()) return;
    }
  }
}

// The two KDL constructions of a modified-DH chain must agree with each other, so that the one
// used below is not wrong in the same way as the code under test.
TEST(KdlOracle, CraigChainConstructionsAgree) {
  Seeded seeded(77u);
  std::mt19937& rng = seeded.rng;
  for (int a = 0; a < 10; ++a) {
    const RobotDescription r = a == 0 ? modified_dh_arm() : random_arm(rng, Convention::modified, a);
    KdlArm fixed(r, CraigBuild::fixed_segments), moved(r, CraigBuild::transformed_inertia);
    for (int k = 0; k < 20; ++k) {
      const State s = random_state(r, rng);
      SCOPED_TRACE(describe(r, s, k));
      EXPECT_TRUE(vectors_near(fixed.torques(s.q, s.qd, s.qdd), moved.torques(s.q, s.qd, s.qdd), 1e-11));
      if (HasFailure()) return;
    }
  }
}

// --- dyngen against the oracle ----------------------------------------------------------------

TEST(KdlOracle, Puma600MatchesKdl) {
  Seeded seeded(600u);
  std::mt19937& rng = seeded.rng;
  expect_matches_kdl(puma600(), rng, 1000);
}

TEST(KdlOracle, StanfordLikePrismaticArmMatchesKdl) {
  Seeded seeded(1969u);
  std::mt19937& rng = seeded.rng;
  expect_matches_kdl(stanford_like(), rng, 1000);
}

TEST(KdlOracle, ModifiedDhArmMatchesKdl) {
  Seeded seeded(1986u);
  std::mt19937& rng = seeded.rng;
  expect_matches_kdl(modified_dh_arm(), rng, 1000, CraigBuild::fixed_segments);
  expect_matches_kdl(modified_dh_arm(), rng, 200, CraigBuild::transformed_inertia);
}

TEST(KdlOracle, RandomStandardDhArmsMatchKdl) {
  Seeded seeded(4242u);
  std::mt19937& rng = seeded.rng;
  for (int a = 0; a < 25; ++a) {
    const RobotDescription r = random_arm(rng, Convention::standard, a);
    expect_matches_kdl(r, rng, 200);
    if (HasFailure()) return;
  }
}

TEST(KdlOracle, RandomModifiedDhArmsMatchKdl) {
  Seeded seeded(4343u);
  std::mt19937& rng = seeded.rng;
  for (int a = 0; a < 25; ++a) {
    const RobotDescription r = random_arm(rng, Convention::modified, a);
    expect_matches_kdl(r, rng, 200, a % 2 ? CraigBuild::transformed_inertia : CraigBuild::fixed_segments);
    if (HasFailure()) return;
  }
}

// Every robot file shipped in robots/, through the loader.
TEST(KdlOracle, EveryRobotFileMatchesKdl) {
  Seeded seeded(2025u);
  std::mt19937& rng = seeded.rng;
  const auto files = robot_files();
  ASSERT_FALSE(files.empty());
  for (const auto& path : files) {
    SCOPED_TRACE(path.string());
    dyngen::LoadResult loaded;
    ASSERT_NO_THROW(loaded = dyngen::load_robot_file(path.string()));
    expect_matches_kdl(loaded.robot, rng, 1000);
    if (HasFailure()) return;
  }
}

// Issue #13: arms of 8, 9 and 10 joints (the default random range stops at 7), both conventions,
// every formulation's tau against KDL's RNE.
TEST(KdlOracle, RandomArmsOf8To10JointsMatchKdl) {
  Seeded seeded(4444u);
  int a = 0;
  for (const RobotDescription& r : long_random_arms(seeded.rng)) {
    expect_matches_kdl(r, seeded.rng, 50, a++ % 2 ? CraigBuild::transformed_inertia : CraigBuild::fixed_segments);
    if (HasFailure()) return;
  }
}

}  // namespace
}  // namespace dyngen_test
