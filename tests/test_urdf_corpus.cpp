// Real URDF files (../shared/urdf/corpus, 20 files from 17 makers and labs; see its README): every
// accepted chain's generated torques against a urdfdom -> KDL tree (urdf_kdl_tree.hpp); the two
// files that must be rejected are, clearly; the joints off a chain are named all at once.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <random>
#include <regex>
#include <set>

#include "corpus_registry.hpp"
#include "dyngen/urdf_file.hpp"
#include "urdf_kdl_tree.hpp"

namespace {

using dyngen::JointVector;

bool have_corpus() { return std::filesystem::exists(std::string(DYNGEN_CORPUS_DIR) + "/README.md"); }
std::string corpus(const std::string& name) { return std::string(DYNGEN_CORPUS_DIR) + "/" + name; }

std::string error_of(const std::string& file, const dyngen::UrdfOptions& o = {}) {
  try {
    dyngen::load_urdf_file(file, o);
  } catch (const dyngen::RobotFileError& e) {
    return e.what();
  }
  return "";
}

class CorpusArmTest : public ::testing::TestWithParam<std::size_t> {};

TEST(UrdfCorpus, EveryAcceptedChainIsBuilt) {
  if (!have_corpus()) GTEST_SKIP() << "../shared/urdf/corpus not found: other people's URDF files are not in the repository";
#ifdef DYNGEN_TEST_ARMS_LIMITED
  GTEST_SKIP() << "DYNGEN_TEST_ARMS limits the arms built here";
#endif
  EXPECT_EQ(corpus_arms().size(), 18u) << "20 files, two of which must be rejected";
}

TEST_P(CorpusArmTest, GeneratedTorquesMatchAKdlTreeOfTheFile) {
  const CorpusArm& a = corpus_arms()[GetParam()];
  dyngen::UrdfOptions o;
  o.base = a.base;
  o.tip = a.tip;
  o.locks = a.locks;
  if (a.lock_rest) o.lock_rest = a.lock_rest_value;
  // A joint KDL keeps at rest is the same as one locked at 0: so the oracle need not know which
  // joints --lock-rest fixed, as long as it fixed them at 0.
  ASSERT_EQ(a.lock_rest_value, 0.0);
  const dyngen::LoadResult r =
      dyngen::load_urdf_file(a.file, o, {.friction = a.friction ? dyngen::Friction::all : dyngen::Friction::none});
  const dyngen::RobotDescription& robot = r.robot;
  ASSERT_EQ(robot.dof(), a.dof);
  ASSERT_EQ(a.joint_names.size(), static_cast<std::size_t>(a.dof));
  for (int i = 0; i < a.dof; ++i) EXPECT_EQ(robot.links[static_cast<std::size_t>(i)].joint_name, a.joint_names[static_cast<std::size_t>(i)]);
  EXPECT_EQ(a.base_link, robot.urdf_base);
  EXPECT_EQ(a.tip_link, robot.urdf_tip);
  if (!a.tip.empty()) {
    EXPECT_EQ(a.tip_link, a.tip);
  }
  dyngen_test::Oracle oracle(a.file, a.locks, robot, a.friction, robot.urdf_base);
  // The rigid-body torques alone (what --friction none gives) set the scale: friction is up to
  // 250% of them on these arms, and an error in the rigid-body part must not hide under it.
  dyngen_test::Oracle rigid(a.file, a.locks, robot, false, robot.urdf_base);
  std::mt19937 rng(20261217);
  std::uniform_real_distribution<double> angle(-3.14159, 3.14159), rate(-2, 2), accel(-5, 5);
  const int n = a.dof;
  double worst = 0;
  for (int k = 0; k < 100; ++k) {
    JointVector<double> q(n), qd(n), qdd(n);
    for (int i = 0; i < n; ++i) q[i] = angle(rng), qd[i] = rate(rng), qdd[i] = accel(rng);
    const JointVector<double> want = oracle.tau(q, qd, qdd);
    const double scale = std::max(1.0, rigid.tau(q, qd, qdd).cwiseAbs().maxCoeff());
    for (std::size_t f = 0; f < a.tau.size(); ++f) {
      JointVector<double> got(n);
      a.tau[f](q.data(), qd.data(), qdd.data(), got.data());
      for (int i = 0; i < n; ++i) {
        const double e = std::abs(got[i] - want[i]) / scale;
        worst = std::max(worst, e);
        ASSERT_LT(e, 1e-9) << a.name << " formulation " << f << " joint " << i + 1 << ": " << got[i] << " vs KDL "
                           << want[i];
      }
    }
  }
  char text[32];
  std::snprintf(text, sizeof text, "%.3g", worst);
  RecordProperty("worst_relative_error", text);
}

INSTANTIATE_TEST_SUITE_P(Corpus, CorpusArmTest, ::testing::Range<std::size_t>(0, corpus_arms().size()),
                         [](const auto& info) { return corpus_arms()[info.param].name; });
GTEST_ALLOW_UNINSTANTIATED_PARAMETERIZED_TEST(CorpusArmTest);

TEST(UrdfCorpus, TheTwoBadFilesAreRejectedClearly) {
  if (!have_corpus()) GTEST_SKIP() << "../shared/urdf/corpus not found";
  const std::string fanuc = error_of(corpus("ufd_fanuc_lrmate200ib.urdf"));
  EXPECT_NE(fanuc.find("ufd_fanuc_lrmate200ib.urdf:"), std::string::npos) << fanuc;
  EXPECT_NE(fanuc.find("has no <inertial>"), std::string::npos) << fanuc;
  const std::string spot = error_of(corpus("ufd_spot_arm.urdf"));
  EXPECT_NE(spot.find("ufd_spot_arm.urdf"), std::string::npos) << spot;
  EXPECT_NE(spot.find("not a valid URDF"), std::string::npos) << spot;
}

// The moving joints off the chain that ride on a moving chain link, found here from urdfdom's
// tree by walking up from each joint to the base.
std::set<std::string> joints_to_lock(const std::string& file, const std::string& base, const std::string& tip) {
  const urdf::ModelInterfaceSharedPtr m = urdf::parseURDFFile(file);
  std::set<std::string> chain;  // the chain's joints
  for (urdf::LinkConstSharedPtr l = m->getLink(tip); l->name != base; l = l->getParent()) chain.insert(l->parent_joint->name);
  std::set<std::string> out;
  for (const auto& [name, j] : m->joints_) {
    if (chain.count(name) || j->type == urdf::Joint::FIXED) continue;
    bool below_base = false, rides = false;
    for (urdf::LinkConstSharedPtr l = m->getLink(j->parent_link_name); l; l = l->getParent()) {
      if (l->name == base) {
        below_base = true;
        break;
      }
      if (l->parent_joint && chain.count(l->parent_joint->name) && l->parent_joint->type != urdf::Joint::FIXED) rides = true;
    }
    if (below_base && rides) out.insert(name);
  }
  return out;
}

TEST(UrdfCorpus, EveryJointOffTheChainIsNamedInOneErrorWithALockListThatWorks) {
  if (!have_corpus()) GTEST_SKIP() << "../shared/urdf/corpus not found";
  for (const auto& [file, base, tip] : {std::tuple<std::string, std::string, std::string>{"erd_pr2.urdf", "torso_lift_link", "r_wrist_roll_link"},
                                        {"erd_icub.urdf", "chest", "l_hand"}, {"erd_baxter.urdf", "torso", "left_wrist"}}) {
    dyngen::UrdfOptions o;
    o.base = base;
    o.tip = tip;
    const std::string e = error_of(corpus(file), o);
    const std::set<std::string> expected = joints_to_lock(corpus(file), base, tip);
    if (expected.empty()) {
      EXPECT_EQ(e, "") << file;
      continue;
    }
    EXPECT_NE(e.find(file + ":"), std::string::npos) << e;
    EXPECT_NE(e.find(std::to_string(expected.size()) + " joint(s) off the chain"), std::string::npos) << e;
    for (const std::string& j : expected) EXPECT_NE(e.find("--lock " + j + "="), std::string::npos) << file << ": " << j << " in " << e;
    // The list pastes: every --lock of the message, and the chain loads.
    const std::regex lock(R"(--lock ([^ =]+)=([-0-9.e]+))");
    for (std::sregex_iterator it(e.begin(), e.end(), lock), end; it != end; ++it)
      o.locks.emplace_back((*it)[1].str(), std::stod((*it)[2].str()));
    EXPECT_EQ(o.locks.size(), expected.size()) << e;
    EXPECT_NO_THROW(dyngen::load_urdf_file(corpus(file), o)) << file;
  }
}

TEST(UrdfCorpus, JointsOnLinksFixedToTheBaseAreIgnoredWithOneNote) {
  if (!have_corpus()) GTEST_SKIP() << "../shared/urdf/corpus not found";
  dyngen::UrdfOptions o;
  o.base = "torso_lift_link";
  o.tip = "r_wrist_roll_link";
  o.lock_rest = 0.0;
  const dyngen::LoadResult r = dyngen::load_urdf_file(corpus("erd_pr2.urdf"), o);
  ASSERT_TRUE(r.urdf);
  // The left arm and the head hang from the torso: ignored, and said so once.
  const std::vector<std::string>& ignored = r.urdf->ignored;
  for (const char* j : {"l_shoulder_pan_joint", "l_elbow_flex_joint", "head_pan_joint", "head_tilt_joint"})
    EXPECT_NE(std::find(ignored.begin(), ignored.end(), j), ignored.end()) << j;
  std::size_t notes = 0;
  for (const std::string& n : r.notes)
    if (n.find("ignored") != std::string::npos) {
      ++notes;
      EXPECT_NE(n.find(std::to_string(ignored.size()) + " joint(s)"), std::string::npos) << n;
      EXPECT_NE(n.find("l_shoulder_pan_joint"), std::string::npos) << n;
    }
  EXPECT_EQ(notes, 1u);
}

}  // namespace
