#include "functions.hpp"

#include <fmt/core.h>

#include "dyngen/articulated_body.hpp"
#include "dyngen/bias_forces.hpp"
#include "dyngen/composite_rigid_body.hpp"
#include "dyngen/coriolis_matrix.hpp"
#include "dyngen/forward_dynamics.hpp"
#include "dyngen/forward_dynamics_derivatives.hpp"
#include "dyngen/inverse_dynamics_derivatives.hpp"
#include "derivative_algorithms.hpp"
#include "dyngen/inverse_inertia_matrix.hpp"
#include "model_checks.hpp"
#include "regressor_functions.hpp"

namespace dyngen::gen {

namespace {

std::vector<Sym> as_vector(const JointVector<Sym>& v) { return {v.data(), v.data() + v.size()}; }

std::vector<Sym> row_major(const JointMatrix<Sym>& D) {
  std::vector<Sym> out;
  for (int i = 0; i < D.rows(); ++i)
    for (int j = 0; j < D.cols(); ++j) out.push_back(D(i, j));
  return out;
}

// With runtime parameters every function takes pi[] first and has the suffix _p.
void take_parameters(std::vector<FunctionSpec>& specs, const SymbolTable& symbols) {
  if (symbols.pi.empty()) return;
  for (FunctionSpec& s : specs) {
    s.name += "_p";
    s.inputs.insert(s.inputs.begin(), {"pi", static_cast<int>(symbols.pi.size())});
    s.description += "; parameters pi[] at run time";
  }
}
}  // namespace


std::vector<FunctionSpec> record_formulation(const RobotDescription& robot, const SymbolTable& symbols, Formulation f,
                                             const SimplifyOptions& options) {
  const int n = robot.dof();
  const std::string prefix = robot.name;
  const Argument q{"q", n}, qd{"qd", n}, qdd{"qdd", n};
  std::vector<FunctionSpec> specs;
  specs.push_back({fmt::format("{}_{}_tau", prefix, name(f)),
                   fmt::format("tau = inverse dynamics by {} (friction and rotor inertia included)", name(f)),
                   {q, qd, qdd},
                   {{"tau", n}},
                   record(robot, symbols, options, [f](const auto& m, const auto& q_, const auto& qd_, const auto& qdd_) {
                     return as_vector(inverse_dynamics(f, m, q_, qd_, qdd_));
                   })});
  // Every formulation's tau has its batch twin (issue #14): a user comparing the formulations
  // compares them per state too. It costs compile time, most of it Lagrange-Euler's.
  specs.back().batch = true;
  if (f == Formulation::lagrange_euler) {
    // The paper's section II-4 terms, by-products of Lagrange-Euler; the dynamics family
    // (record_extra) computes the same at Newton-Euler cost.
    specs.push_back({prefix + "_lagrange_euler_inertia_matrix", "D(q), the inertia matrix of section II-4, row-major",
                     {q}, {{"D", n * n}},
                     record(robot, symbols, options, [](const auto& m, const auto& q_, const auto&, const auto&) {
                       return row_major(inertia_matrix(m, q_));
                     })});
    specs.push_back({prefix + "_lagrange_euler_coriolis_centrifugal",
                     "h(q, qd), the Coriolis and centrifugal vector of section II-4",
                     {q, qd}, {{"h", n}},
                     record(robot, symbols, options, [](const auto& m, const auto& q_, const auto& qd_, const auto&) {
                       return as_vector(coriolis_centrifugal(m, q_, qd_));
                     })});
    specs.push_back({prefix + "_lagrange_euler_coriolis_matrix",
                     "C(q, qd), row-major, from the Christoffel symbols of D: C qd = h, dD/dt - 2C skew-symmetric",
                     {q, qd}, {{"C", n * n}},
                     record(robot, symbols, options, [](const auto& m, const auto& q_, const auto& qd_, const auto&) {
                       return row_major(coriolis_matrix(m, q_, qd_));
                     })});
    specs.push_back({prefix + "_lagrange_euler_gravity", "G(q), the gravity loading vector of section II-4",
                     {q}, {{"g", n}},
                     record(robot, symbols, options, [](const auto& m, const auto& q_, const auto&, const auto&) {
                       return as_vector(gravity_loading(m, q_));
                     })});
  }
  take_parameters(specs, symbols);
  return specs;
}

std::vector<FunctionSpec> record_extra(const RobotDescription& robot, const SymbolTable& symbols, Extra e,
                                       const SimplifyOptions& options, int algorithm) {
  const int n = robot.dof();
  const Argument q{"q", n}, qd{"qd", n}, qdd{"qdd", n};
  std::vector<FunctionSpec> specs;
  auto tau_symbols = [&symbols, n] {
    JointVector<Sym> tau(n);
    for (int i = 0; i < n; ++i) tau[i] = Sym(symbols.tau[static_cast<std::size_t>(i)]);
    return tau;
  };
  const std::string& name = robot.name;
  // D^-1 divides by D's pivots: an arm whose D(q) is singular everywhere has none (units()).
  const bool invertible = singular_inertia(robot).empty();
  if (e == Extra::inertia) {
    specs.push_back({name + "_inertia_matrix",
                     "D(q), row-major, rotor inertias on the diagonal: the composite-rigid-body algorithm "
                     "(Walker & Orin 1982, method 3) in link frames",
                     {q}, {{"D", n * n}},
                     record(robot, symbols, options, [](const auto& m, const auto& q_, const auto&, const auto&) {
                       return row_major(composite_rigid_body_inertia(m, q_));
                     })});
    if (invertible)
      specs.push_back({name + "_inverse_inertia_matrix",
                       "D(q)^-1, row-major: the composite-rigid-body D, D = L diag(d) L^T, L^-T diag(1/d) L^-1",
                       {q}, {{"Dinv", n * n}},
                       record(robot, symbols, options, [](const auto& m, const auto& q_, const auto&, const auto&) {
                         return row_major(inverse_inertia_matrix(m, q_));
                       })});
  } else if (e == Extra::bias) {
    specs.push_back({name + "_coriolis_centrifugal",
                     "h(q, qd): Coriolis and centrifugal torques of the rigid bodies (no gravity, no friction), "
                     "by the improved Newton-Euler at qdd = 0",
                     {q, qd}, {{"h", n}},
                     record(robot, symbols, options, [](const auto& m, const auto& q_, const auto& qd_, const auto&) {
                       return as_vector(coriolis_centrifugal_newton_euler(m, q_, qd_));
                     })});
    specs.push_back({name + "_gravity", "g(q): the torques that hold the arm at rest, by the improved Newton-Euler",
                     {q}, {{"g", n}},
                     record(robot, symbols, options, [](const auto& m, const auto& q_, const auto&, const auto&) {
                       return as_vector(gravity_newton_euler(m, q_));
                     })});
    specs.push_back({name + "_coriolis_matrix",
                     "C(q, qd), row-major, the Christoffel form (C qd = h, C + C^T = dD/dt): half the Jacobian of h "
                     "in qd, by " + kDerivativeAlgorithms[static_cast<std::size_t>(algorithm)],
                     {q, qd}, {{"C", n * n}},
                     record(robot, symbols, options, [algorithm](const auto& m, const auto& q_, const auto& qd_, const auto&) {
                       return row_major(coriolis_matrix_by(algorithm, m, q_, qd_));
                     })});
  } else if (e == Extra::forward_dynamics) {
    specs.push_back({name + "_forward_dynamics",
                     "qdd = D(q)^-1 (tau - tau(q, qd, 0)); returns 0, or the 1-based index of the first pivot of D "
                     "that is not positive and finite (D singular)",
                     {q, qd, {"tau", n}},
                     {{"qdd", n}},
                     record(robot, symbols, options, [&](const auto& m, const auto& q_, const auto& qd_, const auto&) {
                       std::vector<Sym> out;
                       if (algorithm == 0) {
                         const ForwardDynamics<Sym> fd = forward_dynamics_composite(m, q_, qd_, tau_symbols());
                         out = as_vector(fd.qdd);
                         for (int i = 0; i < n; ++i) out.push_back(fd.pivots[i]);
                         for (int i = 0; i < n; ++i) out.push_back(fd.scales[i]);
                       } else {
                         // Its pivots factorize D tip first: checked in that order, each compared
                         // with its D_jj (which the check then costs), and reported by joint.
                         const ArticulatedBodyResult<Sym> fd = articulated_body(m, q_, qd_, tau_symbols());
                         const JointMatrix<Sym> D = composite_rigid_body_inertia(m, q_);
                         out = as_vector(fd.qdd);
                         for (int i = n - 1; i >= 0; --i) out.push_back(fd.pivots[i]);
                         for (int i = n - 1; i >= 0; --i) out.push_back(D(i, i));
                       }
                       return out;
                     })});
    specs.back().description += "; by the " + kForwardDynamicsAlgorithms[static_cast<std::size_t>(algorithm)];
    specs.back().pivots = n;
    specs.back().pivots_tip_first = algorithm == 1;
    specs.back().batch = true;
  } else if (e == Extra::derivatives) {
    specs.push_back({name + "_inverse_dynamics_derivatives",
                     "d tau / dq and d tau / dqd, row-major, (i, j) = d tau_i / d x_j, friction included (viscous on "
                     "the diagonal, Coulomb 0 away from qd = 0): " + kDerivativeAlgorithms[static_cast<std::size_t>(algorithm)],
                     {q, qd, qdd}, {{"dtau_dq", n * n}, {"dtau_dqd", n * n}},
                     record(robot, symbols, options, [algorithm](const auto& m, const auto& q_, const auto& qd_, const auto& qdd_) {
                       const InverseDynamicsDerivatives<Sym> d = inverse_dynamics_derivatives_by(algorithm, m, q_, qd_, qdd_);
                       std::vector<Sym> out = row_major(d.dtau_dq);
                       for (const Sym& x : row_major(d.dtau_dqd)) out.push_back(x);
                       return out;
                     })});
    specs.back().batch = true;
    if (invertible) {
      specs.push_back({name + "_forward_dynamics_derivatives",
                       "d qdd / dq, d qdd / dqd, d qdd / dtau = D^-1, row-major, at qdd = FD(q, qd, tau); returns 0, "
                       "or the 1-based index of the first pivot of D that is not positive and finite",
                       {q, qd, {"tau", n}}, {{"dqdd_dq", n * n}, {"dqdd_dqd", n * n}, {"dqdd_dtau", n * n}},
                       record(robot, symbols, options, [&](const auto& m, const auto& q_, const auto& qd_, const auto&) {
                         const ForwardDynamicsDerivatives<Sym> d =
                             forward_dynamics_derivatives_by(algorithm, m, q_, qd_, tau_symbols());
                         std::vector<Sym> out = row_major(d.dqdd_dq);
                         for (const Sym& x : row_major(d.dqdd_dqd)) out.push_back(x);
                         for (const Sym& x : row_major(d.dqdd_dtau)) out.push_back(x);
                         for (int i = 0; i < n; ++i) out.push_back(d.pivots[i]);
                         for (int i = 0; i < n; ++i) out.push_back(d.scales[i]);
                         return out;
                       })});
      specs.back().pivots = n;
      if (algorithm == 1) specs.back().description += "; d tau by " + kDerivativeAlgorithms[1];
    }
  }
  if (e == Extra::regressor) return record_regressor(robot, symbols, options);
  take_parameters(specs, symbols);
  return specs;
}

std::string_view name(Extra e) {
  switch (e) {
    case Extra::regressor: return "regressor";
    case Extra::inertia: return "inertia";
    case Extra::bias: return "bias";
    case Extra::forward_dynamics: return "forward_dynamics";
    case Extra::derivatives: return "derivatives";
  }
  return {};
}

}  // namespace dyngen::gen
