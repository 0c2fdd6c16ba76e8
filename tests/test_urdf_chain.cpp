// URDF chains: the joints off the chain (ignored, locked, reported at once), --lock limits,
// --friction, what check reports of the lumping and frames, and the file kind from the content.
#include <gtest/gtest.h>

#include <cmath>

#include "dyngen/urdf_file.hpp"
#include "urdf_test_arm.hpp"

namespace {

using dyngen_test::arm;
using dyngen_test::error_of;

// A branch with a finger on l1 (moving) and a camera mast on the base (fixed to it).
std::string branched(const std::string& finger_extra = "", const std::string& finger_limit = "lower=\"0.01\" upper=\"0.1\"") {
  const std::string inertial =
      "<inertial><mass value=\"0.1\"/><inertia ixx=\"0.01\" iyy=\"0.01\" izz=\"0.01\" ixy=\"0\" ixz=\"0\" iyz=\"0\"/></inertial>";
  return arm("0 1 0", "<inertial><mass value=\"1\"/><inertia ixx=\"0.1\" iyy=\"0.1\" izz=\"0.1\" ixy=\"0\" ixz=\"0\" iyz=\"0\"/></inertial>",
             "  <link name=\"f\">" + inertial + "</link>\n  <link name=\"g\">" + inertial + "</link>\n" +
                 "  <link name=\"mast\">" + inertial + "</link>\n  <link name=\"cam\">" + inertial + "</link>\n" +
                 "  <joint name=\"jf\" type=\"prismatic\"><parent link=\"l1\"/><child link=\"f\"/><axis xyz=\"0 1 0\"/>"
                 "<limit effort=\"1\" velocity=\"1\" " + finger_limit + "/>" + finger_extra + "</joint>\n"
                 "  <joint name=\"jg\" type=\"revolute\"><parent link=\"f\"/><child link=\"g\"/><axis xyz=\"1 0 0\"/>"
                 "<limit effort=\"1\" velocity=\"1\" lower=\"-1\" upper=\"1\"/></joint>\n"
                 "  <joint name=\"mast_fix\" type=\"fixed\"><parent link=\"base\"/><child link=\"mast\"/></joint>\n"
                 "  <joint name=\"pan\" type=\"continuous\"><parent link=\"mast\"/><child link=\"cam\"/><axis xyz=\"0 0 1\"/>"
                 "<mimic joint=\"j1\"/></joint>\n");
}

TEST(UrdfOffChain, AllJointsToLockAreNamedInOneErrorWithAListToPaste) {
  dyngen::UrdfOptions o;
  o.tip = "l2";
  const std::string e = error_of(branched(), o);
  // jf's suggestion is inside its limit [0.01, 0.1]; jg, below jf, is named too; pan is not (it is on the base).
  EXPECT_NE(e.find("arm.urdf:13: 2 joint(s) off the chain from 'base' to 'l2' ride on its moving links and must be "
                   "fixed: jf, jg; add --lock jf=0.01 --lock jg=0 "),
            std::string::npos)
      << e;
  EXPECT_EQ(e.find("pan"), std::string::npos) << e;
  o.locks = {{"jf", 0.01}, {"jg", 0.0}};
  const dyngen::LoadResult r = dyngen::parse_urdf(branched(), "arm.urdf", o);
  EXPECT_EQ(r.robot.dof(), 2);
  EXPECT_DOUBLE_EQ(r.robot.links[0].mass, 1.2);
}

TEST(UrdfOffChain, JointsOnLinksFixedToTheBaseAreIgnoredWithANoteMimicOrNot) {
  dyngen::UrdfOptions o;
  o.tip = "l2";
  o.lock_rest = 0.05;
  const dyngen::LoadResult r = dyngen::parse_urdf(branched(), "arm.urdf", o);
  ASSERT_TRUE(r.urdf);
  EXPECT_EQ(r.urdf->ignored, std::vector<std::string>{"pan"});
  ASSERT_EQ(r.notes.size(), 2u);
  EXPECT_EQ(r.notes[0], "arm.urdf: 1 joint(s) off the chain hang from links fixed to 'base' and cannot move its torques, ignored: pan");
  EXPECT_EQ(r.notes[1], "arm.urdf: --lock-rest fixed 2 joint(s) at 0.05: jf, jg");
  EXPECT_TRUE(r.warnings.empty());
  EXPECT_DOUBLE_EQ(r.robot.links[0].mass, 1.2);  // l1, f and g
}

TEST(UrdfOffChain, ALockOutsideTheLimitWarnsAndIsAnErrorWhenStrict) {
  dyngen::UrdfOptions o;
  o.tip = "l2";
  o.lock_rest = 0.5;  // jf: [0.01, 0.1]
  const dyngen::LoadResult r = dyngen::parse_urdf(branched(), "arm.urdf", o);
  ASSERT_EQ(r.warnings.size(), 1u);
  EXPECT_EQ(r.warnings[0], "arm.urdf:13: joint 'jf': --lock-rest position 0.5 is outside its <limit> [0.01, 0.1]");
  EXPECT_NE(error_of(branched(), o, {.strict = true}).find("outside its <limit> [0.01, 0.1] (an error in strict mode)"),
            std::string::npos);
  o = {};
  o.locks = {{"j1", 3.0}};  // [-1, 1]
  const std::string e = error_of(arm(), o, {.strict = true});
  EXPECT_NE(e.find("arm.urdf:6: joint 'j1': --lock position 3 is outside its <limit> [-1, 1]"), std::string::npos) << e;
  o.locks = {{"j2", 30.0}};  // continuous: no limit
  EXPECT_NO_THROW(dyngen::parse_urdf(arm(), "arm.urdf", o, {.strict = true}));
}

TEST(UrdfOffChain, AMimicJointOnTheChainAndAnUnlockableJointAreErrors) {
  std::string text = arm();
  text.replace(text.find("<axis xyz=\"0 1 0\"/>"), 19, "<axis xyz=\"0 1 0\"/><mimic joint=\"j1\"/>");
  const std::string e = error_of(text);
  EXPECT_NE(e.find("arm.urdf:8: joint 'j2' on the chain mimics joint 'j1': coupled joints are not supported; fix it "
                   "with --lock j2=0"),
            std::string::npos)
      << e;
  dyngen::UrdfOptions o;
  o.tip = "l2";
  std::string floating = branched();
  floating.replace(floating.find("type=\"prismatic\""), 16, "type=\"floating\"");
  const std::string f = error_of(floating, o);
  EXPECT_NE(f.find("joint(s) jf off the chain ride on its moving links and are neither revolute"), std::string::npos) << f;
}

TEST(UrdfReport, ChecksListsTheLumpedLinksAndTheFrames) {
  dyngen::UrdfOptions o;
  o.tip = "l2";
  o.lock_rest = 0.05;
  const dyngen::LoadResult r = dyngen::parse_urdf(branched(), "arm.urdf", o);
  ASSERT_TRUE(r.urdf);
  EXPECT_EQ(r.urdf->base, "base");
  EXPECT_EQ(r.urdf->tip, "l2");
  EXPECT_EQ(r.robot.urdf_base, "base");
  EXPECT_EQ(r.robot.urdf_tip, "l2");
  ASSERT_EQ(r.urdf->chain.size(), 2u);
  const std::vector<dyngen::UrdfLumpedLink>& l1 = r.urdf->chain[0].links;
  ASSERT_EQ(l1.size(), 3u);
  EXPECT_EQ(l1[0].link, "l1");
  EXPECT_EQ(l1[0].joint, "j1");
  EXPECT_FALSE(l1[0].locked);
  EXPECT_EQ(l1[1].link, "f");
  EXPECT_EQ(l1[1].joint, "jf");
  EXPECT_TRUE(l1[1].locked);
  EXPECT_EQ(l1[1].position, 0.05);
  EXPECT_EQ(l1[1].mass, 0.1);
  EXPECT_EQ(l1[2].link, "g");
  // Frame 1 sits on joint 2's axis, turned so that its z is joint 2's axis (y of l1).
  const dyngen::UrdfChainLink& c1 = r.urdf->chain[0];
  EXPECT_NEAR(c1.frame_xyz[0], 0.3, 1e-15);
  EXPECT_NEAR(std::abs(c1.frame_rpy[0]) + std::abs(c1.frame_rpy[1]) + std::abs(c1.frame_rpy[2]), M_PI / 2, 1e-12);
}

TEST(UrdfFriction, NoneAndViscousDropWhatTheySay) {
  const std::string text = arm("0 1 0\"/><dynamics damping=\"0.2\" friction=\"0.5");
  const dyngen::LoadResult v = dyngen::parse_urdf(text, "arm.urdf", {}, {.friction = dyngen::Friction::viscous});
  EXPECT_EQ(v.robot.links[1].viscous, 0.2);
  EXPECT_EQ(v.robot.links[1].coulomb[0], 0.0);
  EXPECT_EQ(v.robot.links[1].coulomb[1], 0.0);
  const dyngen::LoadResult n = dyngen::parse_urdf(text, "arm.urdf", {}, {.friction = dyngen::Friction::none});
  EXPECT_EQ(n.robot.links[1].viscous, 0.0);
  EXPECT_EQ(n.robot.links[1].coulomb[0], 0.0);
  const dyngen::LoadResult t = dyngen::parse_robot(
      "name = \"a\"\nconvention = \"standard\"\ngravity = [0.0, 0.0, -9.81]\n[[links]]\njoint = \"revolute\"\n"
      "alpha = 0.0\na = 0.3\nd = 0.0\ntheta = 0.0\nmass = 1.0\ncom = [0.0, 0.0, 0.0]\n"
      "inertia = [0.1, 0.1, 0.1, 0.0, 0.0, 0.0]\nviscous = 0.3\ncoulomb = [0.5, -0.4]\n",
      "a.toml", {.friction = dyngen::Friction::viscous});
  EXPECT_EQ(t.robot.links[0].viscous, 0.3);
  EXPECT_EQ(t.robot.links[0].coulomb[0], 0.0);
}

TEST(RobotFileKind, TheContentDecidesAndXacroIsToldToRunXacro) {
  EXPECT_EQ(dyngen::robot_file_kind("ur3.xml", "<?xml version=\"1.0\"?>\n<robot name=\"ur3\">"), dyngen::RobotFileKind::urdf);
  EXPECT_EQ(dyngen::robot_file_kind("arm", "\xEF\xBB\xBF  <robot name=\"a\"/>"), dyngen::RobotFileKind::urdf);
  EXPECT_EQ(dyngen::robot_file_kind("arm.urdf", "name = \"x\"\n"), dyngen::RobotFileKind::toml);
  // xacro-made URDFs keep the namespace declaration; only xacro elements need xacro.
  EXPECT_EQ(dyngen::robot_file_kind("ur5.urdf", "<robot name=\"ur5\" xmlns:xacro=\"http://wiki.ros.org/xacro\">"),
            dyngen::RobotFileKind::urdf);
  EXPECT_EQ(dyngen::robot_file_kind("f.urdf", "<robot name=\"f\"><!-- <xacro:part/> --></robot>"), dyngen::RobotFileKind::urdf);
  for (const auto& [path, text] : {std::pair<std::string, std::string>{"arm.urdf.xacro", "<robot name=\"a\"/>"},
                                   {"arm.urdf", "<robot name=\"a\"><xacro:arm prefix=\"l\"/></robot>"}}) {
    try {
      dyngen::robot_file_kind(path, text);
      ADD_FAILURE() << path << " accepted";
    } catch (const dyngen::RobotFileError& e) {
      EXPECT_EQ(std::string(e.what()).rfind(path + ": a xacro file, not a URDF: run xacro first", 0), 0u) << e.what();
    }
  }
}

}  // namespace
