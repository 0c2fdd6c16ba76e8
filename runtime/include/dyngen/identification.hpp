// Identification of the base parameters from measured motion: with the base regressor Y_B
// (base_parameters.hpp), tau = Y_B(q, qd, qdd) pi_B holds at every sample, so the stacked
// samples give pi_B by linear least squares (Atkeson, An & Hollerbach 1986; Gautier 1991).
// The estimate is only as good as the motion is exciting: `condition` is that of the stacked,
// column-scaled Y_B, and a large one means some base parameter is barely seen in the data.
// Host code: heap and dynamic Eigen matrices.
#pragma once
#include <Eigen/QR>
#include <Eigen/SVD>
#include <cmath>
#include <vector>

#include "dyngen/base_parameters.hpp"

namespace dyngen {

/// One measurement: the joint state and the torques that were applied.
struct Sample {
  JointVector<double> q, qd, qdd, tau;
};

struct Identified {
  Eigen::VectorXd pi_B;     // r, in the order of BaseParameters::independent
  double residual_rms = 0;  // of tau - Y_B pi_B over all samples and joints
  double condition = 0;     // of the stacked Y_B with unit columns
  int equations = 0;        // samples x joints
};

/// Least-squares pi_B from samples (needs at least r equations).
inline Identified identify(const Model<double>& arm, const BaseParameters& base, const std::vector<Sample>& samples) {
  const int n = arm.n, r = base.rank();
  Identified out;
  out.equations = static_cast<int>(samples.size()) * n;
  Eigen::MatrixXd W(out.equations, r);
  Eigen::VectorXd t(out.equations);
  for (std::size_t k = 0; k < samples.size(); ++k) {
    const Sample& s = samples[k];
    const int row = static_cast<int>(k) * n;
    W.middleRows(row, n) = base_regressor(base, regressor(arm, s.q, s.qd, s.qdd));
    t.segment(row, n) = s.tau;
  }
  out.pi_B = W.colPivHouseholderQr().solve(t);
  out.residual_rms = out.equations ? std::sqrt((W * out.pi_B - t).squaredNorm() / out.equations) : 0;
  Eigen::MatrixXd scaled = W;
  for (int c = 0; c < r; ++c)
    if (const double norm = scaled.col(c).norm(); norm > 0) scaled.col(c) /= norm;
  const Eigen::VectorXd sv = Eigen::JacobiSVD<Eigen::MatrixXd>(scaled).singularValues();
  out.condition = sv.size() && sv(sv.size() - 1) > 0 ? sv(0) / sv(sv.size() - 1) : INFINITY;
  return out;
}

}  // namespace dyngen
