// The regressor Y(q, qd, qdd) of tau = Y pi (parameters.hpp). The torques are linear in pi, so
// column k of Y is the torque of the arm whose only nonzero parameter is pi_k = 1: the improved
// Newton-Euler (paper section V) run once per column. On the generator's scalar the kinematics
// of those runs are one and the same expressions, shared by name, and each column keeps only
// the terms its parameter multiplies.
#pragma once
#include "dyngen/improved_newton_euler.hpp"
#include "dyngen/parameters.hpp"

namespace dyngen {

template <class S>
using RegressorMatrix = Eigen::Matrix<S, Eigen::Dynamic, Eigen::Dynamic, Eigen::ColMajor, kMaxDof, kMaxParameters>;

/// Y, n x (kParametersPerLink n): tau = Y parameter_vector(arm) for every state.
template <class S>
RegressorMatrix<S> regressor(const Model<S>& arm, const JointVector<S>& q, const JointVector<S>& qd,
                             const JointVector<S>& qdd) {
  const int p = kParametersPerLink * arm.n;
  RegressorMatrix<S> Y(arm.n, p);
  for (int k = 0; k < p; ++k) {
    ParameterVector<S> unit = ParameterVector<S>::Zero(p);
    unit(k) = S(1);
    Y.col(k) = improved_newton_euler(with_parameters(arm, unit), q, qd, qdd);
  }
  return Y;
}

}  // namespace dyngen
