// Physics that every correct inverse dynamics obeys, checked without any number copied from the
// code under test: the inertia matrix is symmetric positive definite and is what unit
// accelerations cost; gravity loading is the gradient of a potential energy computed from our
// own forward kinematics; energy balances along a trajectory; the Coriolis/centrifugal vector
// is quadratic in the velocity and consistent with the inertia matrix; friction is b o qd.
// D(q), h and G below are dyngen's Lagrange-Euler terms (inertia_matrix, coriolis_centrifugal,
// gravity_loading); tau is checked for every formulation.
#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <functional>

#include "dyngen/robot_file.hpp"
#include "test_support.hpp"

namespace dyngen_test {
namespace {

using dyngen::Formulation;
using dyngen::kFormulations;

constexpr double kRel = 1e-9;     // identities that hold exactly in exact arithmetic
constexpr double kFdRel = 1e-6;   // identities checked by central differences
constexpr double kStep = 1e-5;    // their step

Vec tau_of(Formulation f, const Model& m, const Vec& q, const Vec& qd, const Vec& qdd) {
  return dyngen::inverse_dynamics(f, m, q, qd, qdd);
}

/// h(q, qd) as formulation f sees it: tau(q, qd, 0) - tau(q, 0, 0) - friction(qd).
Vec coriolis_by(Formulation f, const RobotDescription& r, const Model& m, const Vec& q, const Vec& qd) {
  const int n = r.dof();
  return tau_of(f, m, q, qd, zeros(n)) - tau_of(f, m, q, zeros(n), zeros(n)) - friction_of(r, qd);
}

RobotDescription with_random_friction_and_armature(RobotDescription r, std::mt19937& rng) {
  std::uniform_real_distribution<double> u(0.1, 3.0);
  for (auto& l : r.links) {
    l.viscous = u(rng);
    l.armature = u(rng) / 10;
    l.coulomb = {u(rng), -u(rng)};
  }
  return r;
}

/// The arms every physics test runs on: the named ones, then random ones in both conventions.
void for_each_arm(std::uint32_t seed, int random_per_convention,
                  const std::function<void(const RobotDescription&, std::mt19937&)>& check) {
  Seeded seeded(seed);
  std::mt19937& rng = seeded.rng;
  std::vector<RobotDescription> arms = {puma600(), stanford_like(), modified_dh_arm()};
  for (int a = 0; a < random_per_convention; ++a) {
    arms.push_back(random_arm(rng, Convention::standard, a));
    arms.push_back(random_arm(rng, Convention::modified, a));
  }
  for (const RobotDescription& r : arms) {
    SCOPED_TRACE("arm " + describe_arm(r));
    check(r, rng);
    if (::testing::Test::HasFailure()) return;
  }
}

/// max_i |v_i|.
double inf_norm(const Vec& v) { return v.size() ? v.cwiseAbs().maxCoeff() : 0.0; }

// --- The checks, each on one arm at `states` random states -----------------------------------

void check_inertia_spd(const RobotDescription& r, std::mt19937& rng, int states) {
  const Model m = model_of(r);
  for (int k = 0; k < states; ++k) {
    const State s = random_state(r, rng);
    SCOPED_TRACE(describe(r, s, k));
    const Mat D = dyngen::inertia_matrix(m, s.q);
    const Eigen::MatrixXd Dx = D;
    const double scale = std::max(1.0, Dx.cwiseAbs().maxCoeff());
    EXPECT_LE((Dx - Dx.transpose()).cwiseAbs().maxCoeff(), 1e-12 * scale) << "D not symmetric:\n" << Dx;
    Eigen::LLT<Eigen::MatrixXd> llt(Dx);
    EXPECT_EQ(llt.info(), Eigen::Success) << "Cholesky of D failed:\n" << Dx;
    Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(0.5 * (Dx + Dx.transpose()));
    EXPECT_GT(eig.eigenvalues().minCoeff(), 0.0) << "eigenvalues " << eig.eigenvalues().transpose();
    if (::testing::Test::HasFailure()) return;
  }
}

void check_inertia_columns(const RobotDescription& r, std::mt19937& rng, int states) {
  const Model m = model_of(r);
  const int n = r.dof();
  for (int k = 0; k < states; ++k) {
    const State s = random_state(r, rng);
    SCOPED_TRACE(describe(r, s, k));
    const Mat D = dyngen::inertia_matrix(m, s.q);
    for (Formulation f : kFormulations) {
      const Vec t0 = tau_of(f, m, s.q, zeros(n), zeros(n));
      for (int j = 0; j < n; ++j)
        EXPECT_TRUE(vectors_near(D.col(j), Vec(tau_of(f, m, s.q, zeros(n), unit(n, j)) - t0), kRel))
            << dyngen::name(f) << ": tau(q, 0, e_" << j + 1 << ") - tau(q, 0, 0) vs column " << j + 1 << " of D";
    }
    if (::testing::Test::HasFailure()) return;
  }
}

void check_inertia_jacobians(const RobotDescription& r, std::mt19937& rng, int states) {
  const Model m = model_of(r);
  for (int k = 0; k < states; ++k) {
    const State s = random_state(r, rng);
    SCOPED_TRACE(describe(r, s, k));
    const Mat expected = jacobian_inertia_matrix(r, s.q);
    const Mat D = dyngen::inertia_matrix(m, s.q);
    const double err = (Eigen::MatrixXd(expected) - Eigen::MatrixXd(D)).cwiseAbs().maxCoeff();
    EXPECT_LE(err, kRel * std::max(1.0, Eigen::MatrixXd(expected).cwiseAbs().maxCoeff()))
        << "sum of Jacobian inertias:\n" << Eigen::MatrixXd(expected) << "\ndyngen D:\n" << Eigen::MatrixXd(D);
    if (::testing::Test::HasFailure()) return;
  }
}

void check_static_torques(const RobotDescription& r, std::mt19937& rng, int states) {
  const Model m = model_of(r);
  const int n = r.dof();
  for (int k = 0; k < states; ++k) {
    const State s = random_state(r, rng);
    SCOPED_TRACE(describe(r, s, k));
    const Vec G = dyngen::gravity_loading(m, s.q);
    for (Formulation f : kFormulations)
      EXPECT_TRUE(vectors_near(G, tau_of(f, m, s.q, zeros(n), zeros(n)), kRel)) << dyngen::name(f) << ": tau(q, 0, 0) vs G(q)";
    if (::testing::Test::HasFailure()) return;
  }
}

void check_gravity_gradient(const RobotDescription& r, std::mt19937& rng, int states) {
  const Model m = model_of(r);
  const int n = r.dof();
  for (int k = 0; k < states; ++k) {
    const State s = random_state(r, rng);
    SCOPED_TRACE(describe(r, s, k));
    Vec dP(n);
    for (int i = 0; i < n; ++i) {
      Vec qp = s.q, qm = s.q;
      qp[i] += kStep;
      qm[i] -= kStep;
      dP[i] = (potential_energy(r, qp) - potential_energy(r, qm)) / (2 * kStep);
    }
    EXPECT_TRUE(vectors_near(dP, dyngen::gravity_loading(m, s.q), kFdRel)) << "G(q) vs dP/dq";
    for (Formulation f : kFormulations)
      EXPECT_TRUE(vectors_near(dP, tau_of(f, m, s.q, zeros(n), zeros(n)), kFdRel)) << dyngen::name(f) << ": tau(q, 0, 0) vs dP/dq";
    if (::testing::Test::HasFailure()) return;
  }
}

/// q(t) = q0 + A o sin(w t + phi), per joint; prismatic joints stay inside [0.1, 1].
struct Trajectory {
  Vec q0, A, w, phi;
  Vec q(double t) const { return q0 + A.cwiseProduct((w * t + phi).array().sin().matrix()); }
  Vec qd(double t) const { return A.cwiseProduct(w).cwiseProduct((w * t + phi).array().cos().matrix()); }
  Vec qdd(double t) const {
    return -A.cwiseProduct(w).cwiseProduct(w).cwiseProduct((w * t + phi).array().sin().matrix());
  }
};

Trajectory random_trajectory(const RobotDescription& r, std::mt19937& rng) {
  std::uniform_real_distribution<double> u01(0.0, 1.0);
  auto uni = [&](double lo, double hi) { return lo + (hi - lo) * u01(rng); };
  const int n = r.dof();
  Trajectory tr{Vec(n), Vec(n), Vec(n), Vec(n)};
  for (int i = 0; i < n; ++i) {
    const bool rev = r.links[static_cast<std::size_t>(i)].joint == JointType::revolute;
    tr.q0[i] = rev ? uni(-std::numbers::pi, std::numbers::pi) : uni(0.45, 0.65);
    tr.A[i] = rev ? uni(0.2, 1.0) : uni(0.05, 0.3);
    tr.w[i] = uni(0.5, 2.0);
    tr.phi[i] = uni(0.0, 2 * std::numbers::pi);
  }
  return tr;
}

void check_power_balance(const RobotDescription& r, std::mt19937& rng, int samples) {
  const Model m = model_of(r);
  const Trajectory tr = random_trajectory(r, rng);
  auto energy = [&](double t) { return kinetic_energy(r, tr.q(t), tr.qd(t)) + potential_energy(r, tr.q(t)); };
  for (int k = 0; k < samples; ++k) {
    const double t = 0.37 * k;
    const State s{tr.q(t), tr.qd(t), tr.qdd(t)};
    SCOPED_TRACE("t = " + std::to_string(t) + ", trajectory q0 = " + format_vector(tr.q0) + ", A = " + format_vector(tr.A) +
                 ", w = " + format_vector(tr.w) + ", phi = " + format_vector(tr.phi));
    SCOPED_TRACE(describe(r, s, k));
    const double dE = (energy(t + kStep) - energy(t - kStep)) / (2 * kStep);
    for (Formulation f : kFormulations) {
      const Vec tau = tau_of(f, m, s.q, s.qd, s.qdd);
      const Vec work = tau - friction_of(r, s.qd);
      const double power = s.qd.dot(work);
      const double scale = std::max(1.0, s.qd.cwiseAbs().dot(work.cwiseAbs()));
      EXPECT_NEAR(dE, power, kFdRel * scale) << dyngen::name(f) << ": d(K+P)/dt vs qd^T (tau - b o qd)";
    }
    if (::testing::Test::HasFailure()) return;
  }
}

void check_coriolis_quadratic(const RobotDescription& r, std::mt19937& rng, int states) {
  const Model m = model_of(r);
  for (int k = 0; k < states; ++k) {
    const State s = random_state(r, rng);
    SCOPED_TRACE(describe(r, s, k));
    const Vec h_le = dyngen::coriolis_centrifugal(m, s.q, s.qd);
    for (double scale : {-1.0, 0.5, 2.0, 3.0}) {
      const Vec sqd = scale * s.qd;
      EXPECT_TRUE(vectors_near(Vec(scale * scale * h_le), dyngen::coriolis_centrifugal(m, s.q, sqd), kRel))
          << "coriolis_centrifugal, s = " << scale;
      for (Formulation f : kFormulations)
        EXPECT_TRUE(vectors_near(Vec(scale * scale * coriolis_by(f, r, m, s.q, s.qd)), coriolis_by(f, r, m, s.q, sqd), kRel))
            << dyngen::name(f) << ": h(q, s qd) vs s^2 h(q, qd), s = " << scale;
    }
    for (Formulation f : kFormulations)
      EXPECT_TRUE(vectors_near(h_le, coriolis_by(f, r, m, s.q, s.qd), kRel))
          << dyngen::name(f) << ": tau(q, qd, 0) - tau(q, 0, 0) - b o qd vs coriolis_centrifugal";
    if (::testing::Test::HasFailure()) return;
  }
}

/// dD/dt along qd at q, by central differences of the given D.
template <class InertiaFn> Mat inertia_rate(const InertiaFn& D, const Vec& q, const Vec& qd) {
  return (D(Vec(q + kStep * qd)) - D(Vec(q - kStep * qd))) / (2 * kStep);
}

void check_coriolis_power(const RobotDescription& r, std::mt19937& rng, int states) {
  const Model m = model_of(r);
  auto D = [&](const Vec& q) { return Mat(dyngen::inertia_matrix(m, q)); };
  for (int k = 0; k < states; ++k) {
    const State s = random_state(r, rng);
    SCOPED_TRACE(describe(r, s, k));
    const Mat Ddot = inertia_rate(D, s.q, s.qd);
    const double expected = 0.5 * s.qd.dot(Ddot * s.qd);
    const double scale = std::max(1.0, 0.5 * s.qd.cwiseAbs().dot(Ddot.cwiseAbs() * s.qd.cwiseAbs()));
    for (Formulation f : kFormulations) {
      const Vec h = coriolis_by(f, r, m, s.q, s.qd);
      EXPECT_NEAR(expected, s.qd.dot(h), kFdRel * std::max(scale, s.qd.cwiseAbs().dot(h.cwiseAbs())))
          << dyngen::name(f) << ": qd^T h vs 1/2 qd^T Ddot qd";
    }
    if (::testing::Test::HasFailure()) return;
  }
}

void check_coriolis_christoffel(const RobotDescription& r, std::mt19937& rng, int states) {
  const Model m = model_of(r);
  const int n = r.dof();
  auto D = [&](const Vec& q) { return jacobian_inertia_matrix(r, q); };
  for (int k = 0; k < states; ++k) {
    const State s = random_state(r, rng);
    SCOPED_TRACE(describe(r, s, k));
    // h_i = sum_j Ddot_ij qd_j - 1/2 qd^T (dD/dq_i) qd   (Lagrange's equations with K = 1/2 qd^T D qd)
    const Vec Ddot_qd = inertia_rate(D, s.q, s.qd) * s.qd;
    Vec expected(n), magnitude(n);
    for (int i = 0; i < n; ++i) {
      const Mat dD = inertia_rate(D, s.q, unit(n, i));
      const double second = 0.5 * s.qd.dot(dD * s.qd);
      expected[i] = Ddot_qd[i] - second;
      magnitude[i] = std::abs(Ddot_qd[i]) + std::abs(second);
    }
    const double tol = kFdRel * std::max(1.0, inf_norm(magnitude));
    for (Formulation f : kFormulations) {
      const Vec h = coriolis_by(f, r, m, s.q, s.qd);
      EXPECT_LE(inf_norm(Vec(h - expected)), tol)
          << dyngen::name(f) << ": h vs Ddot qd - 1/2 d(qd^T D qd)/dq\n  expected " << format_vector(expected)
          << "\n  got      " << format_vector(h);
    }
    if (::testing::Test::HasFailure()) return;
  }
}

void check_friction_and_armature(const RobotDescription& described, std::mt19937& rng, int states) {
  const RobotDescription r = with_random_friction_and_armature(described, rng);
  const Model with = model_of(r), without = model_of(without_friction_and_armature(r));
  for (int k = 0; k < states; ++k) {
    State s = random_state(r, rng);
    if (k % 4 == 0) s.qd[k % r.dof()] = 0.0;  // Coulomb friction is 0 at rest
    SCOPED_TRACE(describe(r, s, k));
    Vec expected = friction_of(r, s.qd);
    for (int i = 0; i < r.dof(); ++i) expected[i] += r.links[static_cast<std::size_t>(i)].armature * s.qdd[i];
    for (Formulation f : kFormulations)
      EXPECT_TRUE(vectors_near(expected, Vec(tau_of(f, with, s.q, s.qd, s.qdd) - tau_of(f, without, s.q, s.qd, s.qdd)), kRel))
          << dyngen::name(f) << ": tau with motor terms - tau without vs b o qd + Coulomb + armature o qdd";
    if (::testing::Test::HasFailure()) return;
  }
}

constexpr int kRandomArms = 15;  // per convention
constexpr int kStates = 40;

TEST(PhysicsInertia, InertiaMatrixIsSymmetricPositiveDefinite) {
  for_each_arm(101u, kRandomArms, [](const RobotDescription& r, std::mt19937& rng) { check_inertia_spd(r, rng, 4 * kStates); });
}

TEST(PhysicsInertia, InertiaMatrixColumnsAreTorquesOfUnitAccelerations) {
  for_each_arm(102u, kRandomArms, [](const RobotDescription& r, std::mt19937& rng) { check_inertia_columns(r, rng, kStates); });
}

TEST(PhysicsInertia, InertiaMatrixEqualsSumOfLinkJacobianInertias) {
  for_each_arm(103u, kRandomArms, [](const RobotDescription& r, std::mt19937& rng) { check_inertia_jacobians(r, rng, 4 * kStates); });
}

TEST(PhysicsGravity, StaticTorquesAreGravityLoading) {
  for_each_arm(104u, kRandomArms, [](const RobotDescription& r, std::mt19937& rng) { check_static_torques(r, rng, kStates); });
}

TEST(PhysicsGravity, GravityLoadingIsGradientOfPotentialEnergy) {
  for_each_arm(105u, kRandomArms, [](const RobotDescription& r, std::mt19937& rng) { check_gravity_gradient(r, rng, kStates); });
}

TEST(PhysicsEnergy, PowerBalanceAlongSmoothTrajectory) {
  for_each_arm(106u, kRandomArms, [](const RobotDescription& r, std::mt19937& rng) { check_power_balance(r, rng, kStates); });
}

TEST(PhysicsCoriolis, CoriolisIsQuadraticInVelocity) {
  for_each_arm(107u, kRandomArms, [](const RobotDescription& r, std::mt19937& rng) { check_coriolis_quadratic(r, rng, kStates); });
}

TEST(PhysicsCoriolis, CoriolisPowerIsHalfInertiaMatrixRate) {
  for_each_arm(108u, kRandomArms, [](const RobotDescription& r, std::mt19937& rng) { check_coriolis_power(r, rng, kStates); });
}

TEST(PhysicsCoriolis, CoriolisFollowsFromInertiaMatrixByLagrange) {
  for_each_arm(109u, kRandomArms, [](const RobotDescription& r, std::mt19937& rng) { check_coriolis_christoffel(r, rng, kStates); });
}

TEST(PhysicsFriction, FrictionAndRotorInertiaTermsAreTheRobotFilesDefinitions) {
  for_each_arm(110u, kRandomArms, [](const RobotDescription& r, std::mt19937& rng) { check_friction_and_armature(r, rng, kStates); });
}

// Our own kinematics and energy must themselves be right: a single pendulum and a lift.
TEST(PhysicsSelfCheck, IndependentKinematicsMatchClosedForms) {
  const double m = 2.0, l = 0.5, g = 9.81, Izz = 0.04;
  RobotDescription pend;
  pend.name = "pendulum";
  pend.gravity = {g, 0.0, 0.0};
  // Twist 90 deg: frame 1's y axis is the joint axis z0, so Iyy is the moment about the joint.
  pend.links = {make_link(R, 90.0, l, 0.0, 0.0, m, {0.0, 0.0, 0.0}, {0.01, Izz, 0.03, 0.0, 0.0, 0.0}, 0.0)};
  RobotDescription craig = pend;  // the same pendulum, frame 1 at the joint
  craig.convention = Convention::modified;
  craig.links[0].alpha_deg = 0.0;
  craig.links[0].a = 0.0;
  craig.links[0].com = {l, 0.0, 0.0};
  craig.links[0].inertia = {0.01, 0.03, Izz, 0.0, 0.0, 0.0};
  for (const RobotDescription* r : {&pend, &craig})
    for (double q : {-1.0, 0.0, 0.4, 2.5}) {
      SCOPED_TRACE(std::string(r->convention == Convention::standard ? "standard" : "modified") + " q = " + std::to_string(q));
      Vec Q(1);
      Q << q;
      EXPECT_NEAR(potential_energy(*r, Q), -m * g * l * std::cos(q), 1e-12);
      EXPECT_NEAR(jacobian_inertia_matrix(*r, Q)(0, 0), m * l * l + Izz, 1e-12);
    }
}

// Every robot file shipped in robots/, through the loader.
TEST(PhysicsRobotFiles, EveryRobotFileObeysPhysics) {
  Seeded seeded(111u);
  std::mt19937& rng = seeded.rng;
  const auto files = robot_files();
  ASSERT_FALSE(files.empty());
  for (const auto& path : files) {
    SCOPED_TRACE(path.string());
    dyngen::LoadResult loaded;
    ASSERT_NO_THROW(loaded = dyngen::load_robot_file(path.string()));
    const RobotDescription& r = loaded.robot;
    check_inertia_spd(r, rng, kStates);
    check_inertia_columns(r, rng, kStates);
    check_inertia_jacobians(r, rng, kStates);
    check_static_torques(r, rng, kStates);
    check_gravity_gradient(r, rng, kStates);
    check_power_balance(r, rng, kStates);
    check_coriolis_quadratic(r, rng, kStates);
    check_coriolis_power(r, rng, kStates);
    check_coriolis_christoffel(r, rng, kStates);
    check_friction_and_armature(r, rng, kStates);
    if (HasFailure()) return;
  }
}

// The C++ PUMA-600 of these tests is robots/puma600.toml, value for value.
TEST(PhysicsRobotFiles, Puma600HelperMatchesRobotFile) {
  const RobotDescription file =
      dyngen::load_robot_file((std::filesystem::path(DYNGEN_SOURCE_DIR) / "robots" / "puma600.toml").string()).robot;
  const RobotDescription mine = puma600();
  EXPECT_EQ(file.name, mine.name);
  EXPECT_EQ(file.convention, mine.convention);
  EXPECT_EQ(file.gravity, mine.gravity);
  ASSERT_EQ(file.dof(), mine.dof());
  for (int i = 0; i < mine.dof(); ++i) {
    SCOPED_TRACE("link " + std::to_string(i + 1));
    const auto &a = file.links[static_cast<std::size_t>(i)], &b = mine.links[static_cast<std::size_t>(i)];
    EXPECT_EQ(a.joint, b.joint);
    EXPECT_EQ(a.alpha_deg, b.alpha_deg);
    EXPECT_EQ(a.a, b.a);
    EXPECT_EQ(a.d, b.d);
    EXPECT_EQ(a.theta_deg, b.theta_deg);
    EXPECT_EQ(a.mass, b.mass);
    EXPECT_EQ(a.com, b.com);
    EXPECT_EQ(a.inertia, b.inertia);
    EXPECT_EQ(a.viscous, b.viscous);
  }
}

}  // namespace
}  // namespace dyngen_test
