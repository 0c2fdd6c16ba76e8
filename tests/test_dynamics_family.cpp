// The dynamics family of the improved Newton-Euler, each member against independent references,
// on every robot file (robots/, tests/data/arms/), the URDF test arms (skew_arm, UR5, Panda) and
// random arms (standard and modified DH, prismatic joints, general twists, rotor inertia, viscous
// and Coulomb friction, one of kMaxDof joints):
//   - KDL's ChainDynParam (the chain built from the description, never from dyngen::Model): the
//     composite-rigid-body D (less the rotors, which KDL has not), C qd and h, g;
//   - tau = D qdd + h + g + friction of the improved Newton-Euler;
//   - D D^-1 = I; forward dynamics (composite and articulated body) inverts the inverse dynamics;
//   - C qd = h and C + C^T = dD/dt, dD/dt by central differences of D in binary128;
//   - the inverse- and forward-dynamics derivatives against central differences of the
//     improved Newton-Euler and of the forward dynamics, both evaluated in binary128;
//   - the paper's Lagrange-Euler D, h, G and its Christoffel C;
//   - a singular D: the PUMA-600 with massless links 4 and 5 at q5 = 0, the pivot that vanishes.
#include "dyngen/quad.hpp"  // first: NumTraits<__float128> before any use of it

#include <kdl/chain.hpp>
#include <kdl/chaindynparam.hpp>
#include <kdl/jntarray.hpp>
#include <kdl/jntspaceinertiamatrix.hpp>

#include <memory>
#include <optional>

#include "dyngen/articulated_body.hpp"
#include "dyngen/bias_forces.hpp"
#include "dyngen/composite_rigid_body.hpp"
#include "dyngen/coriolis_matrix.hpp"
#include "dyngen/forward_dynamics.hpp"
#include "dyngen/forward_dynamics_derivatives.hpp"
#include "dyngen/improved_newton_euler.hpp"
#include "dyngen/inverse_dynamics_derivatives.hpp"
#include "dyngen/inverse_inertia_matrix.hpp"
#include "dyngen/lagrange_euler.hpp"
#include "dyngen/ldlt.hpp"
#include "dyngen/robot_file.hpp"
#include "dyngen/urdf_file.hpp"
#include "kdl_chain.hpp"
#include "test_support.hpp"

namespace dyngen_test {
namespace {

using Q = __float128;
using QVec = dyngen::JointVector<Q>;
using QMat = dyngen::JointMatrix<Q>;
using QModel = dyngen::Model<Q>;

constexpr double kRel = 1e-9;

// ---------------------------------------------------------------------------------------------
// Arms

struct Arm {
  RobotDescription robot;
  Model model;
  QModel quad;
};

Arm make_arm(const RobotDescription& r) { return {r, dyngen::build_model<double>(r), dyngen::build_model<Q>(r)}; }

/// robots/*.toml, then tests/data/arms/*.toml.
std::vector<Arm> robot_file_arms() {
  std::vector<std::filesystem::path> files = robot_files(), extra;
  for (const auto& e : std::filesystem::directory_iterator(std::filesystem::path(DYNGEN_TEST_DATA) / "arms"))
    if (e.is_regular_file() && e.path().extension() == ".toml") extra.push_back(e.path());
  std::sort(extra.begin(), extra.end());
  files.insert(files.end(), extra.begin(), extra.end());
  std::vector<Arm> arms;
  for (const auto& f : files) arms.push_back(make_arm(dyngen::load_robot_file(f.string()).robot));
  return arms;
}

/// The directory the UR5 and Panda URDFs are in: ../shared/urdf beside the repository.
std::optional<std::filesystem::path> third_party_urdf_dir() {
  for (const auto& d : {std::filesystem::path(DYNGEN_SOURCE_DIR) / ".." / "shared" / "urdf"})
    if (std::filesystem::exists(d / "ur5_robot.urdf") && std::filesystem::exists(d / "panda.urdf")) return d;
  return std::nullopt;
}

/// skew_arm (tests/data/urdf), and the UR5 and the Panda when their files are there.
std::vector<Arm> urdf_arms() {
  std::vector<Arm> arms;
  dyngen::UrdfOptions skew;
  skew.locks = {{"side_joint", 0.7}};
  skew.gravity = std::array<double, 3>{1.5, -2.0, -9.5};
  arms.push_back(make_arm(
      dyngen::load_robot((std::filesystem::path(DYNGEN_TEST_DATA) / "urdf" / "skew_arm.urdf").string(), skew).robot));
  if (const auto dir = third_party_urdf_dir()) {
    arms.push_back(make_arm(dyngen::load_robot((*dir / "ur5_robot.urdf").string()).robot));
    dyngen::UrdfOptions panda;
    panda.locks = {{"panda_finger_joint1", 0.0}, {"panda_finger_joint2", 0.02}};
    arms.push_back(make_arm(dyngen::load_robot((*dir / "panda.urdf").string(), panda).robot));
  }
  return arms;
}

/// The hand-written arms of test_support.hpp with rotors and Coulomb friction added, 16 random arms
/// (half standard, half modified DH), and one of kMaxDof joints made of their links.
std::vector<Arm> random_arms(std::mt19937& rng) {
  std::vector<RobotDescription> rs;
  for (RobotDescription r : {stanford_like(), modified_dh_arm()}) {
    for (std::size_t i = 0; i < r.links.size(); ++i) {
      r.links[i].armature = 0.01 * static_cast<double>(i + 1);
      r.links[i].coulomb = {0.3 + 0.1 * static_cast<double>(i), -0.2 - 0.05 * static_cast<double>(i)};
    }
    r.name += "+rotors+coulomb";
    rs.push_back(r);
  }
  for (Convention c : {Convention::standard, Convention::modified})
    for (int a = 0; a < 8; ++a) rs.push_back(random_arm(rng, c, a));
  RobotDescription longest = rs[2];
  longest.name = "random-longest";
  for (std::size_t k = 3; longest.dof() < dyngen::kMaxDof; ++k)
    for (const LinkDescription& l : rs[k].links)
      if (longest.dof() < dyngen::kMaxDof) longest.links.push_back(l);
  rs.push_back(longest);
  std::vector<Arm> arms;
  for (const RobotDescription& r : rs) arms.push_back(make_arm(r));
  return arms;
}

/// A state with every |qd_i| >= 0.05: central differences in qd (step 1e-10) stay on one side of
/// Coulomb friction's step.
State state_away_from_rest(const RobotDescription& r, std::mt19937& rng) {
  State s = random_state(r, rng);
  for (int i = 0; i < s.qd.size(); ++i)
    if (std::abs(s.qd[i]) < 0.05) s.qd[i] = s.qd[i] < 0 ? -0.05 - std::abs(s.qd[i]) : 0.05 + s.qd[i];
  return s;
}

// ---------------------------------------------------------------------------------------------
// Comparisons

double max_abs(const Mat& M) { return M.size() ? M.cwiseAbs().maxCoeff() : 0.0; }
double max_abs(const Vec& v) { return v.size() ? v.cwiseAbs().maxCoeff() : 0.0; }
Mat as_mat(const Vec& v) { return Mat(v); }

/// |expected - got|_max <= rel * max(|expected|_max, floor): relative to the largest entry.
::testing::AssertionResult near_largest(const Mat& expected, const Mat& got, double rel, double floor,
                                        double* worst = nullptr) {
  if (expected.rows() != got.rows() || expected.cols() != got.cols())
    return ::testing::AssertionFailure() << "size " << got.rows() << "x" << got.cols() << " != " << expected.rows()
                                         << "x" << expected.cols();
  const double scale = std::max(max_abs(expected), floor);
  const double err = max_abs(Mat(expected - got));
  if (worst) *worst = std::max(*worst, err / scale);
  if (err <= rel * scale) return ::testing::AssertionSuccess();
  std::ostringstream os;
  os << std::setprecision(17) << "max error " << err << " > " << rel * scale << " (" << err / scale
     << " of the largest entry)\n  expected\n"
     << expected << "\n  got\n"
     << got;
  return ::testing::AssertionFailure() << os.str();
}
::testing::AssertionResult near_largest(const Vec& expected, const Vec& got, double rel, double floor,
                                        double* worst = nullptr) {
  return near_largest(as_mat(expected), as_mat(got), rel, floor, worst);
}

/// Row by row: |expected_i. - got_i.|_max <= rel * max(|expected_i.|_max, 1e-3 |expected|_max, floor).
::testing::AssertionResult near_by_row(const Mat& expected, const Mat& got, double rel, double floor,
                                       double* worst = nullptr) {
  if (expected.rows() != got.rows() || expected.cols() != got.cols())
    return ::testing::AssertionFailure() << "size mismatch";
  const double whole = max_abs(expected);
  for (int i = 0; i < expected.rows(); ++i) {
    const double scale = std::max({expected.row(i).cwiseAbs().maxCoeff(), 1e-3 * whole, floor});
    const double err = (expected.row(i) - got.row(i)).cwiseAbs().maxCoeff();
    if (worst) *worst = std::max(*worst, err / scale);
    if (err > rel * scale) {
      std::ostringstream os;
      os << std::setprecision(17) << "row " << i + 1 << ": max error " << err << " > " << rel * scale << "\n  expected\n"
         << expected << "\n  got\n"
         << got;
      return ::testing::AssertionFailure() << os.str();
    }
  }
  return ::testing::AssertionSuccess();
}

/// How the worst error compared with its tolerance, printed for the record.
void report(const char* what, double worst, double rel) {
  std::printf("[  worst   ] %-58s %.2e of scale (tolerance %.0e)\n", what, worst, rel);
}

QVec to_quad(const Vec& v) { return v.cast<Q>(); }
Vec to_double(const QVec& v) { return v.cast<double>(); }
Mat to_double(const QMat& M) { return M.cast<double>(); }

/// A floor for torque-like outputs that may vanish identically (a vertical first axis, one joint):
/// 1e-6 of the arm's weight times a metre.
double torque_floor(const RobotDescription& r) {
  double mass = 0;
  for (const auto& l : r.links) mass += l.mass;
  return 1e-6 * std::max(1.0, mass * gravity_of(r).norm());
}

Mat rotors(const Model& m) {
  Mat A = Mat::Zero(m.n, m.n);
  for (int i = 1; i <= m.n; ++i) A(i - 1, i - 1) = m.link(i).armature;
  return A;
}

// ---------------------------------------------------------------------------------------------
// 1. KDL's ChainDynParam

/// A chain and its ChainDynParam (which keeps a reference to the chain: not movable).
class KdlDynamics {
 public:
  KdlDynamics(const RobotDescription& r, CraigBuild craig)
      : chain_(kdl_chain(r, craig)),
        solver_(chain_, KDL::Vector(r.gravity[0], r.gravity[1], r.gravity[2])),
        n_(r.dof()) {}
  KdlDynamics(const KdlDynamics&) = delete;
  KdlDynamics& operator=(const KdlDynamics&) = delete;

  unsigned joints() const { return chain_.getNrOfJoints(); }
  Mat mass(const Vec& q) {
    KDL::JntSpaceInertiaMatrix H(n_);
    EXPECT_GE(solver_.JntToMass(array(q), H), 0);
    Mat D(n_, n_);
    for (int i = 0; i < n_; ++i)
      for (int j = 0; j < n_; ++j) D(i, j) = H(i, j);
    return D;
  }
  Vec coriolis(const Vec& q, const Vec& qd) {
    KDL::JntArray out(n_);
    EXPECT_GE(solver_.JntToCoriolis(array(q), array(qd), out), 0);
    return vec(out);
  }
  Vec gravity(const Vec& q) {
    KDL::JntArray out(n_);
    EXPECT_GE(solver_.JntToGravity(array(q), out), 0);
    return vec(out);
  }

 private:
  KDL::JntArray array(const Vec& v) const {
    KDL::JntArray a(n_);
    for (int i = 0; i < n_; ++i) a(i) = v[i];
    return a;
  }
  Vec vec(const KDL::JntArray& a) const {
    Vec v(n_);
    for (int i = 0; i < n_; ++i) v[i] = a(i);
    return v;
  }
  KDL::Chain chain_;
  KDL::ChainDynParam solver_;
  int n_;
};

struct Worst {
  double D = 0, Cqd = 0, h = 0, g = 0;
};

void expect_matches_kdl(const Arm& a, std::mt19937& rng, int states, Worst& worst, int arm_index) {
  const RobotDescription& r = a.robot;
  SCOPED_TRACE("arm " + describe_arm(r));
  KdlDynamics kdl(r, arm_index % 2 ? CraigBuild::transformed_inertia : CraigBuild::fixed_segments);
  ASSERT_EQ(kdl.joints(), static_cast<unsigned>(r.dof()));
  const Mat A = rotors(a.model);
  const double floor = torque_floor(r);
  for (int k = 0; k < states; ++k) {
    const State s = random_state(r, rng);
    SCOPED_TRACE(describe(r, s, k));
    const Mat D = dyngen::composite_rigid_body_inertia(a.model, s.q);
    const Mat D_kdl = kdl.mass(s.q);
    ASSERT_TRUE(near_largest(D_kdl, Mat(D - A), kRel, 0, &worst.D)) << "D (less the rotors) vs KDL JntToMass";
    // h can vanish (one joint): floored at 1e-3 |D| |qd|^2, h's natural scale being |dD/dq| |qd|^2.
    const double h_floor = std::max(1e-3 * max_abs(D_kdl) * s.qd.squaredNorm(), 1e-300);
    const Vec h_kdl = kdl.coriolis(s.q, s.qd);
    const Vec Cqd = dyngen::coriolis_matrix_newton_euler(a.model, s.q, s.qd) * s.qd;
    ASSERT_TRUE(near_largest(h_kdl, Cqd, kRel, h_floor, &worst.Cqd)) << "C qd vs KDL JntToCoriolis";
    ASSERT_TRUE(near_largest(h_kdl, dyngen::coriolis_centrifugal_newton_euler(a.model, s.q, s.qd), kRel, h_floor,
                             &worst.h))
        << "h vs KDL JntToCoriolis";
    ASSERT_TRUE(near_largest(kdl.gravity(s.q), dyngen::gravity_newton_euler(a.model, s.q), kRel, floor, &worst.g))
        << "g vs KDL JntToGravity";
  }
}

void report(const char* what, const Worst& w) {
  std::string s(what);
  report((s + ": D").c_str(), w.D, kRel);
  report((s + ": C qd").c_str(), w.Cqd, kRel);
  report((s + ": h").c_str(), w.h, kRel);
  report((s + ": g").c_str(), w.g, kRel);
}

TEST(DynamicsFamily, KdlOracleOnEveryRobotFile) {
  Seeded seeded(7001u);
  Worst worst;
  int i = 0;
  for (const Arm& a : robot_file_arms()) {
    expect_matches_kdl(a, seeded.rng, 1000, worst, i++);
    if (HasFailure()) return;
  }
  report("KDL, robot files", worst);
}

TEST(DynamicsFamily, KdlOracleOnUrdfArms) {
  Seeded seeded(7002u);
  Worst worst;
  for (const Arm& a : urdf_arms()) {
    expect_matches_kdl(a, seeded.rng, 1000, worst, 0);
    if (HasFailure()) return;
  }
  report("KDL, URDF arms", worst);
  if (!third_party_urdf_dir()) GTEST_SKIP() << "ur5_robot.urdf and panda.urdf not found in ../shared/urdf: skew_arm only";
}

TEST(DynamicsFamily, KdlOracleOnRandomArms) {
  Seeded seeded(7003u);
  Worst worst;
  int i = 0;
  for (const Arm& a : random_arms(seeded.rng)) {
    expect_matches_kdl(a, seeded.rng, 200, worst, i++);
    if (HasFailure()) return;
  }
  report("KDL, random arms", worst);
}

// The random arms exercise what they are meant to (so that the tests below do).
TEST(DynamicsFamily, RandomArmsCoverEveryFeature) {
  Seeded seeded(7003u);  // the arms of KdlOracleOnRandomArms and the tests below
  bool standard = false, modified = false, prismatic = false, general_twist = false, rotor = false, viscous = false,
       coulomb = false, longest = false;
  for (const Arm& a : random_arms(seeded.rng)) {
    standard |= a.robot.convention == Convention::standard;
    modified |= a.robot.convention == Convention::modified;
    longest |= a.robot.dof() >= 8;
    for (const LinkDescription& l : a.robot.links) {
      prismatic |= l.joint == JointType::prismatic;
      general_twist |= std::fmod(std::abs(l.alpha_deg), 90.0) != 0.0;
      rotor |= l.armature > 0;
      viscous |= l.viscous > 0;
      coulomb |= l.coulomb[0] != 0 || l.coulomb[1] != 0;
    }
  }
  EXPECT_TRUE(standard && modified && prismatic && general_twist && rotor && viscous && coulomb && longest);
}

// ---------------------------------------------------------------------------------------------
// 2. tau = D qdd + h + g + friction; 3. D D^-1 = I, forward dynamics inverts the inverse dynamics

struct WorstAlgebra {
  double split = 0, inverse = 0, fd = 0, aba = 0;
};

void expect_algebra(const Arm& a, std::mt19937& rng, int states, WorstAlgebra& worst) {
  const RobotDescription& r = a.robot;
  SCOPED_TRACE("arm " + describe_arm(r));
  const int n = r.dof();
  const Mat I = Mat::Identity(n, n);
  for (int k = 0; k < states; ++k) {
    const State s = random_state(r, rng);
    SCOPED_TRACE(describe(r, s, k));
    const Mat D = dyngen::composite_rigid_body_inertia(a.model, s.q);
    const Vec h = dyngen::coriolis_centrifugal_newton_euler(a.model, s.q, s.qd);
    const Vec g = dyngen::gravity_newton_euler(a.model, s.q);
    const Vec f = friction_of(r, s.qd);
    const Vec tau = dyngen::improved_newton_euler(a.model, s.q, s.qd, s.qdd);
    const Vec Dqdd = D * s.qdd;
    // Relative to the largest of the terms summed.
    const double terms = std::max({max_abs(Dqdd), max_abs(h), max_abs(g), max_abs(f), torque_floor(r)});
    ASSERT_TRUE(near_largest(tau, Vec(Dqdd + h + g + f), kRel, terms, &worst.split)) << "tau = D qdd + h + g + friction";

    // D X - I is the rounding of D X: up to about n eps |D| |X| (entries, not norms).
    const Mat X = dyngen::inverse_inertia_matrix(a.model, s.q);
    const double bound = max_abs(D) * max_abs(X);
    ASSERT_TRUE(near_largest(I, Mat(D * X), 1e-12, bound, &worst.inverse)) << "D D^-1 = I";
    ASSERT_TRUE(near_largest(I, Mat(X * D), 1e-12, bound, &worst.inverse)) << "D^-1 D = I";

    const auto composite = dyngen::forward_dynamics_composite(a.model, s.q, s.qd, tau);
    ASSERT_TRUE(near_largest(s.qdd, composite.qdd, kRel, 0, &worst.fd)) << "forward_dynamics(tau(qdd)) = qdd";
    if (k % 10 == 0) {
      ASSERT_EQ(dyngen::forward_dynamics(a.model, s.q, s.qd, tau), composite.qdd);
    }
    EXPECT_EQ(composite.pivots, dyngen::ldlt(D).d) << "the pivots are D's";
    const auto aba = dyngen::articulated_body(a.model, s.q, s.qd, tau);
    ASSERT_TRUE(near_largest(s.qdd, aba.qdd, kRel, 0, &worst.aba)) << "articulated_body(tau(qdd)) = qdd";
    for (int i = 0; i < n; ++i) ASSERT_GT(aba.pivots[i], 0.0) << "articulated-body pivot " << i + 1;
  }
}

void report(const char* what, const WorstAlgebra& w) {
  std::string s(what);
  report((s + ": tau = D qdd + h + g + f").c_str(), w.split, kRel);
  report((s + ": D D^-1 = I (of |D| |D^-1|)").c_str(), w.inverse, 1e-12);
  report((s + ": forward dynamics").c_str(), w.fd, kRel);
  report((s + ": articulated body").c_str(), w.aba, kRel);
}

TEST(DynamicsFamily, SplitInverseAndForwardOnRobotFilesAndUrdfArms) {
  Seeded seeded(7004u);
  WorstAlgebra worst;
  for (const auto& arms : {robot_file_arms(), urdf_arms()})
    for (const Arm& a : arms) {
      expect_algebra(a, seeded.rng, 1000, worst);
      if (HasFailure()) return;
    }
  report("robot files and URDF", worst);
}

TEST(DynamicsFamily, SplitInverseAndForwardOnRandomArms) {
  Seeded seeded(7003u);
  const std::vector<Arm> arms = random_arms(seeded.rng);
  WorstAlgebra worst;
  for (const Arm& a : arms) {
    expect_algebra(a, seeded.rng, 200, worst);
    if (HasFailure()) return;
  }
  report("random arms", worst);
}

// ---------------------------------------------------------------------------------------------
// 4. C qd = h, C + C^T = dD/dt (binary128 central differences of D along qd)

/// dD/dt = (D(q + e qd) - D(q - e qd)) / 2e in binary128: truncation e^2 |D'''| ~ 1e-24, rounding
/// 1e-34 / e ~ 1e-22.
Mat D_dot_quad(const Arm& a, const State& s) {
  const Q e = Q(1e-12);
  const QVec q = to_quad(s.q), qd = to_quad(s.qd);
  const QMat plus = dyngen::composite_rigid_body_inertia(a.quad, QVec(q + e * qd));
  const QMat minus = dyngen::composite_rigid_body_inertia(a.quad, QVec(q - e * qd));
  return to_double(QMat((plus - minus) / (Q(2) * e)));
}

void expect_christoffel(const Arm& a, std::mt19937& rng, int states, double& worst_h, double& worst_skew) {
  const RobotDescription& r = a.robot;
  SCOPED_TRACE("arm " + describe_arm(r));
  for (int k = 0; k < states; ++k) {
    const State s = random_state(r, rng);
    SCOPED_TRACE(describe(r, s, k));
    const Mat C = dyngen::coriolis_matrix_newton_euler(a.model, s.q, s.qd);
    const Vec h = dyngen::coriolis_centrifugal_newton_euler(a.model, s.q, s.qd);
    const Mat D = dyngen::composite_rigid_body_inertia(a.model, s.q);
    ASSERT_TRUE(near_largest(h, Vec(C * s.qd), kRel, 1e-3 * max_abs(D) * s.qd.squaredNorm(), &worst_h)) << "C qd = h";
    const Mat D_dot = D_dot_quad(a, s);
    ASSERT_TRUE(near_largest(D_dot, Mat(C + C.transpose()), kRel, 1e-3 * max_abs(D) * max_abs(s.qd), &worst_skew))
        << "C + C^T = dD/dt";
  }
}

TEST(DynamicsFamily, CoriolisMatrixIsTheChristoffelForm) {
  Seeded seeded(7005u);
  double worst_h = 0, worst_skew = 0;
  for (const auto& arms : {robot_file_arms(), urdf_arms()})
    for (const Arm& a : arms) {
      expect_christoffel(a, seeded.rng, 100, worst_h, worst_skew);
      if (HasFailure()) return;
    }
  for (const Arm& a : random_arms(seeded.rng)) {
    expect_christoffel(a, seeded.rng, 20, worst_h, worst_skew);
    if (HasFailure()) return;
  }
  report("C qd = h", worst_h, kRel);
  report("C + C^T = dD/dt (binary128 differences)", worst_skew, kRel);
}

// ---------------------------------------------------------------------------------------------
// 5. Derivatives against binary128 central differences

constexpr double kStep = 1e-10;  // truncation ~ 1e-20, rounding ~ 1e-34 / 1e-10 = 1e-24

/// Central difference of f (QVec -> QVec) at x, column j.
template <class F> Vec central(const F& f, const QVec& x, int j) {
  QVec plus = x, minus = x;
  plus[j] += Q(kStep);
  minus[j] -= Q(kStep);
  return to_double(QVec((f(plus) - f(minus)) / Q(2 * kStep)));
}

struct WorstDerivatives {
  double id_q = 0, id_qd = 0, fd_q = 0, fd_qd = 0, fd_tau = 0, fd_inv = 0;
};

void expect_derivatives(const Arm& a, std::mt19937& rng, int states, WorstDerivatives& w) {
  const RobotDescription& r = a.robot;
  SCOPED_TRACE("arm " + describe_arm(r));
  const int n = r.dof();
  const double floor = torque_floor(r);
  for (int k = 0; k < states; ++k) {
    const State s = state_away_from_rest(r, rng);
    SCOPED_TRACE(describe(r, s, k));
    const QVec q = to_quad(s.q), qd = to_quad(s.qd), qdd = to_quad(s.qdd);

    // Inverse dynamics.
    const auto id = dyngen::inverse_dynamics_derivatives(a.model, s.q, s.qd, s.qdd);
    Mat want_q(n, n), want_qd(n, n);
    for (int j = 0; j < n; ++j) {
      want_q.col(j) = central([&](const QVec& x) { return dyngen::improved_newton_euler(a.quad, x, qd, qdd); }, q, j);
      want_qd.col(j) = central([&](const QVec& x) { return dyngen::improved_newton_euler(a.quad, q, x, qdd); }, qd, j);
    }
    ASSERT_TRUE(near_by_row(want_q, id.dtau_dq, kRel, floor, &w.id_q)) << "d tau / dq";
    ASSERT_TRUE(near_by_row(want_qd, id.dtau_dqd, kRel, floor, &w.id_qd)) << "d tau / dqd";

    // Forward dynamics, at the torques of the state's acceleration.
    const Vec tau = dyngen::improved_newton_euler(a.model, s.q, s.qd, s.qdd);
    const QVec tau_q = to_quad(tau);
    const auto fd = dyngen::forward_dynamics_derivatives(a.model, s.q, s.qd, tau);
    Mat fd_q(n, n), fd_qd(n, n), fd_tau(n, n);
    for (int j = 0; j < n; ++j) {
      fd_q.col(j) = central([&](const QVec& x) { return dyngen::forward_dynamics(a.quad, x, qd, tau_q); }, q, j);
      fd_qd.col(j) = central([&](const QVec& x) { return dyngen::forward_dynamics(a.quad, q, x, tau_q); }, qd, j);
      fd_tau.col(j) = central([&](const QVec& x) { return dyngen::forward_dynamics(a.quad, q, qd, x); }, tau_q, j);
    }
    ASSERT_TRUE(near_by_row(fd_q, fd.dqdd_dq, kRel, 0, &w.fd_q)) << "d qdd / dq";
    ASSERT_TRUE(near_by_row(fd_qd, fd.dqdd_dqd, kRel, 0, &w.fd_qd)) << "d qdd / dqd";
    ASSERT_TRUE(near_by_row(fd_tau, fd.dqdd_dtau, kRel, 0, &w.fd_tau)) << "d qdd / d tau";
    ASSERT_TRUE(near_by_row(to_double(dyngen::inverse_inertia_matrix(a.quad, q)), fd.dqdd_dtau, kRel, 0, &w.fd_inv))
        << "d qdd / d tau = D^-1";
    EXPECT_EQ(fd.pivots, dyngen::ldlt(dyngen::composite_rigid_body_inertia(a.model, s.q)).d);
  }
}

void report(const char* what, const WorstDerivatives& w) {
  std::string s(what);
  report((s + ": d tau / dq").c_str(), w.id_q, kRel);
  report((s + ": d tau / dqd").c_str(), w.id_qd, kRel);
  report((s + ": d qdd / dq").c_str(), w.fd_q, kRel);
  report((s + ": d qdd / dqd").c_str(), w.fd_qd, kRel);
  report((s + ": d qdd / d tau").c_str(), w.fd_tau, kRel);
  report((s + ": d qdd / d tau = D^-1 (binary128)").c_str(), w.fd_inv, kRel);
}

TEST(DynamicsFamily, DerivativesMatchBinary128DifferencesOnRobotFilesAndUrdfArms) {
  Seeded seeded(7006u);
  WorstDerivatives worst;
  for (const auto& arms : {robot_file_arms(), urdf_arms()})
    for (const Arm& a : arms) {
      expect_derivatives(a, seeded.rng, 12, worst);
      if (HasFailure()) return;
    }
  report("robot files and URDF", worst);
}

TEST(DynamicsFamily, DerivativesMatchBinary128DifferencesOnRandomArms) {
  Seeded seeded(7003u);
  const std::vector<Arm> arms = random_arms(seeded.rng);
  WorstDerivatives worst;
  for (const Arm& a : arms) {
    expect_derivatives(a, seeded.rng, 4, worst);
    if (HasFailure()) return;
  }
  report("random arms", worst);
}

// ---------------------------------------------------------------------------------------------
// 6. The paper's Lagrange-Euler terms

struct WorstLagrange {
  double D = 0, h = 0, g = 0, C = 0;
};

void expect_lagrange_euler(const Arm& a, std::mt19937& rng, int states, WorstLagrange& w) {
  const RobotDescription& r = a.robot;
  SCOPED_TRACE("arm " + describe_arm(r));
  const double floor = torque_floor(r);
  for (int k = 0; k < states; ++k) {
    const State s = random_state(r, rng);
    SCOPED_TRACE(describe(r, s, k));
    const dyngen::LagrangeEulerKinematics<double> K(a.model, s.q);
    const Mat D = dyngen::inertia_matrix(a.model, K);
    ASSERT_TRUE(near_largest(D, dyngen::composite_rigid_body_inertia(a.model, s.q), kRel, 0, &w.D)) << "D";
    const double h_floor = std::max(1e-3 * max_abs(D) * s.qd.squaredNorm(), 1e-300);
    ASSERT_TRUE(near_largest(dyngen::coriolis_centrifugal(a.model, K, s.qd),
                             dyngen::coriolis_centrifugal_newton_euler(a.model, s.q, s.qd), kRel, h_floor, &w.h))
        << "h";
    ASSERT_TRUE(near_largest(dyngen::gravity_loading(a.model, K), dyngen::gravity_newton_euler(a.model, s.q), kRel, floor,
                             &w.g))
        << "g";
    ASSERT_TRUE(near_largest(dyngen::coriolis_matrix(a.model, K, s.qd),
                             dyngen::coriolis_matrix_newton_euler(a.model, s.q, s.qd), kRel,
                             1e-3 * max_abs(D) * max_abs(s.qd), &w.C))
        << "C";
  }
}

void report(const char* what, const WorstLagrange& w) {
  std::string s(what);
  report((s + ": D").c_str(), w.D, kRel);
  report((s + ": h").c_str(), w.h, kRel);
  report((s + ": g").c_str(), w.g, kRel);
  report((s + ": C").c_str(), w.C, kRel);
}

TEST(DynamicsFamily, NewtonEulerTermsAreThePapersLagrangeEulerTerms) {
  Seeded seeded(7007u);
  WorstLagrange worst;
  for (const auto& arms : {robot_file_arms(), urdf_arms()})
    for (const Arm& a : arms) {
      expect_lagrange_euler(a, seeded.rng, 50, worst);
      if (HasFailure()) return;
    }
  for (const Arm& a : random_arms(seeded.rng)) {
    expect_lagrange_euler(a, seeded.rng, 10, worst);
    if (HasFailure()) return;
  }
  report("Lagrange-Euler", worst);
}

// ---------------------------------------------------------------------------------------------
// 7. A singular D(q)
//
// The PUMA-600 with links 4 and 5 massless and no rotors: at q5 = 0 joint 6's axis z5 is joint
// 4's axis z3 ({3}R_5 = Rz(q4) Rx(-90) Rz(0) Rx(90) = Rz(q4)), so qd = (0, 0, 0, 1, 0, -1) moves
// nothing that has mass: D (e4 - e6) = 0. Every smaller null vector is excluded (joint 4 alone
// turns link 6 about its own z axis, Izz = 4e-5; joint 5 swings it): the null space is e4 - e6.
//   LDL^T in joint order: pivot j is det D[1..j] / det D[1..j-1]; D[1..j] is singular first
// for j = 6, the first leading block holding both joints 4 and 6: pivot 6 vanishes.
//   The articulated-body algorithm factorizes tip first: pivot i is det D[i..6] / det D[i+1..6];
// D[i..6] is singular first for i = 4: pivot 4 vanishes (the pivots of joints 1-3, computed
// through 1 / pivot 4, mean nothing).

Arm singular_puma(double q5, Vec& q) {
  RobotDescription r = dyngen::load_robot_file(std::string(DYNGEN_SOURCE_DIR) + "/robots/puma600.toml").robot;
  for (std::size_t i : {3u, 4u}) {
    r.links[i].mass = 0;
    r.links[i].com = {0, 0, 0};
    r.links[i].inertia = {0, 0, 0, 0, 0, 0};
  }
  for (auto& l : r.links) l.armature = 0;
  q = Vec(6);
  q << 0.3, -0.8, 1.1, 0.5, q5, -0.4;
  return make_arm(r);
}

dyngen::Ldlt<double> with_pivots(const Vec& d) {
  return {Mat::Identity(d.size(), d.size()), d, Vec(d.cwiseInverse())};
}

/// As dyngen::first_bad_pivot, tip first (n, n-1, ...): the first pivot not above rel * D_jj, or 0.
int first_bad_pivot_tip_first(const Vec& d, const Vec& diagonal, double rel) {
  for (int j = static_cast<int>(d.size()) - 1; j >= 0; --j)
    if (!(d[j] > rel * diagonal[j]) || !std::isfinite(d[j])) return j + 1;
  return 0;
}

TEST(DynamicsFamily, SingularPumaWithMasslessWristLinksHasTheExpectedZeroPivots) {
  Vec q;
  const Arm a = singular_puma(0.0, q);
  const Vec qd = Vec::Constant(6, 0.3), tau = Vec::Constant(6, 1.0);
  const Mat D = dyngen::composite_rigid_body_inertia(a.model, q);
  Vec null(6);
  null << 0, 0, 0, 1, 0, -1;
  EXPECT_LE(max_abs(Vec(D * null)), 1e-15 * max_abs(D)) << "D (e4 - e6) = 0\n" << D;

  // In binary128 the vanishing pivots are at rounding level, 1e-30 and below, the others not.
  const QMat Dq = dyngen::composite_rigid_body_inertia(a.quad, to_quad(q));
  const Vec d_quad = to_double(dyngen::ldlt(Dq).d);
  for (int j = 0; j < 5; ++j) EXPECT_GT(d_quad[j], 1e-6) << "binary128 LDL^T pivot " << j + 1;
  EXPECT_LT(std::abs(d_quad[5]), 1e-28) << "binary128 LDL^T pivot 6";

  const dyngen::Ldlt<double> F = dyngen::ldlt(D);
  std::printf("[  pivots  ] LDL^T at q5 = 0: %s\n", format_vector(F.d).c_str());
  const Vec diagonal = D.diagonal();
  EXPECT_EQ(dyngen::first_bad_pivot(F, diagonal), 6);  // the generator's threshold, 1e-12 D_jj
  EXPECT_EQ(dyngen::first_bad_pivot(F, diagonal, 1e-9), 6);
  const auto composite = dyngen::forward_dynamics_composite(a.model, q, qd, tau);
  EXPECT_EQ(dyngen::first_bad_pivot(with_pivots(composite.pivots), diagonal, 1e-9), 6);
  const auto derivatives = dyngen::forward_dynamics_derivatives(a.model, q, qd, tau);
  EXPECT_EQ(dyngen::first_bad_pivot(with_pivots(derivatives.pivots), diagonal, 1e-9), 6);

  const Vec aba = dyngen::articulated_body(a.model, q, qd, tau).pivots;
  std::printf("[  pivots  ] articulated body at q5 = 0: %s\n", format_vector(aba).c_str());
  EXPECT_EQ(first_bad_pivot_tip_first(aba, diagonal, 1e-9), 4);
}

TEST(DynamicsFamily, PumaWithMasslessWristLinksIsRegularAwayFromQ5Zero) {
  Vec q;
  const Arm a = singular_puma(0.7, q);
  const Vec qd = Vec::Constant(6, 0.3), tau = Vec::Constant(6, 1.0);
  const Mat D = dyngen::composite_rigid_body_inertia(a.model, q);
  const Vec diagonal = D.diagonal();
  const dyngen::Ldlt<double> F = dyngen::ldlt(D);
  EXPECT_EQ(dyngen::first_bad_pivot(F, diagonal, 1e-9), 0) << format_vector(F.d);
  EXPECT_EQ(dyngen::first_bad_pivot(
                with_pivots(dyngen::forward_dynamics_composite(a.model, q, qd, tau).pivots), diagonal, 1e-9),
            0);
  EXPECT_EQ(dyngen::first_bad_pivot(
                with_pivots(dyngen::forward_dynamics_derivatives(a.model, q, qd, tau).pivots), diagonal, 1e-9),
            0);
  const Vec aba = dyngen::articulated_body(a.model, q, qd, tau).pivots;
  EXPECT_EQ(first_bad_pivot_tip_first(aba, diagonal, 1e-9), 0) << format_vector(aba);
}

// ---------------------------------------------------------------------------------------------
// Issue #13: the family on arms of 8, 9 and 10 joints in both conventions (long_random_arms), by
// the same checks as above: KDL's D, C qd, h, g; tau = D qdd + h + g + f, D D^-1 = I, forward
// dynamics of tau(qdd) = qdd; C qd = h and C + C^T = dD/dt; the derivatives. D symmetric
// positive-definite: exactly symmetric as computed, and every LDL^T pivot positive.

std::vector<Arm> long_arms(std::mt19937& rng) {
  std::vector<Arm> arms;
  for (const RobotDescription& r : long_random_arms(rng)) arms.push_back(make_arm(r));
  return arms;
}

TEST(DynamicsFamily, RandomArmsOf8To10JointsCoverBothConventionsAndJointTypes) {
  Seeded seeded(7010u);
  const std::vector<Arm> arms = long_arms(seeded.rng);
  std::vector<int> dofs;
  for (const Arm& a : arms) {
    dofs.push_back(a.robot.dof());
    int revolute = 0;
    for (const LinkDescription& l : a.robot.links) revolute += l.joint == JointType::revolute;
    EXPECT_GT(revolute, 0) << a.robot.name;
    EXPECT_LT(revolute, a.robot.dof()) << a.robot.name;
  }
  EXPECT_EQ(dofs, (std::vector<int>{8, 9, 10, 8, 9, 10}));
  EXPECT_EQ(arms[0].robot.convention, Convention::standard);
  EXPECT_EQ(arms[3].robot.convention, Convention::modified);
}

TEST(DynamicsFamily, RandomArmsOf8To10Joints) {
  Seeded seeded(7010u);
  const std::vector<Arm> arms = long_arms(seeded.rng);
  Worst kdl;
  WorstAlgebra algebra;
  WorstDerivatives derivatives;
  double worst_h = 0, worst_skew = 0;
  int i = 0;
  for (const Arm& a : arms) {
    SCOPED_TRACE(a.robot.name);
    for (int k = 0; k < 20; ++k) {
      const State s = random_state(a.robot, seeded.rng);
      const Mat D = dyngen::composite_rigid_body_inertia(a.model, s.q);
      ASSERT_EQ(D, D.transpose()) << "D symmetric, " << describe(a.robot, s, k);
      const Vec pivots = dyngen::ldlt(D).d;
      for (int j = 0; j < a.robot.dof(); ++j) ASSERT_GT(pivots[j], 0.0) << "LDL^T pivot " << j + 1 << ", " << describe(a.robot, s, k);
    }
    expect_matches_kdl(a, seeded.rng, 50, kdl, i++);
    expect_algebra(a, seeded.rng, 50, algebra);
    expect_christoffel(a, seeded.rng, 10, worst_h, worst_skew);
    expect_derivatives(a, seeded.rng, 2, derivatives);
    if (HasFailure()) return;
  }
  report("KDL, 8-10 joints", kdl);
  report("8-10 joints", algebra);
  report("8-10 joints: C qd = h", worst_h, kRel);
  report("8-10 joints: C + C^T = dD/dt", worst_skew, kRel);
  report("8-10 joints", derivatives);
}

}  // namespace
}  // namespace dyngen_test
