// URDF input: the UR5 and the Panda, as their authors wrote them, and a skewed test arm, against
// KDL; and every way a URDF can be unusable.
//
// The oracle (urdf_kdl_tree.hpp) is built from urdfdom's model, the way kdl_parser does it, and
// solved with KDL's *tree* RNE, so that side branches (the Panda's hand and fingers) count
// without any lumping: nothing of dyngen's own conversion (urdf_file.cpp) is used to build it.
#include <gtest/gtest.h>

#include <fstream>
#include <map>
#include <optional>
#include <random>
#include <sstream>

#include "dyngen/formulations.hpp"
#include "dyngen/urdf_file.hpp"
#include "generated_registry.hpp"
#include "urdf_kdl_tree.hpp"
#include "urdf_test_arm.hpp"

namespace {

using dyngen::JointVector;
using dyngen_test::Locks;
using dyngen_test::Oracle;
using dyngen_test::arm;
using dyngen_test::error_of;

std::string data(const std::string& name) { return std::string(DYNGEN_TEST_DATA) + "/urdf/" + name; }
/// Other people's URDF files: ../shared/urdf beside the repository, never copied into it.
std::string shared(const std::string& name) { return std::string(DYNGEN_SOURCE_DIR) + "/../shared/urdf/" + name; }

struct Case {
  std::string arm, file;  // registered name, path
  Locks locks;
  int dof;
  std::optional<std::array<double, 3>> gravity;
};

const std::vector<Case>& cases() {
  static const std::vector<Case> c = {
      {"ur5", shared("ur5_robot.urdf"), {}, 6, {}},
      {"panda", shared("panda.urdf"), {{"panda_finger_joint1", 0.0}, {"panda_finger_joint2", 0.02}}, 7, {}},
      // axes of any direction and length, rotated inertials, prismatic mid-chain, a locked branch
      {"skew_arm", data("skew_arm.urdf"), {{"side_joint", 0.7}}, 4, std::array<double, 3>{1.5, -2, -9.5}},
  };
  return c;
}

const GeneratedArm* generated(const std::string& name) {
  for (const GeneratedArm& g : generated_arms())
    if (g.name == name) return &g;
  return nullptr;  // not built here (DYNGEN_TEST_ARMS)
}

class UrdfArm : public ::testing::TestWithParam<std::size_t> {};

TEST_P(UrdfArm, EveryFormulationInterpretedAndGeneratedMatchesKdlTree) {
  const Case& c = cases()[GetParam()];
  if (!std::ifstream(c.file)) GTEST_SKIP() << c.file << " not found (other people's files live in ../shared/urdf)";
  dyngen::UrdfOptions options;
  options.locks = c.locks;
  options.gravity = c.gravity;
  const dyngen::RobotDescription robot = dyngen::load_urdf_file(c.file, options).robot;
  ASSERT_EQ(robot.dof(), c.dof);
  ASSERT_EQ(robot.name, c.arm);
  const dyngen::Model<double> model = dyngen::build_model<double>(robot);
  Oracle oracle(c.file, c.locks, robot);
  const GeneratedArm* built = generated(c.arm);
#ifdef DYNGEN_TEST_ARMS_LIMITED
  if (!built) GTEST_SKIP() << c.arm << "'s code is not built here (DYNGEN_TEST_ARMS)";
#endif
  ASSERT_NE(built, nullptr) << c.arm << " is not among the generated arms";
  const GeneratedArm& g = *built;
  std::mt19937 rng(20261216);
  std::uniform_real_distribution<double> angle(-3.14159, 3.14159), rate(-2, 2), accel(-5, 5);
  const int n = robot.dof();
  double worst = 0;
  for (int k = 0; k < 300; ++k) {
    JointVector<double> q(n), qd(n), qdd(n);
    for (int i = 0; i < n; ++i) q[i] = angle(rng), qd[i] = rate(rng), qdd[i] = accel(rng);
    const JointVector<double> want = oracle.tau(q, qd, qdd);
    const double scale = std::max(1.0, want.cwiseAbs().maxCoeff());
    for (std::size_t f = 0; f < dyngen::kFormulations.size(); ++f) {
      const JointVector<double> interpreted = dyngen::inverse_dynamics(dyngen::kFormulations[f], model, q, qd, qdd);
      JointVector<double> emitted(n);
      g.d.tau[f](q.data(), qd.data(), qdd.data(), emitted.data());
      for (int i = 0; i < n; ++i) {
        const double e1 = std::abs(interpreted[i] - want[i]) / scale, e2 = std::abs(emitted[i] - want[i]) / scale;
        worst = std::max({worst, e1, e2});
        ASSERT_LT(e1, 1e-9) << c.arm << " interpreted " << dyngen::name(dyngen::kFormulations[f]) << " joint " << i + 1;
        ASSERT_LT(e2, 1e-9) << c.arm << " generated " << dyngen::name(dyngen::kFormulations[f]) << " joint " << i + 1;
      }
    }
  }
  RecordProperty("worst_relative_error", std::to_string(worst));
}

INSTANTIATE_TEST_SUITE_P(UrdfFiles, UrdfArm, ::testing::Range<std::size_t>(0, 3),
                         [](const auto& info) { return cases()[info.param].arm; });

// ---- what a URDF can get wrong ----

TEST(UrdfFile, DynamicsDampingIsViscousAndFrictionIsSymmetricCoulombFriction) {
  // The axis attribute's text closes <axis> and opens <dynamics> on joint j2.
  const auto with = [](const std::string& friction) {
    return arm("0 1 0\"/><dynamics damping=\"0.2\" friction=\"" + friction);
  };
  const dyngen::LoadResult r = dyngen::parse_urdf(with("0.5"), "arm.urdf");
  EXPECT_EQ(r.robot.links[1].viscous, 0.2);
  EXPECT_EQ(r.robot.links[1].coulomb[0], 0.5);
  EXPECT_EQ(r.robot.links[1].coulomb[1], -0.5);
  EXPECT_EQ(r.robot.links[0].coulomb[0], 0.0);
  EXPECT_NE(error_of(with("-1")).find("joint 'j2': dynamics friction -1 is not a finite non-negative number"),
            std::string::npos)
      << error_of(with("-1"));
}

TEST(UrdfFile, AWellFormedArmLoadsAndNamesItsCodeAsACIdentifier) {
  const dyngen::LoadResult r = dyngen::parse_urdf(arm(), "arm.urdf");
  EXPECT_EQ(r.robot.name, "two_link_arm");
  EXPECT_EQ(r.robot.dof(), 2);
  EXPECT_TRUE(r.warnings.empty());
}

TEST(UrdfFile, MalformedXmlNamesTheLine) {
  EXPECT_EQ(error_of("<robot name=\"x\">\n<link name=\"a\">\n</robot>\n").rfind("arm.urdf:", 0), 0u);
  EXPECT_NE(error_of("<robot name=\"x\">\n<link name=\"a\">\n</robot>\n").find("XML syntax error"), std::string::npos);
  EXPECT_NE(error_of("<robot><link/></robot>").find("not a valid URDF"), std::string::npos);
}

TEST(UrdfFile, OnlyWellFormedUtf8ReachesTheXmlParsers) {
  // tinyxml reads past the buffer on a truncated UTF-8 sequence at the end (found by fuzzing).
  const std::string truncated = error_of(std::string("<robot name=\"x\">\xf4"));
  EXPECT_EQ(truncated.rfind("arm.urdf:1:", 0), 0u) << truncated;
  EXPECT_NE(truncated.find("not UTF-8"), std::string::npos) << truncated;
  EXPECT_NE(error_of(std::string("<robot name=\"x\">\0</robot>", 24)).find("a NUL byte"), std::string::npos);
}

TEST(UrdfFile, APercentSignOutsideCommentsIsRefusedBeforeUrdfdomPrintsIt) {
  // urdfdom quotes attribute values in printf formats: "%n" in a bad origin crashed it (fuzzing).
  std::string text = arm();
  text.replace(text.find("<origin xyz=\"0.3 0 0\"/>"), 23, "<origin xyz=\"%n%n 0 0\"/>");
  EXPECT_NE(error_of(text).find("arm.urdf:8: '%' outside a comment"), std::string::npos) << error_of(text);
  // tinyxml decodes character references before urdfdom sees the value.
  EXPECT_NE(error_of(arm("&#37;n&#37;n 0 0")).find("arm.urdf:8: <axis> attribute 'xyz': a '%'"), std::string::npos)
      << error_of(arm("&#37;n&#37;n 0 0"));
  EXPECT_NE(error_of(arm("&#x25;s 0 0")).find("a '%' is not supported"), std::string::npos);
  std::string commented = arm();
  commented.insert(commented.find("<link name=\"base\"/>"), "<!-- 100% made up -->");
  EXPECT_NO_THROW(dyngen::parse_urdf(commented, "arm.urdf"));
}

TEST(UrdfFile, AMovingLinkWithoutInertialIsAnError) {
  const std::string e = error_of(arm("0 1 0", ""));
  EXPECT_NE(e.find("arm.urdf:5: link 'l2'"), std::string::npos) << e;
  EXPECT_NE(e.find("has no <inertial>"), std::string::npos) << e;
}

TEST(UrdfFile, ClosedLoopsAreErrors) {
  const std::string two_parents = error_of(arm(
      "0 1 0", "<inertial><mass value=\"1\"/><inertia ixx=\"0.1\" iyy=\"0.1\" izz=\"0.1\" ixy=\"0\" ixz=\"0\" iyz=\"0\"/></inertial>",
      "  <joint name=\"j3\" type=\"fixed\"><parent link=\"base\"/><child link=\"l2\"/></joint>\n"));
  EXPECT_NE(two_parents.find("joint 'j3'"), std::string::npos) << two_parents;
  EXPECT_NE(two_parents.find("closed kinematic loops"), std::string::npos) << two_parents;
  const std::string cycle = error_of(
      "<robot name=\"c\"><link name=\"a\"/><link name=\"b\"/>"
      "<joint name=\"ab\" type=\"fixed\"><parent link=\"a\"/><child link=\"b\"/></joint>"
      "<joint name=\"ba\" type=\"fixed\"><parent link=\"b\"/><child link=\"a\"/></joint></robot>");
  EXPECT_NE(cycle.find("closes a kinematic loop"), std::string::npos) << cycle;
}

TEST(UrdfFile, AZeroLengthAxisIsAnError) {
  const std::string e = error_of(arm("0 0 0"));
  EXPECT_NE(e.find("arm.urdf:8: joint 'j2': axis"), std::string::npos) << e;
}

TEST(UrdfFile, AnInertiaThatIsNotPositiveSemiDefiniteIsAnError) {
  const std::string e = error_of(arm(
      "0 1 0", "<inertial><mass value=\"1\"/><inertia ixx=\"0.1\" iyy=\"0.1\" izz=\"-0.1\" ixy=\"0\" ixz=\"0\" iyz=\"0\"/></inertial>"));
  EXPECT_NE(e.find("link 'l2': inertial: inertia tensor is not positive semi-definite"), std::string::npos) << e;
  const std::string m = error_of(arm(
      "0 1 0", "<inertial><mass value=\"-1\"/><inertia ixx=\"0.1\" iyy=\"0.1\" izz=\"0.1\" ixy=\"0\" ixz=\"0\" iyz=\"0\"/></inertial>"));
  EXPECT_NE(m.find("negative"), std::string::npos) << m;
}

TEST(UrdfFile, TheTriangleInequalityWarnsAndIsAnErrorWhenStrict) {
  const std::string flat =
      "<inertial><mass value=\"1\"/><inertia ixx=\"0\" iyy=\"0\" izz=\"0.35\" ixy=\"0\" ixz=\"0\" iyz=\"0\"/></inertial>";
  const dyngen::LoadResult r = dyngen::parse_urdf(arm("0 1 0", flat), "arm.urdf");
  ASSERT_EQ(r.warnings.size(), 1u);
  EXPECT_NE(r.warnings[0].find("link 'l2'"), std::string::npos) << r.warnings[0];
  EXPECT_NE(r.warnings[0].find("triangle inequality"), std::string::npos);
  EXPECT_NE(error_of(arm("0 1 0", flat), {}, {.strict = true}).find("an error in strict mode"), std::string::npos);
}

TEST(UrdfFile, UnknownBaseTipOrLockedJointAreNamed) {
  dyngen::UrdfOptions o;
  o.base = "nowhere";
  EXPECT_NE(error_of(arm(), o).find("--base: no link named 'nowhere'"), std::string::npos);
  o = {};
  o.tip = "nowhere";
  EXPECT_NE(error_of(arm(), o).find("--tip: no link named 'nowhere'"), std::string::npos);
  o = {};
  o.locks = {{"j9", 0.0}};
  EXPECT_NE(error_of(arm(), o).find("--lock: no joint named 'j9'"), std::string::npos);
  o = {};
  o.base = "l2";
  o.tip = "l1";
  EXPECT_NE(error_of(arm(), o).find("is not below the base link"), std::string::npos);
}

TEST(UrdfFile, SeveralTipsOrABranchThatMovesAreErrorsUntilLocked) {
  const std::string finger =
      "  <link name=\"f\"><inertial><mass value=\"0.1\"/><inertia ixx=\"0.01\" iyy=\"0.01\" izz=\"0.01\" ixy=\"0\" "
      "ixz=\"0\" iyz=\"0\"/></inertial></link>\n"
      "  <joint name=\"jf\" type=\"prismatic\"><parent link=\"l1\"/><child link=\"f\"/><axis xyz=\"0 1 0\"/>"
      "<limit effort=\"1\" velocity=\"1\" lower=\"0\" upper=\"0.1\"/></joint>\n";
  const std::string text = arm("0 1 0", "<inertial><mass value=\"1\"/><inertia ixx=\"0.1\" iyy=\"0.1\" izz=\"0.1\" "
                                        "ixy=\"0\" ixz=\"0\" iyz=\"0\"/></inertial>", finger);
  EXPECT_NE(error_of(text).find("several tips reached through moving joints (f, l2)"), std::string::npos)
      << error_of(text);
  dyngen::UrdfOptions o;
  o.tip = "l2";
  EXPECT_NE(error_of(text, o).find("arm.urdf:10: 1 joint(s) off the chain from 'base' to 'l2' ride on its moving links "
                                   "and must be fixed: jf; add --lock jf=0 "),
            std::string::npos)
      << error_of(text, o);
  o.locks = {{"jf", 0.05}};
  const dyngen::LoadResult locked = dyngen::parse_urdf(text, "arm.urdf", o);
  EXPECT_EQ(locked.robot.dof(), 2);
  EXPECT_DOUBLE_EQ(locked.robot.links[0].mass, 1.1);  // the locked finger rides on l1
}

TEST(UrdfFile, WhatUrdfdomLogsAndSkipsIsAnError) {
  // urdfdom logs a mass of "1kg" and goes on with mass 0: that would be a massless link.
  const std::string e = error_of(arm(
      "0 1 0", "<inertial><mass value=\"1kg\"/><inertia ixx=\"0.1\" iyy=\"0.1\" izz=\"0.1\" ixy=\"0\" ixz=\"0\" iyz=\"0\"/></inertial>"));
  EXPECT_NE(e.find("not a valid URDF"), std::string::npos) << e;
  EXPECT_NE(e.find("arm.urdf:5:"), std::string::npos) << e;  // the line of link l2, named in urdfdom's message
}

TEST(UrdfFile, ALockedJointNeedsAnAxisTooAndIsLockedOnce) {
  dyngen::UrdfOptions o;
  o.tip = "l1";
  o.locks = {{"j2", 0.5}};
  EXPECT_NE(error_of(arm("0 0 0"), o).find("joint 'j2': axis (0, 0, 0) has no direction"), std::string::npos);
  o.locks = {{"j2", 0.5}, {"j2", 0.6}};
  EXPECT_NE(error_of(arm(), o).find("locked twice"), std::string::npos);
}

TEST(UrdfFile, NegativeDampingAndAnEmptyChainAreErrors) {
  std::string text = arm();
  text.replace(text.find("<axis xyz=\"0 1 0\"/>"), 18, "<axis xyz=\"0 1 0\"/><dynamics damping=\"-0.5\"/>");
  EXPECT_NE(error_of(text).find("joint 'j2': dynamics damping -0.5 is not a finite non-negative number"),
            std::string::npos) << error_of(text);
  dyngen::UrdfOptions o;
  o.tip = "base";
  EXPECT_NE(error_of(arm(), o).find("is the base link"), std::string::npos);
}

TEST(UrdfFile, LockingAJointOnTheChainLeavesTheOthersMoving) {
  dyngen::UrdfOptions o;
  o.locks = {{"j1", 0.3}};
  const dyngen::LoadResult r = dyngen::parse_urdf(arm(), "arm.urdf", o);
  ASSERT_EQ(r.robot.dof(), 1);
  EXPECT_EQ(r.robot.links[0].joint_name, "j2");
}

}  // namespace
