// The five implementations of the four formulations are one function: they agree with each
// other on every arm in robots/, on the named test arms and on random arms of both DH
// conventions, with revolute and prismatic joints and viscous friction.
#include "test_support.hpp"
#include "dyngen/robot_file.hpp"

namespace dyngen_test {
namespace {

constexpr double kAgreement = 1e-9;  // relative to max(1, |tau|)

// Every formulation against improved N-E at `states` random states.
void expect_formulations_agree(const RobotDescription& r, std::mt19937& rng, int states) {
  const Model m = model_of(r);
  for (int k = 0; k < states; ++k) {
    const State s = random_state(r, rng);
    const Vec reference = dyngen::improved_newton_euler(m, s.q, s.qd, s.qdd);
    for (dyngen::Formulation f : dyngen::kFormulations) {
      const Vec tau = dyngen::inverse_dynamics(f, m, s.q, s.qd, s.qdd);
      ASSERT_TRUE(vectors_near(reference, tau, kAgreement))
          << dyngen::name(f) << " vs improved_newton_euler, " << describe(r, s, k) << "\n" << describe_arm(r);
    }
  }
}

TEST(Agreement, EveryRobotFileAtAThousandStates) {
  Seeded seeded(1001);
  const auto files = robot_files();
  ASSERT_GE(files.size(), 3u) << "robots/ should hold the PUMA-600, a prismatic arm and a modified-DH arm";
  for (const auto& file : files) {
    SCOPED_TRACE(file.string());
    expect_formulations_agree(dyngen::load_robot_file(file.string()).robot, seeded.rng, 1000);
  }
}

TEST(Agreement, RobotFilesCoverPrismaticJointsAndModifiedDh) {
  bool prismatic = false, modified = false;
  for (const auto& file : robot_files()) {
    const RobotDescription r = dyngen::load_robot_file(file.string()).robot;
    modified = modified || r.convention == Convention::modified;
    for (const auto& l : r.links) prismatic = prismatic || l.joint == JointType::prismatic;
  }
  EXPECT_TRUE(prismatic);
  EXPECT_TRUE(modified);
}

TEST(Agreement, NamedTestArms) {
  Seeded seeded(1002);
  for (const RobotDescription& r : {puma600(), stanford_like(), modified_dh_arm()}) expect_formulations_agree(r, seeded.rng, 1000);
}

TEST(Agreement, RandomArmsInBothConventions) {
  Seeded seeded(1003);
  for (Convention c : {Convention::standard, Convention::modified})
    for (int a = 0; a < 25; ++a) expect_formulations_agree(random_arm(seeded.rng, c, a), seeded.rng, 100);
}

TEST(Agreement, OneJointArmsOfEitherKind) {
  Seeded seeded(1004);
  for (JointType j : {JointType::revolute, JointType::prismatic}) {
    RobotDescription r = puma600();
    r.links.resize(1);
    r.links[0].joint = j;
    r.links[0].mass = 2.0;
    r.links[0].com = {0.1, 0.2, 0.3};
    r.links[0].inertia = {0.1, 0.2, 0.25, 0.01, 0.0, 0.02};
    r.links[0].viscous = 0.3;
    r.gravity = {1.0, -2.0, -9.0};
    expect_formulations_agree(r, seeded.rng, 100);
  }
}

// Issue #13: 8, 9 and 10 joints, both conventions, every formulation against the improved N-E.
TEST(Agreement, RandomArmsOf8To10Joints) {
  Seeded seeded(1005);
  for (const RobotDescription& r : long_random_arms(seeded.rng)) expect_formulations_agree(r, seeded.rng, 50);
}

}  // namespace
}  // namespace dyngen_test
