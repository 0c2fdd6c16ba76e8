// Grouped inertial parameters (grouped_parameters.hpp) change no torque, D(q), h or G(q), and
// do zero what Khalil's rules say they zero. The generator computes with them, so a mistake
// here would also show in test_generated; this finds it at its source.
#include "test_support.hpp"
#include "dyngen/formulations.hpp"
#include "dyngen/grouped_parameters.hpp"
#include "dyngen/robot_file.hpp"

namespace dyngen_test {
namespace {

constexpr double kAgreement = 1e-9;  // relative to max(1, |tau|)

void expect_grouping_changes_no_torque(const RobotDescription& r, std::mt19937& rng, int states) {
  const Model original = model_of(r);
  const Model grouped = dyngen::group_inertial_parameters(original);
  for (int k = 0; k < states; ++k) {
    const State s = random_state(r, rng);
    const Vec reference = dyngen::improved_newton_euler(original, s.q, s.qd, s.qdd);
    for (dyngen::Formulation f : dyngen::kFormulations) {
      const Vec tau = dyngen::inverse_dynamics(f, grouped, s.q, s.qd, s.qdd);
      ASSERT_TRUE(vectors_near(reference, tau, kAgreement))
          << dyngen::name(f) << " on grouped parameters, " << describe(r, s, k) << "\n" << describe_arm(r);
    }
    const Mat D0 = dyngen::inertia_matrix(original, s.q), D1 = dyngen::inertia_matrix(grouped, s.q);
    ASSERT_LE((D0 - D1).cwiseAbs().maxCoeff(), kAgreement * std::max(1.0, D0.cwiseAbs().maxCoeff())) << describe(r, s, k);
    ASSERT_TRUE(vectors_near(dyngen::coriolis_centrifugal(original, s.q, s.qd),
                             dyngen::coriolis_centrifugal(grouped, s.q, s.qd), kAgreement))
        << describe(r, s, k);
    ASSERT_TRUE(vectors_near(dyngen::gravity_loading(original, s.q), dyngen::gravity_loading(grouped, s.q), kAgreement))
        << describe(r, s, k);
  }
}

TEST(GroupedParameters, EveryRobotFileKeepsItsTorquesAndTerms) {
  Seeded seeded(1101);
  for (const auto& file : robot_files()) {
    SCOPED_TRACE(file.string());
    expect_grouping_changes_no_torque(dyngen::load_robot_file(file.string()).robot, seeded.rng, 300);
  }
}

TEST(GroupedParameters, RandomArmsOfBothConventionsUnderAnyGravity) {
  Seeded seeded(1102);
  std::uniform_real_distribution<double> g(-10.0, 10.0);
  for (Convention c : {Convention::standard, Convention::modified})
    for (int a = 0; a < 25; ++a) {
      RobotDescription r = random_arm(seeded.rng, c, a);
      if (a % 2) r.gravity = {g(seeded.rng), g(seeded.rng), g(seeded.rng)};  // also across joint 1's axis
      expect_grouping_changes_no_torque(r, seeded.rng, 50);
    }
}

TEST(GroupedParameters, FirstJointOfEitherKindAlongOrAcrossGravity) {
  Seeded seeded(1103);
  for (JointType j : {JointType::revolute, JointType::prismatic})
    for (const std::array<double, 3>& gravity : {std::array<double, 3>{0, 0, -9.8}, std::array<double, 3>{1, -2, -9}}) {
      RobotDescription r = stanford_like();
      r.links[0].joint = j;
      r.links[0].com = {0.1, 0.2, 0.3};
      r.links[0].inertia = {0.1, 0.2, 0.25, 0.01, 0.0, 0.02};
      r.gravity = gravity;
      expect_grouping_changes_no_torque(r, seeded.rng, 100);
    }
}

// Rotating a link's parameters into frame i' (z = joint i's axis) and reading them there.
struct InFrameBeforeC {
  double mass, h_z;
  Eigen::Matrix3d I_o;
};
InFrameBeforeC in_joint_frame(const dyngen::Link<double>& L) {
  const Eigen::Matrix3d R = L.R_C;
  const Eigen::Vector3d p = L.p_C, Rh = R * L.first_moment;
  const Eigen::Matrix3d P = dyngen::skew<double>(p), H = dyngen::skew<double>(Rh);
  const Eigen::Matrix3d I = R * L.I_o * R.transpose() - H * P - P * H - L.mass * P * P;
  return {L.mass, (Rh + L.mass * p)(2), I};
}

TEST(GroupedParameters, RevoluteLinksHandDownMassAxialMomentAndYyPrismaticLinksTheirInertia) {
  const RobotDescription r = stanford_like();  // revolute and prismatic joints
  const Model grouped = dyngen::group_inertial_parameters(model_of(r));
  for (int i = 1; i <= grouped.n; ++i) {
    SCOPED_TRACE("link " + std::to_string(i));
    const auto& L = grouped.link(i);
    const InFrameBeforeC b = in_joint_frame(L);
    if (L.revolute()) {
      EXPECT_NEAR(b.mass, 0.0, 1e-15);
      EXPECT_NEAR(b.h_z, 0.0, 1e-12);
      EXPECT_NEAR(b.I_o(1, 1), 0.0, 1e-12);
    } else {
      EXPECT_GT(L.mass, 0.0);  // keeps its mass, hands down its inertia (about origin i')
      EXPECT_NEAR(b.I_o.cwiseAbs().maxCoeff(), 0.0, 1e-12);
    }
  }
  // Where the mass went: the revolute links 4-6 hand theirs down to the prismatic link 3, which
  // keeps it; links 1 and 2 hand theirs to the base.
  const Model original = model_of(r);
  EXPECT_NEAR(grouped.link(3).mass,
              original.link(3).mass + original.link(4).mass + original.link(5).mass + original.link(6).mass, 1e-12);
  EXPECT_EQ(grouped.link(1).mass, 0.0);
  EXPECT_EQ(grouped.link(2).mass, 0.0);
}

TEST(GroupedParameters, Puma600NeedsNoMassAnywhere) {
  // Every PUMA joint is revolute, so every link hands its mass down and the base takes it.
  const Model grouped = dyngen::group_inertial_parameters(model_of(puma600()));
  for (int i = 1; i <= grouped.n; ++i) EXPECT_EQ(grouped.link(i).mass, 0.0) << "link " << i;
  const auto& L1 = grouped.link(1);  // only the inertia about joint 1 is left of link 1
  const Eigen::Matrix3d I1 = L1.R_C * L1.I_o * L1.R_C.transpose();
  EXPECT_GT(I1(2, 2), 0.35);  // its own 0.35 and what links 2-6 handed down
  EXPECT_NEAR(I1.cwiseAbs().sum() - I1(2, 2), 0.0, 1e-12);
}

}  // namespace
}  // namespace dyngen_test
