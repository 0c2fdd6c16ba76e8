// The regressor (tau = Y pi, regressor.hpp and parameters.hpp) and the base parameters found
// from it numerically (base_parameters.hpp). Y pi is checked against every formulation, also at
// joints exactly at rest (Coulomb friction zero there); pi against with_parameters and linearity;
// the base set for full column rank and exact reconstruction on fresh states, stability across
// seeds, and its size against the upper bound that Khalil's grouping (grouped_parameters.hpp)
// gives. Mutation tests show that the rank and reconstruction checks can fail.
#include <Eigen/SVD>
#include <iostream>

#include "test_support.hpp"
#include "dyngen/base_parameters.hpp"
#include "dyngen/grouped_parameters.hpp"
#include "dyngen/regressor.hpp"
#include "dyngen/robot_file.hpp"

namespace dyngen_test {
namespace {

using dyngen::BaseParameters;
using dyngen::kParametersPerLink;
using Pi = dyngen::ParameterVector<double>;
using Y = dyngen::RegressorMatrix<double>;

constexpr double kAgreement = 1e-9;  // relative to max(1, |tau|)
// pi's order as documented (parameters.hpp, the README): written out here, not taken from the library.
enum : int { kM, kMx, kMy, kMz, kIxx, kIxy, kIyy, kIxz, kIyz, kIzz, kFv, kFcPos, kFcNeg, kIa };
int column(int link, int parameter) { return kParametersPerLink * (link - 1) + parameter; }

RobotDescription load(const std::string& file) {
  return dyngen::load_robot_file(std::string(DYNGEN_SOURCE_DIR) + "/robots/" + file).robot;
}

/// Random arms of both conventions, revolute and prismatic joints; every third one with
/// friction and armature on every joint (random_arm gives them to some joints only).
std::vector<RobotDescription> random_arms(std::mt19937& rng, int per_convention) {
  std::uniform_real_distribution<double> u(0.05, 2.0);
  std::vector<RobotDescription> arms;
  for (Convention c : {Convention::standard, Convention::modified})
    for (int a = 0; a < per_convention; ++a) {
      RobotDescription r = random_arm(rng, c, a);
      if (a % 3 == 0)
        for (auto& l : r.links) {
          l.viscous = u(rng);
          l.armature = u(rng);
          l.coulomb = {u(rng), -u(rng)};
        }
      arms.push_back(r);
    }
  return arms;
}

/// A random state; in every third state some joints exactly at rest (always joint k mod n), in
/// every seventh all of them.
State state_with_rests(const RobotDescription& r, std::mt19937& rng, int k) {
  State s = random_state(r, rng);
  const int n = r.dof();
  if (k % 3 == 1) {
    std::bernoulli_distribution rest(0.4);
    for (int j = 0; j < n; ++j)
      if (rest(rng) || j == k % n) s.qd[j] = 0.0;
  }
  if (k % 7 == 3) s.qd.setZero();
  return s;
}

Pi random_pi(int p, std::mt19937& rng) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Pi pi(p);
  for (int k = 0; k < p; ++k) pi[k] = u(rng);
  return pi;
}

/// The regressor stacked over `states` random states (random_state's ranges, not those of
/// find_base_parameters; some joints at rest).
Eigen::MatrixXd stacked_regressor(const RobotDescription& r, const Model& m, std::mt19937& rng, int states) {
  Eigen::MatrixXd W(states * m.n, kParametersPerLink * m.n);
  for (int k = 0; k < states; ++k) {
    const State s = state_with_rests(r, rng, k);
    W.middleRows(k * m.n, m.n) = dyngen::regressor(m, s.q, s.qd, s.qdd);
  }
  return W;
}

/// Singular values of W with every column scaled to unit norm (zero columns left out), relative to the largest.
Eigen::VectorXd scaled_singular_values(const Eigen::MatrixXd& W) {
  const Eigen::VectorXd norms = W.colwise().norm().transpose();
  std::vector<int> nonzero;
  for (int k = 0; k < W.cols(); ++k)
    if (norms[k] > 1e-10 * norms.maxCoeff()) nonzero.push_back(k);
  Eigen::MatrixXd S(W.rows(), static_cast<int>(nonzero.size()));
  for (int i = 0; i < S.cols(); ++i) S.col(i) = W.col(nonzero[static_cast<std::size_t>(i)]) / norms[nonzero[static_cast<std::size_t>(i)]];
  const Eigen::VectorXd sv = Eigen::JacobiSVD<Eigen::MatrixXd>(S).singularValues();
  return sv.size() ? Eigen::VectorXd(sv / sv[0]) : sv;
}

int numerical_rank(const Eigen::MatrixXd& W) {
  const Eigen::VectorXd sv = scaled_singular_values(W);
  return static_cast<int>((sv.array() > 1e-10).count());
}

/// Full column rank of the column-scaled matrix: smallest singular value / largest > 1e-10.
::testing::AssertionResult full_column_rank(const Eigen::MatrixXd& W) {
  if (W.cols() == 0) return ::testing::AssertionFailure() << "no columns";
  if (W.colwise().norm().minCoeff() == 0.0) return ::testing::AssertionFailure() << "a zero column";
  const Eigen::VectorXd sv = scaled_singular_values(W);
  if (sv.size() == W.cols() && sv[sv.size() - 1] > 1e-10) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << "smallest/largest singular value " << sv[sv.size() - 1] << " of "
                                       << W.cols() << " columns";
}

/// The base regressor stacked over the same rows as W.
Eigen::MatrixXd base_columns(const BaseParameters& b, const Eigen::MatrixXd& W) {
  Eigen::MatrixXd Wb(W.rows(), b.rank());
  for (int i = 0; i < b.rank(); ++i) Wb.col(i) = W.col(b.independent[static_cast<std::size_t>(i)]);
  return Wb;
}

/// Y_B (K pi) == Y pi at fresh states, for the arm's pi and random ones; through base_regressor.
/// K is rounded to 10 significant digits, a relative error up to 5e-10 in each entry, and in
/// oblique frames its entries can reach 1e5 and cancel: the tolerance is kAgreement relative to
/// max(1, |tau|, |Y_B| |K| |pi|), the bound on what the rounding can move.
::testing::AssertionResult reconstructs(const BaseParameters& b, const RobotDescription& r, const Model& m,
                                        std::mt19937& rng, int states) {
  const int p = kParametersPerLink * m.n;
  for (int k = 0; k < states; ++k) {
    const State s = state_with_rests(r, rng, k);
    const Y full = dyngen::regressor(m, s.q, s.qd, s.qdd);
    const Y base = dyngen::base_regressor(b, full);
    if (base.rows() != m.n || base.cols() != b.rank()) return ::testing::AssertionFailure() << "base regressor's size";
    for (const Pi& pi : {Pi(dyngen::parameter_vector(m)), random_pi(p, rng)}) {
      const Eigen::VectorXd pi_b = b.K * Eigen::VectorXd(pi);
      const Vec tau = full * pi, tau_b = base * pi_b;
      const Eigen::VectorXd bound = base.cwiseAbs() * (b.K.cwiseAbs() * pi.cwiseAbs());
      const double tol = kAgreement * std::max({1.0, tau.cwiseAbs().maxCoeff(), bound.maxCoeff()});
      const double err = (tau - tau_b).cwiseAbs().maxCoeff();
      if (!(err <= tol))
        return ::testing::AssertionFailure() << "Y_B K pi is off by " << err << " > " << tol << "\n  Y pi     "
                                             << format_vector(tau) << "\n  Y_B K pi " << format_vector(tau_b) << "\n  "
                                             << describe(r, s, k);
    }
  }
  return ::testing::AssertionSuccess();
}

// ---------------------------------------------------------------------------------------------
// Y pi = tau

void expect_regressor_is_every_formulation(const RobotDescription& r, std::mt19937& rng, int states) {
  const Model m = model_of(r);
  const int p = kParametersPerLink * m.n;
  const Pi pi = dyngen::parameter_vector(m);
  for (int k = 0; k < states; ++k) {
    const State s = state_with_rests(r, rng, k);
    const Y Yk = dyngen::regressor(m, s.q, s.qd, s.qdd);
    ASSERT_EQ(Yk.rows(), m.n);
    ASSERT_EQ(Yk.cols(), p);
    const Vec tau = Yk * pi;
    const Vec reference = dyngen::improved_newton_euler(m, s.q, s.qd, s.qdd);
    ASSERT_TRUE(vectors_near(reference, tau, kAgreement)) << describe(r, s, k) << "\n" << describe_arm(r);
    for (dyngen::Formulation f : dyngen::kFormulations)
      ASSERT_TRUE(vectors_near(dyngen::inverse_dynamics(f, m, s.q, s.qd, s.qdd), tau, kAgreement))
          << "Y pi vs " << dyngen::name(f) << ", " << describe(r, s, k) << "\n" << describe_arm(r);
    // And for parameters no body has (negative masses, any first moments): Y is the same.
    const Pi other = random_pi(p, rng);
    const Model m_other = dyngen::with_parameters(m, other);
    for (dyngen::Formulation f : dyngen::kFormulations)
      ASSERT_TRUE(vectors_near(dyngen::inverse_dynamics(f, m_other, s.q, s.qd, s.qdd), Yk * other, kAgreement))
          << "Y pi_random vs " << dyngen::name(f) << ", " << describe(r, s, k) << "\n" << describe_arm(r);
    // The joint terms' columns, from their definition: b qd, Coulomb by the sign of qd (none at rest), Ia qdd.
    for (int j = 1; j <= m.n; ++j) {
      const double qd = s.qd[j - 1];
      ASSERT_TRUE(Yk.col(column(j, kFv)) == qd * unit(m.n, j - 1)) << "fv" << j << ", " << describe(r, s, k);
      ASSERT_TRUE(Yk.col(column(j, kFcPos)) == (qd > 0 ? 1.0 : 0.0) * unit(m.n, j - 1)) << "fc+" << j << ", " << describe(r, s, k);
      ASSERT_TRUE(Yk.col(column(j, kFcNeg)) == (qd < 0 ? 1.0 : 0.0) * unit(m.n, j - 1)) << "fc-" << j << ", " << describe(r, s, k);
      ASSERT_TRUE(Yk.col(column(j, kIa)) == s.qdd[j - 1] * unit(m.n, j - 1)) << "Ia" << j << ", " << describe(r, s, k);
    }
  }
}

TEST(Regressor, TimesPiIsEveryFormulationOnEveryRobotFile) {
  Seeded seeded(1401);
  const auto files = robot_files();
  ASSERT_GE(files.size(), 5u);
  for (const auto& file : files) {
    SCOPED_TRACE(file.string());
    expect_regressor_is_every_formulation(dyngen::load_robot_file(file.string()).robot, seeded.rng, 60);
  }
}

TEST(Regressor, TimesPiIsEveryFormulationOnRandomArms) {
  Seeded seeded(1402);
  for (const RobotDescription& r : random_arms(seeded.rng, 12)) expect_regressor_is_every_formulation(r, seeded.rng, 15);
}

TEST(Regressor, ArmsWithFrictionReallyHaveItAtRestStates) {
  // The friction paths above are exercised: puma560 has Coulomb friction, and a joint at rest
  // gets none of it while the same joint moving gets fc+ or fc-.
  const Model m = model_of(load("puma560.toml"));
  ASSERT_NE(m.link(1).coulomb_positive, 0.0);
  Vec q = Vec::Constant(m.n, 0.3), qd = Vec::Zero(m.n), qdd = Vec::Zero(m.n);
  const double at_rest = dyngen::improved_newton_euler(m, q, qd, qdd)[0];
  qd[0] = 1e-9;
  EXPECT_NEAR(dyngen::improved_newton_euler(m, q, qd, qdd)[0] - at_rest, m.link(1).coulomb_positive, 1e-6);
  qd[0] = -1e-9;
  EXPECT_NEAR(dyngen::improved_newton_euler(m, q, qd, qdd)[0] - at_rest, m.link(1).coulomb_negative, 1e-6);
}

// ---------------------------------------------------------------------------------------------
// pi

void expect_torque_linear_in_pi(const RobotDescription& r, std::mt19937& rng, int states) {
  const Model m = model_of(r);
  const int p = kParametersPerLink * m.n;
  const Pi pi = dyngen::parameter_vector(m);
  const Pi pi1 = random_pi(p, rng), pi2 = random_pi(p, rng);
  ASSERT_TRUE(dyngen::parameter_vector(dyngen::with_parameters(m, pi1)) == pi1);
  const Model same = dyngen::with_parameters(m, pi), m1 = dyngen::with_parameters(m, pi1),
              m2 = dyngen::with_parameters(m, pi2);
  const double a = 0.7, b = -1.9;  // a + b != 1: an affine part (gravity outside pi) would show
  const Model m12 = dyngen::with_parameters(m, Pi(a * pi1 + b * pi2)), none = dyngen::with_parameters(m, Pi(Pi::Zero(p)));
  for (int k = 0; k < states; ++k) {
    const State s = state_with_rests(r, rng, k);
    for (dyngen::Formulation f : dyngen::kFormulations) {
      auto tau = [&](const Model& x) { return Vec(dyngen::inverse_dynamics(f, x, s.q, s.qd, s.qdd)); };
      ASSERT_TRUE(vectors_near(tau(m), tau(same), 1e-12)) << dyngen::name(f) << ", " << describe(r, s, k);
      const Vec t1 = tau(m1), t2 = tau(m2), combined = a * t1 + b * t2;
      const double scale = std::max(1.0, (a * t1).cwiseAbs().maxCoeff() + (b * t2).cwiseAbs().maxCoeff());
      ASSERT_LE((tau(m12) - combined).cwiseAbs().maxCoeff(), kAgreement * scale)
          << dyngen::name(f) << ", " << describe(r, s, k) << "\n" << describe_arm(r);
      ASSERT_TRUE(tau(none) == zeros(m.n)) << dyngen::name(f) << ": no parameters, no torque (gravity is in pi)";
    }
  }
}

TEST(Regressor, WithParametersRoundTripsAndTorqueIsLinearInPi) {
  Seeded seeded(1403);
  for (const auto& file : robot_files()) {
    SCOPED_TRACE(file.string());
    expect_torque_linear_in_pi(dyngen::load_robot_file(file.string()).robot, seeded.rng, 20);
  }
  for (const RobotDescription& r : random_arms(seeded.rng, 8)) expect_torque_linear_in_pi(r, seeded.rng, 8);
}

// ---------------------------------------------------------------------------------------------
// Base parameters

void expect_base_parameters_valid(const RobotDescription& r, std::mt19937& rng) {
  const Model m = model_of(r);
  const int p = kParametersPerLink * m.n;
  const BaseParameters b = dyngen::find_base_parameters(m);
  const int rank = b.rank();
  ASSERT_GT(rank, 0);
  ASSERT_TRUE(std::is_sorted(b.independent.begin(), b.independent.end()));
  ASSERT_TRUE(std::adjacent_find(b.independent.begin(), b.independent.end()) == b.independent.end());
  ASSERT_EQ(b.K.rows(), rank);
  ASSERT_EQ(b.K.cols(), p);
  for (int i = 0; i < rank; ++i) {
    ASSERT_EQ(b.K(i, b.independent[static_cast<std::size_t>(i)]), 1.0);
    for (int l = 0; l < rank; ++l) {
      if (l != i) {
        ASSERT_EQ(b.K(i, b.independent[static_cast<std::size_t>(l)]), 0.0);
      }
    }
  }
  // Fresh states (another seed and other ranges than find_base_parameters'), >= 3p rows.
  const Eigen::MatrixXd W = stacked_regressor(r, m, rng, (3 * p + m.n - 1) / m.n);
  ASSERT_TRUE(full_column_rank(base_columns(b, W))) << describe_arm(r);
  ASSERT_EQ(numerical_rank(W), rank) << "the dependent columns are dependent at these states too\n" << describe_arm(r);
  ASSERT_TRUE(reconstructs(b, r, m, rng, 10)) << describe_arm(r);
}

TEST(BaseParameters, FullRankAndReconstructTorquesOnEveryRobotFile) {
  Seeded seeded(1404);
  for (const auto& file : robot_files()) {
    SCOPED_TRACE(file.string());
    const RobotDescription r = dyngen::load_robot_file(file.string()).robot;
    expect_base_parameters_valid(r, seeded.rng);
    std::cout << "[ base     ] " << r.name << ": " << dyngen::find_base_parameters(model_of(r)).rank() << " of "
              << kParametersPerLink * r.dof() << " parameters\n";
  }
}

TEST(BaseParameters, FullRankAndReconstructTorquesOnRandomArms) {
  Seeded seeded(1405);
  for (const RobotDescription& r : random_arms(seeded.rng, 20)) {
    SCOPED_TRACE(r.name);
    expect_base_parameters_valid(r, seeded.rng);
  }
}

TEST(BaseParameters, SameForSeedsOneTwoThree) {
  for (const char* file : {"puma600.toml", "stanford.toml"}) {
    SCOPED_TRACE(file);
    const Model m = model_of(load(file));
    const BaseParameters b1 = dyngen::find_base_parameters(m, 1);
    for (unsigned seed : {2u, 3u}) {
      const BaseParameters b = dyngen::find_base_parameters(m, seed);
      ASSERT_EQ(b.independent, b1.independent) << "seed " << seed;
      EXPECT_LE((b.K - b1.K).cwiseAbs().maxCoeff(), 1e-8) << "seed " << seed;
    }
    // More samples per parameter: the same, too.
    const BaseParameters more = dyngen::find_base_parameters(m, 4, 8);
    ASSERT_EQ(more.independent, b1.independent);
    EXPECT_LE((more.K - b1.K).cwiseAbs().maxCoeff(), 1e-8);
  }
}

/// How many of the grouped inertial parameters (group_inertial_parameters of the arm's
/// kinematics with random pi) are nonzero, counted in frame i' (z on joint i's axis), where
/// Khalil's rules put their zeros. For every pi, Y pi = Y G pi with G pi zero outside these
/// entries, and frame i' is an invertible linear change of each link's ten parameters: so the
/// rank of Y's inertial columns is at most this count.
int grouped_nonzero_count(const Model& m, std::mt19937& rng) {
  const Model grouped = dyngen::group_inertial_parameters(dyngen::with_parameters(m, random_pi(kParametersPerLink * m.n, rng)));
  int count = 0;
  for (int i = 1; i <= m.n; ++i) {
    const auto& L = grouped.link(i);
    const auto b = dyngen::detail::moved<double>({L.mass, L.first_moment, L.I_o}, L.R_C, L.p_C);
    const double values[10] = {b.mass,      b.h(0),      b.h(1),      b.h(2),      b.I_o(0, 0),
                               b.I_o(0, 1), b.I_o(0, 2), b.I_o(1, 1), b.I_o(1, 2), b.I_o(2, 2)};
    for (double v : values) count += std::abs(v) > 1e-9;
  }
  return count;
}

/// The rank of the rigid-body (inertial) columns alone, by SVD at fresh states.
int rigid_body_rank(const RobotDescription& r, const Model& m, std::mt19937& rng) {
  const Eigen::MatrixXd W = stacked_regressor(r, m, rng, 4 * kParametersPerLink);
  Eigen::MatrixXd inertial(W.rows(), 10 * m.n);
  for (int j = 0; j < m.n; ++j) inertial.middleCols(10 * j, 10) = W.middleCols(kParametersPerLink * j, 10);
  return numerical_rank(inertial);
}

TEST(BaseParameters, NoMoreThanKhalilsGroupingLeavesOnAnyArm) {
  Seeded seeded(1406);
  std::vector<RobotDescription> arms;
  for (const auto& file : robot_files()) arms.push_back(dyngen::load_robot_file(file.string()).robot);
  for (const RobotDescription& r : random_arms(seeded.rng, 8)) arms.push_back(r);
  for (const RobotDescription& r : arms) {
    const Model m = model_of(r);
    const int rigid = rigid_body_rank(r, m, seeded.rng), bound = grouped_nonzero_count(m, seeded.rng);
    EXPECT_LE(rigid, bound) << describe_arm(r);
    // The base set holds the rigid-body rank, at most one more per joint term (fv, fc+, fc-,
    // Ia), and at least every joint's three friction terms: the rigid-body and Ia columns are
    // continuous and even in qd, fv is odd and continuous, fc+ - fc- = sign(qd_j) odd and
    // discontinuous, fc+ + fc- = [qd_j != 0] even and discontinuous (seen only at rest states).
    const int total = dyngen::find_base_parameters(m).rank();
    EXPECT_GE(total, rigid + 3 * m.n) << describe_arm(r);
    EXPECT_LE(total, rigid + 4 * m.n) << describe_arm(r);
  }
}

TEST(BaseParameters, Puma600Has36RigidBodyAnd58InAll) {
  Seeded seeded(1407);
  const RobotDescription r = load("puma600.toml");
  const Model m = model_of(r);
  const BaseParameters b = dyngen::find_base_parameters(m);
  RecordProperty("base_parameters", b.rank());
  for (int i = 0; i < b.rank(); ++i) std::cout << "[ puma600  ] " << b.describe(i) << "\n";
  // 36 by two independent bounds: Khalil's grouping leaves 1 parameter of link 1 (its inertia
  // about joint 1) and 7 of each of links 2-6 (all but m, mz, Iyy in frame i'), so at most 36;
  // and the rigid-body columns have rank 36 at fresh random states, so at least 36 (the number
  // usually quoted for a PUMA-like 6R arm with gravity).
  const int rigid = rigid_body_rank(r, m, seeded.rng);
  EXPECT_EQ(grouped_nonzero_count(m, seeded.rng), 36);
  EXPECT_EQ(rigid, 36);
  // In all: + fv, fc+, fc- of every joint + Ia3..Ia6. Ia1 acts as link 1's inertia about joint 1
  // does, and Ia2 as link 2's about joint 2 (axis 1 fixed and perpendicular to axis 2, so
  // omega_2 . z_1 = qd_2): both are absorbed.
  EXPECT_EQ(b.rank(), 36 + 18 + 4);
  int ia_kept = 0;
  for (int k : b.independent) ia_kept += k % kParametersPerLink == kIa;
  EXPECT_EQ(ia_kept, 4);
  // Link 1 turns about the fixed vertical axis 1 along which gravity acts: only its inertia about
  // that axis (frame 1's y, alpha_1 = -90 deg) moves a torque, its other nine parameters none.
  for (int c = 0; c < 10; ++c) {
    const bool identifiable = b.K.col(column(1, c)).cwiseAbs().maxCoeff() > 0;
    EXPECT_EQ(identifiable, c == kIyy) << dyngen::parameter_name(column(1, c));
  }
  ASSERT_EQ(b.independent.front(), column(1, kIyy));
  EXPECT_EQ(b.describe(0).rfind("Iyy1 + Ia1 - 0.186451 m2 + Iyy2", 0), 0u) << b.describe(0);  // a2^2 = 0.4318^2
  // Link 2's first moment about joint 2's axis: frame 2 is a2 = 0.4318 along x2 from it, and links 2-6's mass acts there.
  const auto mx2 = std::find(b.independent.begin(), b.independent.end(), column(2, kMx));
  ASSERT_NE(mx2, b.independent.end());
  EXPECT_EQ(b.describe(static_cast<int>(mx2 - b.independent.begin())),
            "mx2 + 0.4318 m2 + 0.4318 m3 + 0.4318 m4 + 0.4318 m5 + 0.4318 m6");
}

TEST(BaseParameters, StanfordHas33RigidBodyAnd55InAll) {
  Seeded seeded(1408);
  const RobotDescription r = load("stanford.toml");
  const Model m = model_of(r);
  // Grouping: link 1 keeps 1, revolute links 2, 4, 5, 6 keep 7 each, the prismatic link 3 only
  // its mass and first moment (4): 33, and the rank at fresh states is 33.
  EXPECT_EQ(grouped_nonzero_count(m, seeded.rng), 33);
  EXPECT_EQ(rigid_body_rank(r, m, seeded.rng), 33);
  // + 18 friction terms + Ia3..Ia6 (Ia1 and Ia2 absorbed as on the PUMA).
  EXPECT_EQ(dyngen::find_base_parameters(m).rank(), 33 + 18 + 4);
}

TEST(BaseParameters, CoulombPairAndConstantGravityStaySeparateBecauseOfRest) {
  // A prismatic joint 1 along gravity: link 1's weight is a constant torque on joint 1, and
  // fc+1 + fc-1 is 1 whenever joint 1 moves. Only at rest (Coulomb 0) do they differ, so m1,
  // fc+1 and fc-1 are three base parameters, not two.
  RobotDescription r = stanford_like();
  r.links[0].joint = JointType::prismatic;
  r.gravity = {0.0, 0.0, -9.80665};
  const Model m = model_of(r);
  const BaseParameters b = dyngen::find_base_parameters(m);
  for (int c : {kM, kFcPos, kFcNeg})
    EXPECT_NE(std::find(b.independent.begin(), b.independent.end(), column(1, c)), b.independent.end())
        << dyngen::parameter_name(column(1, c));
  Seeded seeded(1410);
  EXPECT_TRUE(reconstructs(b, r, m, seeded.rng, 30));
  // Moving states alone do not see it: rank one less.
  Eigen::MatrixXd W(40 * m.n, kParametersPerLink * m.n);
  for (int k = 0; k < 40; ++k) {
    const State s = random_state(r, seeded.rng);
    W.middleRows(k * m.n, m.n) = dyngen::regressor(m, s.q, s.qd, s.qdd);
  }
  EXPECT_EQ(numerical_rank(W), b.rank() - 1);
}

// ---------------------------------------------------------------------------------------------
// The checks can fail

TEST(BaseParameters, MutatedBaseSetsFailTheChecks) {
  Seeded seeded(1409);
  const RobotDescription r = load("puma600.toml");
  const Model m = model_of(r);
  const int p = kParametersPerLink * m.n;
  const BaseParameters b = dyngen::find_base_parameters(m);
  const Eigen::MatrixXd W = stacked_regressor(r, m, seeded.rng, (3 * p + m.n - 1) / m.n);
  const Eigen::MatrixXd Wb = base_columns(b, W);
  ASSERT_TRUE(full_column_rank(Wb));
  ASSERT_TRUE(reconstructs(b, r, m, seeded.rng, 5));

  // A duplicated column, and a combination of two columns, are found dependent.
  Eigen::MatrixXd duplicated(Wb.rows(), Wb.cols() + 1);
  duplicated << Wb, Wb.col(7);
  EXPECT_FALSE(full_column_rank(duplicated));
  Eigen::MatrixXd combined = Wb;
  combined.col(3) = 0.25 * Wb.col(10) - 3.0 * Wb.col(20);
  EXPECT_FALSE(full_column_rank(combined));
  // A base set that also keeps a dependent column (Ia1, absorbed into Iyy1): not full rank.
  BaseParameters with_dependent = b;
  with_dependent.independent.push_back(column(1, kIa));
  EXPECT_FALSE(full_column_rank(base_columns(with_dependent, W)));
  // A base set that keeps an unidentifiable one (m1): not full rank either.
  with_dependent.independent.back() = column(1, kM);
  EXPECT_FALSE(full_column_rank(base_columns(with_dependent, W)));

  // A base parameter dropped, or one coefficient of K off by 1e-4: the torques are not reproduced.
  BaseParameters dropped = b;
  // mx2 + 0.4318 (m2 + ... + m6): the arm's pi gives it a large value.
  const int d = static_cast<int>(std::find(b.independent.begin(), b.independent.end(), column(2, kMx)) - b.independent.begin());
  ASSERT_LT(d, b.rank());
  dropped.independent.erase(dropped.independent.begin() + d);
  Eigen::MatrixXd K(b.rank() - 1, p);
  K << b.K.topRows(d), b.K.bottomRows(b.rank() - 1 - d);
  dropped.K = K;
  EXPECT_FALSE(reconstructs(dropped, r, m, seeded.rng, 5));
  BaseParameters off = b;
  off.K(d, column(3, kM)) += 1e-4;
  EXPECT_FALSE(reconstructs(off, r, m, seeded.rng, 5));
}

}  // namespace
}  // namespace dyngen_test
