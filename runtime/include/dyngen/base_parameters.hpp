// The base parameters: the minimal set of combinations of pi (parameters.hpp) that the torques
// depend on, pi_B = K pi with tau = Y pi = Y_B pi_B, Y_B the columns of Y kept. W. Khalil and
// J.-F. Kleinfinger ("Minimum operations and minimum parameters of the dynamic models of tree
// structure robots", IEEE J. Robotics and Automation 3(6), 1987) group them symbolically
// (grouped_parameters.hpp has their general rules). Here they are found
// numerically, as in M. Gautier, "Numerical calculation of the base inertial parameters of
// robots", J. Robotic Systems 8(4), 1991 (QR of the regressor stacked over random samples):
//  1. Stack Y(q, qd, qdd) over ceil(samples_per_parameter p / n) random states (q uniform in
//     [-3, 3], qd and qdd in [-2, 2], from std::mt19937 seeded with `seed` through
//     detail::uniform, not std::uniform_real_distribution, whose output the standard leaves to
//     the library): >= samples_per_parameter p rows.
//     In every third state about half the joints are exactly at rest, where Coulomb friction is
//     0: at moving joints only, fc+ + fc- of a joint would be 1 at every sample, and so look
//     dependent on a constant torque (gravity along a prismatic joint 1), which it is not.
//  2. Scale every column to unit norm; a column of norm <= 1e-10 of the largest is zero: its
//     parameter does not act on the torques (unidentifiable) and is never kept.
//  3. Go through the columns in a fixed priority order (links 1..n; in each link Ixx, Ixy, Ixz,
//     Iyz, Izz, mx, my, Iyy, mz, m, Ia, fv, fc+, fc-: second moments before first moments and
//     the mass, so that, as in Khalil's rules, link j's mass is absorbed into the links before it;
//     which inertia and first-moment terms go depends on the frame, Izz3 and my3 on the PUMA-600)
//     and keep a column iff its residual after modified Gram-Schmidt against the kept ones (with
//     one reorthogonalisation) is > 1e-8 of it.
//  4. independent = the kept columns, increasing. For each other column d, solve Y_B beta_d = Y_d
//     by least squares (column-pivoting Householder QR on the unscaled stacked Y_B): K = identity
//     on the kept columns, beta_d on column d. Entries below 1e-10 are snapped to 0 and every
//     entry is rounded to the shortest decimal within 1e-11 of it (relative), which takes off
//     most of the sampling and rounding noise (about 1e-14, different between machines). The
//     generator does not emit this K where it can compute K exactly
//     (generator/exact_base_parameters.cpp); test_base_parameters_exact.cpp holds this one to
//     the exact K to 1e-9 and to the same base set.
// Y depends on the kinematics and gravity only, so the base set is that of the arm's geometry;
// pi enters only through pi_B = K pi. Host code: heap and dynamic Eigen matrices.
#pragma once
#include <Eigen/QR>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <random>
#include <string>
#include <vector>

#include "dyngen/parameters.hpp"
#include "dyngen/regressor.hpp"

namespace dyngen {

struct BaseParameters {
  std::vector<int> independent;  // indices into pi of the columns of Y kept, increasing
  Eigen::MatrixXd K;             // r x p: pi_B = K pi; K(i, independent[i]) = 1
  int rank() const { return static_cast<int>(independent.size()); }

  /// Base parameter i as "Izz1 + 0.1854 m2 - Ia1 ...": parameter_name()s, coefficients %.6g
  /// (none written for +-1), terms below 1e-12 left out.
  std::string describe(int i) const {
    std::string s = parameter_name(independent[static_cast<std::size_t>(i)]);
    for (int k = 0; k < K.cols(); ++k) {
      const double c = K(i, k);
      if (k == independent[static_cast<std::size_t>(i)] || std::abs(c) < 1e-12) continue;
      s += c < 0 ? " - " : " + ";
      if (std::abs(c) != 1.0) {
        char buf[32];
        std::snprintf(buf, sizeof buf, "%.6g ", std::abs(c));
        s += buf;
      }
      s += parameter_name(k);
    }
    return s;
  }
};

namespace detail {
/// The shortest decimal (1 to 17 significant digits) within 1e-11 |x| of x, through decimal
/// text, the same on every machine.
inline double round_to_short_decimal(double x) {
  char buf[40];
  for (int digits = 1; digits < 17; ++digits) {
    std::snprintf(buf, sizeof buf, "%.*e", digits - 1, x);
    const double y = std::strtod(buf, nullptr);
    if (std::abs(y - x) <= 1e-11 * std::abs(x)) return y;
  }
  return x;
}

/// A number in [lo, hi) from rng, the same for every standard library: 32 random bits k give
/// lo + (hi - lo) k / 2^32, exact for the small integer bounds used here (no rounding, so no
/// difference from fused multiply-adds either).
inline double uniform(std::mt19937& rng, double lo, double hi) {
  return lo + (hi - lo) * (static_cast<double>(rng()) / 4294967296.0);
}
}  // namespace detail

/// The base parameters of arm (see above), deterministic given seed.
inline BaseParameters find_base_parameters(const Model<double>& arm, unsigned seed = 1, int samples_per_parameter = 4) {
  const int n = arm.n, p = kParametersPerLink * n;
  const int states = (samples_per_parameter * p + n - 1) / n;
  std::mt19937 rng(seed);
  auto angle = [&] { return detail::uniform(rng, -3.0, 3.0); };
  auto rate = [&] { return detail::uniform(rng, -2.0, 2.0); };
  Eigen::MatrixXd W(states * n, p);  // the stacked regressor
  for (int s = 0; s < states; ++s) {
    JointVector<double> q(n), qd(n), qdd(n);
    for (int j = 0; j < n; ++j) q[j] = angle();
    for (int j = 0; j < n; ++j) qd[j] = rate();
    if (s % 3 == 2)  // some joints exactly at rest, where Coulomb friction is 0 (see above)
      for (int j = 0; j < n; ++j)
        if (rng() % 2) qd[j] = 0.0;
    for (int j = 0; j < n; ++j) qdd[j] = rate();
    W.middleRows(s * n, n) = regressor(arm, q, qd, qdd);
  }
  const Eigen::VectorXd norms = W.colwise().norm().transpose();
  const double largest = norms.maxCoeff();

  BaseParameters b;
  std::vector<Eigen::VectorXd> basis;  // orthonormal basis of the kept (scaled) columns
  for (int j = 0; j < n; ++j)
    for (int c : kBaseParameterPriority) {
      const int k = kParametersPerLink * j + c;
      if (!(norms[k] > 1e-10 * largest)) continue;  // a zero column
      Eigen::VectorXd v = W.col(k) / norms[k];
      for (int pass = 0; pass < 2; ++pass)
        for (const Eigen::VectorXd& e : basis) v -= e.dot(v) * e;
      const double residual = v.norm();
      if (residual <= 1e-8) continue;
      basis.push_back(v / residual);
      b.independent.push_back(k);
    }
  std::sort(b.independent.begin(), b.independent.end());

  const int r = b.rank();
  b.K = Eigen::MatrixXd::Zero(r, p);
  if (r == 0) return b;
  Eigen::MatrixXd Wb(W.rows(), r);
  for (int i = 0; i < r; ++i) Wb.col(i) = W.col(b.independent[static_cast<std::size_t>(i)]);
  const Eigen::MatrixXd beta = Wb.colPivHouseholderQr().solve(W);  // r x p; identity on the kept columns
  for (int k = 0; k < p; ++k) {
    if (!(norms[k] > 1e-10 * largest)) continue;  // unidentifiable: in no base parameter
    for (int i = 0; i < r; ++i) {
      const double x = beta(i, k);
      b.K(i, k) = std::abs(x) < 1e-10 ? 0.0 : detail::round_to_short_decimal(x);
    }
  }
  for (int i = 0; i < r; ++i) {
    b.K.col(b.independent[static_cast<std::size_t>(i)]).setZero();
    b.K(i, b.independent[static_cast<std::size_t>(i)]) = 1.0;
  }
  return b;
}

/// The base regressor: the independent columns of Y, so that Y pi = base_regressor(b, Y) (b.K pi).
inline RegressorMatrix<double> base_regressor(const BaseParameters& b, const RegressorMatrix<double>& Y) {
  RegressorMatrix<double> Yb(Y.rows(), b.rank());
  for (int i = 0; i < b.rank(); ++i) Yb.col(i) = Y.col(b.independent[static_cast<std::size_t>(i)]);
  return Yb;
}

}  // namespace dyngen
