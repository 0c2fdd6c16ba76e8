// Shared helpers for the oracle and physics tests: robot descriptions written in C++ (so that
// the tests do not depend on the robot-file loader), seeded random arms and states, and an
// independent forward kinematics, potential energy and inertia matrix computed directly from a
// RobotDescription with plain Eigen (never from dyngen::Model).
#pragma once
#include <gtest/gtest.h>

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <iomanip>
#include <numbers>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "dyngen/formulations.hpp"
#include "dyngen/robot.hpp"

namespace dyngen_test {

using dyngen::Convention;
using dyngen::JointType;
using dyngen::LinkDescription;
using dyngen::RobotDescription;
using Vec = dyngen::JointVector<double>;
using Mat = dyngen::JointMatrix<double>;
using Model = dyngen::Model<double>;

// ---------------------------------------------------------------------------------------------
// Seeds

/// The seed for a test's random numbers: DYNGEN_TEST_SEED if set, else the given default.
/// Printed once, so that a failure can be reproduced.
inline std::uint32_t test_seed(std::uint32_t fallback) {
  std::uint32_t seed = fallback;
  if (const char* env = std::getenv("DYNGEN_TEST_SEED")) seed = static_cast<std::uint32_t>(std::strtoul(env, nullptr, 10));
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  std::printf("[   seed   ] %s.%s: %u (override with DYNGEN_TEST_SEED)\n", info ? info->test_suite_name() : "?",
              info ? info->name() : "?", static_cast<unsigned>(seed));
  return seed;
}

/// A test's random engine; while it lives, every failure message names the seed.
struct Seeded {
  explicit Seeded(std::uint32_t fallback)
      : seed(test_seed(fallback)), rng(seed), trace(__FILE__, __LINE__, "seed " + std::to_string(seed)) {}
  std::uint32_t seed;
  std::mt19937 rng;
  ::testing::ScopedTrace trace;
};

// ---------------------------------------------------------------------------------------------
// Robot descriptions

inline LinkDescription make_link(JointType joint, double alpha_deg, double a, double d, double theta_deg, double mass,
                                 std::array<double, 3> com, std::array<double, 6> inertia, double viscous) {
  LinkDescription l;
  l.joint = joint;
  l.alpha_deg = alpha_deg;
  l.a = a;
  l.d = d;
  l.theta_deg = theta_deg;
  l.mass = mass;
  l.com = com;
  l.inertia = inertia;
  l.viscous = viscous;
  return l;
}

constexpr JointType R = JointType::revolute;
constexpr JointType P = JointType::prismatic;

/// robots/puma600.toml, value for value.
inline RobotDescription puma600() {
  RobotDescription r;
  r.name = "puma600";
  r.convention = Convention::standard;
  r.gravity = {0.0, 0.0, -9.80665};
  r.links = {
      make_link(R, -90.0, 0.0, 0.0, 0.0, 0.0, {0.0, 0.0, 0.0}, {0.0, 0.35, 0.0, 0.0, 0.0, 0.0}, 0.0),
      make_link(R, 0.0, 0.4318, 0.0, 0.0, 17.4, {-0.3638, 0.006, 0.2275}, {0.13, 0.524, 0.539, 0.0, 0.0, 0.0}, 0.0),
      make_link(R, 90.0, 0.01905, 0.1253998, 0.0, 4.8, {-0.0203, -0.0141, 0.070}, {0.066, 0.086, 0.0125, 0.0, 0.0, 0.0},
                0.0),
      make_link(R, -90.0, 0.0, 0.4318, 0.0, 0.82, {0.0, 0.019, 0.0}, {1.8e-3, 1.3e-3, 1.8e-3, 0.0, 0.0, 0.0}, 0.0),
      make_link(R, 90.0, 0.0, 0.0, 0.0, 0.34, {0.0, 0.0, 0.0}, {0.3e-3, 0.4e-3, 0.3e-3, 0.0, 0.0, 0.0}, 0.0),
      make_link(R, 0.0, 0.0, 0.0, 0.0, 0.09, {0.0, 0.0, 0.032}, {0.15e-3, 0.15e-3, 0.04e-3, 0.0, 0.0, 0.0}, 0.0),
  };
  return r;
}

/// A Stanford-like arm (standard DH, joint 3 prismatic), with joint offsets, products of
/// inertia and viscous friction so that every term of the model is exercised.
inline RobotDescription stanford_like() {
  RobotDescription r;
  r.name = "stanford-like";
  r.convention = Convention::standard;
  r.gravity = {0.0, 0.0, -9.80665};
  r.links = {
      make_link(R, -90.0, 0.0, 0.412, 0.0, 9.29, {0.0, 0.0175, -0.1105}, {0.276, 0.255, 0.071, 0.0, 0.0, 0.0}, 0.8),
      make_link(R, 90.0, 0.0, 0.154, 0.0, 5.01, {0.0, -0.1054, 0.0}, {0.108, 0.018, 0.100, 0.002, -0.001, 0.003}, 0.6),
      make_link(P, 0.0, 0.0, 0.05, -90.0, 4.25, {0.0, 0.0, -0.3}, {2.51, 2.51, 0.006, 0.0, 0.01, -0.02}, 5.0),
      make_link(R, -90.0, 0.0, 0.0, 0.0, 1.08, {0.0, 0.092, -0.054}, {0.002, 0.001, 0.001, 0.0001, 0.0, 0.0}, 0.2),
      make_link(R, 90.0, 0.0, 0.0, 0.0, 0.63, {0.0, 0.0, 0.0566}, {0.003, 0.003, 0.0004, 0.0, 0.0, 0.0}, 0.1),
      make_link(R, 0.0, 0.0, 0.263, 0.0, 0.51, {0.0, 0.0, 0.1554}, {0.013, 0.013, 0.0003, 0.0, 0.0, 0.0}, 0.05),
  };
  return r;
}

/// A modified-DH (Craig) arm with a prismatic joint, offsets, and a base row with nonzero twist and
/// length (a tilted base: the base transform and the rotated gravity are exercised).
inline RobotDescription modified_dh_arm() {
  RobotDescription r;
  r.name = "modified-dh-arm";
  r.convention = Convention::modified;
  r.gravity = {0.0, 0.0, -9.80665};
  r.links = {
      make_link(R, -30.0, 0.1, 0.35, 0.0, 6.0, {0.0, 0.02, -0.1}, {0.10, 0.12, 0.05, 0.0, 0.0, 0.005}, 0.5),
      make_link(R, -90.0, 0.05, 0.0, -90.0, 4.0, {0.2, 0.0, 0.03}, {0.02, 0.15, 0.14, 0.004, 0.0, 0.0}, 0.4),
      make_link(P, 90.0, 0.1, 0.2, 0.0, 2.5, {0.0, 0.01, -0.15}, {0.05, 0.05, 0.004, 0.0, 0.001, 0.0}, 3.0),
      make_link(R, -90.0, 0.0, 0.15, 30.0, 1.2, {0.0, 0.03, 0.02}, {0.004, 0.003, 0.002, 0.0, 0.0, 0.0004}, 0.1),
      make_link(R, 90.0, 0.02, 0.0, 0.0, 0.6, {0.01, 0.0, 0.05}, {0.001, 0.0012, 0.0008, 0.0001, 0.0, 0.0}, 0.05),
  };
  return r;
}

/// A random rotation (uniform, from a normalized Gaussian quaternion).
inline Eigen::Matrix3d random_rotation(std::mt19937& rng) {
  std::normal_distribution<double> n(0.0, 1.0);
  Eigen::Quaterniond q(n(rng), n(rng), n(rng), n(rng));
  q.normalize();
  return q.toRotationMatrix();
}

/// A random arm of min_dof..max_dof joints (default 2..7; 8..kMaxDof for the long-arm tests of
/// issue #13, which the default range never reaches): random DH parameters (twists often exact multiples of 90 deg,
/// lengths and offsets often exactly zero), random mix of revolute and prismatic joints, random
/// masses, centres of mass and physically realizable (positive-definite, triangle-inequality)
/// inertias with random principal axes, random viscous friction and sometimes a tilted gravity.
inline RobotDescription random_arm(std::mt19937& rng, Convention convention, int index, int min_dof = 2,
                                   int max_dof = 7) {
  std::uniform_real_distribution<double> u01(0.0, 1.0);
  auto uni = [&](double lo, double hi) { return lo + (hi - lo) * u01(rng); };
  auto chance = [&](double p) { return u01(rng) < p; };
  auto angle = [&]() {
    static constexpr double kQuarter[] = {-180.0, -90.0, 0.0, 90.0, 180.0, 270.0};
    if (chance(0.6)) return kQuarter[std::uniform_int_distribution<int>(0, 5)(rng)];
    return uni(-180.0, 180.0);
  };
  auto length = [&]() { return chance(0.3) ? 0.0 : uni(-0.5, 0.5); };

  RobotDescription r;
  r.convention = convention;
  const int n = std::uniform_int_distribution<int>(min_dof, max_dof)(rng);
  r.name = std::string("random-") + (convention == Convention::standard ? "standard-" : "modified-") +
           std::to_string(index) + "-n" + std::to_string(n);
  if (chance(0.5)) {
    std::normal_distribution<double> g(0.0, 1.0);
    Eigen::Vector3d v(g(rng), g(rng), g(rng));
    v = 9.81 * v.normalized();
    r.gravity = {v.x(), v.y(), v.z()};
  }
  for (int i = 0; i < n; ++i) {
    LinkDescription l;
    l.joint = chance(0.65) ? JointType::revolute : JointType::prismatic;
    l.alpha_deg = angle();
    l.a = length();
    l.d = length();
    l.theta_deg = chance(0.4) ? 0.0 : angle();
    l.mass = uni(0.2, 10.0);
    l.com = {uni(-0.3, 0.3), uni(-0.3, 0.3), uni(-0.3, 0.3)};
    // Second moments about the principal axes, per unit mass; principal moments are sums of two.
    const double sx = uni(0.001, 0.05), sy = uni(0.001, 0.05), sz = uni(0.001, 0.05);
    const Eigen::Vector3d principal = l.mass * Eigen::Vector3d(sy + sz, sx + sz, sx + sy);
    const Eigen::Matrix3d Rp = random_rotation(rng);
    const Eigen::Matrix3d I = Rp * principal.asDiagonal() * Rp.transpose();
    l.inertia = {I(0, 0), I(1, 1), I(2, 2), I(0, 1), I(0, 2), I(1, 2)};
    l.viscous = chance(0.3) ? 0.0 : uni(0.0, 3.0);
    l.armature = chance(0.5) ? 0.0 : uni(0.0, 0.5);
    if (chance(0.5)) l.coulomb = {uni(0.0, 2.0), -uni(0.0, 2.0)};
    r.links.push_back(l);
  }
  return r;
}

/// Arms of exactly 8, 9 and 10 (= kMaxDof) joints in each convention, in that order: the lengths
/// the default random_arm range leaves out.
inline std::vector<RobotDescription> long_random_arms(std::mt19937& rng) {
  std::vector<RobotDescription> arms;
  for (Convention c : {Convention::standard, Convention::modified})
    for (int n = 8; n <= dyngen::kMaxDof; ++n) {
      RobotDescription r = random_arm(rng, c, n, n, n);
      // Mixed joint types whatever the seed: one joint flipped when the draw gave only one kind
      // (0.65^8 = 3% of draws are all revolute).
      const auto revolute = std::count_if(r.links.begin(), r.links.end(),
                                          [](const LinkDescription& l) { return l.joint == JointType::revolute; });
      if (revolute == 0 || revolute == n) {
        LinkDescription& l = r.links[static_cast<std::size_t>(n / 2)];
        l.joint = l.joint == JointType::revolute ? JointType::prismatic : JointType::revolute;
      }
      arms.push_back(r);
    }
  return arms;
}

inline RobotDescription without_friction_and_armature(RobotDescription r) {
  for (auto& l : r.links) {
    l.viscous = 0.0;
    l.armature = 0.0;
    l.coulomb = {0.0, 0.0};
  }
  return r;
}

/// b qd + Coulomb friction of every joint, written here from the robot file's definition.
inline Vec friction_of(const RobotDescription& r, const Vec& qd) {
  Vec t(r.dof());
  for (int i = 0; i < r.dof(); ++i) {
    const LinkDescription& l = r.links[static_cast<std::size_t>(i)];
    t[i] = l.viscous * qd[i] + (qd[i] > 0 ? l.coulomb[0] : qd[i] < 0 ? l.coulomb[1] : 0.0);
  }
  return t;
}

inline Model model_of(const RobotDescription& r) { return dyngen::build_model<double>(r); }

/// Every robot file in robots/, sorted.
inline std::vector<std::filesystem::path> robot_files() {
  std::vector<std::filesystem::path> files;
  for (const auto& e : std::filesystem::directory_iterator(std::filesystem::path(DYNGEN_SOURCE_DIR) / "robots"))
    if (e.is_regular_file() && e.path().extension() == ".toml") files.push_back(e.path());
  std::sort(files.begin(), files.end());
  return files;
}

// ---------------------------------------------------------------------------------------------
// States

struct State {
  Vec q, qd, qdd;
};

/// q in [-pi, pi] (prismatic: [0.1, 1]), qd in [-2, 2], qdd in [-5, 5].
inline State random_state(const RobotDescription& r, std::mt19937& rng) {
  std::uniform_real_distribution<double> u01(0.0, 1.0);
  auto uni = [&](double lo, double hi) { return lo + (hi - lo) * u01(rng); };
  const int n = r.dof();
  State s{Vec(n), Vec(n), Vec(n)};
  for (int i = 0; i < n; ++i) {
    s.q[i] = r.links[static_cast<std::size_t>(i)].joint == JointType::revolute ? uni(-std::numbers::pi, std::numbers::pi)
                                                                               : uni(0.1, 1.0);
    s.qd[i] = uni(-2.0, 2.0);
    s.qdd[i] = uni(-5.0, 5.0);
  }
  return s;
}

inline std::string format_vector(const Vec& v) {
  std::ostringstream os;
  os << std::setprecision(17) << "[";
  for (int i = 0; i < v.size(); ++i) os << (i ? ", " : "") << v[i];
  os << "]";
  return os.str();
}

/// The arm's rows, for failure messages about random arms.
inline std::string describe_arm(const RobotDescription& r) {
  std::ostringstream os;
  os << std::setprecision(17) << r.name << " (" << (r.convention == Convention::standard ? "standard" : "modified")
     << " DH, gravity [" << r.gravity[0] << ", " << r.gravity[1] << ", " << r.gravity[2] << "])";
  for (const LinkDescription& l : r.links) {
    os << "\n    " << (l.joint == JointType::revolute ? "R" : "P") << " alpha " << l.alpha_deg << " a " << l.a << " d "
       << l.d << " theta " << l.theta_deg << " m " << l.mass << " com [" << l.com[0] << ", " << l.com[1] << ", "
       << l.com[2] << "] I [";
    for (std::size_t k = 0; k < 6; ++k) os << (k ? ", " : "") << l.inertia[k];
    os << "] b " << l.viscous;
  }
  return os.str();
}

inline std::string describe(const RobotDescription& r, const State& s, int index) {
  return r.name + " state #" + std::to_string(index) + ": q = " + format_vector(s.q) + ", qd = " + format_vector(s.qd) +
         ", qdd = " + format_vector(s.qdd);
}

inline Vec zeros(int n) { return Vec::Zero(n); }
inline Vec unit(int n, int j) {
  Vec e = Vec::Zero(n);
  e[j] = 1.0;
  return e;
}

/// |expected - got| <= rel * max(1, |expected|_inf), component-wise.
inline ::testing::AssertionResult vectors_near(const Vec& expected, const Vec& got, double rel) {
  if (expected.size() != got.size())
    return ::testing::AssertionFailure() << "size " << got.size() << " != " << expected.size();
  const double tol = rel * std::max(1.0, expected.cwiseAbs().maxCoeff());
  const double err = (expected - got).cwiseAbs().maxCoeff();
  if (err <= tol) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << "max error " << err << " > " << tol << "\n  expected " << format_vector(expected)
                                       << "\n  got      " << format_vector(got);
}

// ---------------------------------------------------------------------------------------------
// Independent kinematics, written directly from the DH rows (no dyngen::Model).

struct Pose {
  Eigen::Matrix3d R = Eigen::Matrix3d::Identity();
  Eigen::Vector3d p = Eigen::Vector3d::Zero();
  Pose operator*(const Pose& o) const { return {R * o.R, R * o.p + p}; }
};
inline double radians(double deg) { return deg * std::numbers::pi / 180.0; }
inline Pose rz(double rad) { return {Eigen::AngleAxisd(rad, Eigen::Vector3d::UnitZ()).toRotationMatrix(), {0, 0, 0}}; }
inline Pose rx(double rad) { return {Eigen::AngleAxisd(rad, Eigen::Vector3d::UnitX()).toRotationMatrix(), {0, 0, 0}}; }
inline Pose tz(double z) { return {Eigen::Matrix3d::Identity(), {0, 0, z}}; }
inline Pose tx(double x) { return {Eigen::Matrix3d::Identity(), {x, 0, 0}}; }

struct Kinematics {
  std::vector<Pose> link;              // pose of the frame link i's com and inertia are given in
  std::vector<Eigen::Vector3d> axis;   // joint i's axis (unit), base coordinates
  std::vector<Eigen::Vector3d> point;  // a point on joint i's axis, base coordinates
  std::vector<Eigen::Vector3d> com;    // centre of mass of link i, base coordinates
};

/// Standard (Paul): {i-1}T_i = Rz(theta + q) Tz(d + q) Tx(a) Rx(alpha), joint i moves about/along
/// z_{i-1}. Modified (Craig): {i-1}T_i = Rx(alpha_{i-1}) Tx(a_{i-1}) Rz(theta_i + q) Tz(d_i + q),
/// joint i moves about/along z_i. The file's com and inertia are given in frame i.
inline Kinematics forward_kinematics(const RobotDescription& r, const Vec& q) {
  Kinematics k;
  Pose T;
  for (int i = 0; i < r.dof(); ++i) {
    const LinkDescription& l = r.links[static_cast<std::size_t>(i)];
    const bool rev = l.joint == JointType::revolute;
    const double theta = radians(l.theta_deg) + (rev ? q[i] : 0.0);
    const double d = l.d + (rev ? 0.0 : q[i]);
    if (r.convention == Convention::standard) {
      k.axis.push_back(T.R.col(2));
      k.point.push_back(T.p);
      T = T * rz(theta) * tz(d) * tx(l.a) * rx(radians(l.alpha_deg));
    } else {
      T = T * rx(radians(l.alpha_deg)) * tx(l.a) * rz(theta) * tz(d);
      k.axis.push_back(T.R.col(2));
      k.point.push_back(T.p);
    }
    k.link.push_back(T);
    k.com.push_back(T.R * Eigen::Vector3d(l.com[0], l.com[1], l.com[2]) + T.p);
  }
  return k;
}

inline Eigen::Vector3d gravity_of(const RobotDescription& r) { return {r.gravity[0], r.gravity[1], r.gravity[2]}; }

/// P(q) = -sum_j m_j g^T c_j(q).
inline double potential_energy(const RobotDescription& r, const Vec& q) {
  const Kinematics k = forward_kinematics(r, q);
  double P = 0.0;
  for (int j = 0; j < r.dof(); ++j) P -= r.links[static_cast<std::size_t>(j)].mass * gravity_of(r).dot(k.com[j]);
  return P;
}

inline Eigen::Matrix3d inertia_tensor(const LinkDescription& l) {
  const auto& t = l.inertia;
  Eigen::Matrix3d I;
  I << t[0], t[3], t[4], t[3], t[1], t[5], t[4], t[5], t[2];
  return I;
}

/// D(q) = sum_j m_j Jv_j^T Jv_j + Jw_j^T I_j Jw_j + diag(armature), from geometric Jacobians of
/// each link's COM.
inline Mat jacobian_inertia_matrix(const RobotDescription& r, const Vec& q) {
  const int n = r.dof();
  const Kinematics k = forward_kinematics(r, q);
  Mat D = Mat::Zero(n, n);
  for (int j = 0; j < n; ++j) {
    const LinkDescription& l = r.links[static_cast<std::size_t>(j)];
    Eigen::Matrix<double, 3, Eigen::Dynamic> Jv = Eigen::Matrix<double, 3, Eigen::Dynamic>::Zero(3, n);
    Eigen::Matrix<double, 3, Eigen::Dynamic> Jw = Eigen::Matrix<double, 3, Eigen::Dynamic>::Zero(3, n);
    for (int i = 0; i <= j; ++i) {
      if (r.links[static_cast<std::size_t>(i)].joint == JointType::revolute) {
        Jw.col(i) = k.axis[i];
        Jv.col(i) = k.axis[i].cross(k.com[j] - k.point[i]);
      } else {
        Jv.col(i) = k.axis[i];
      }
    }
    const Eigen::Matrix3d I0 = k.link[j].R * inertia_tensor(l) * k.link[j].R.transpose();
    D += l.mass * Jv.transpose() * Jv + Jw.transpose() * I0 * Jw;
    D(j, j) += l.armature;  // the rotor, turning with the joint's own velocity
  }
  return D;
}

/// K = 1/2 qd^T D(q) qd with the independent D.
inline double kinetic_energy(const RobotDescription& r, const Vec& q, const Vec& qd) {
  return 0.5 * qd.dot(jacobian_inertia_matrix(r, q) * qd);
}

}  // namespace dyngen_test
