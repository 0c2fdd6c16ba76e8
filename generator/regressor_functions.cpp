#include "regressor_functions.hpp"

#include <fmt/core.h>

#include <map>
#include <string>

#include "dyngen/base_parameters.hpp"
#include "dyngen/grouped_parameters.hpp"  // detail::exactly_orthogonal
#include "dyngen/parameters.hpp"
#include "dyngen/regressor.hpp"
#include "exact_base_parameters.hpp"

namespace dyngen::gen {

namespace {
// The exact base parameters of an arm, computed once per arm and run (generate() records the
// regressor under every naming policy; the values do not depend on the policy).
const ExactBaseParameters& exact_base_for(const RobotDescription& robot, const Program& Y, const SymbolTable& symbols) {
  static std::map<std::string, ExactBaseParameters> cache;  // by what Y depends on: kinematics, gravity
  std::string key = fmt::format("{} {:a} {:a} {:a}", static_cast<int>(robot.convention), robot.gravity[0],
                                robot.gravity[1], robot.gravity[2]);
  for (double x : robot.base_rotation) key += fmt::format(" {:a}", x);
  for (const LinkDescription& l : robot.links) {
    key += fmt::format("; {} {:a} {:a} {:a} {:a}", static_cast<int>(l.joint), l.alpha_deg, l.a, l.d, l.theta_deg);
    for (double x : l.R_C) key += fmt::format(" {:a}", x);
    for (double x : l.p_C) key += fmt::format(" {:a}", x);
  }
  auto it = cache.find(key);
  if (it == cache.end()) {
    // Only for exact kinematics: with a rotation that is orthogonal only to 1e-17 (a URDF's rpy,
    // a 30 deg twist) exact arithmetic sees dependencies the arm has as broken, and its rationals
    // grow long; such an arm keeps the numeric K (an empty result here).
    const Model<Sym> exact_model = build_model<Sym>(robot);
    bool exact = true;
    for (int i = 1; i <= exact_model.n; ++i) exact = exact && detail::exactly_orthogonal(exact_model.link(i).R_C);
    const int n = robot.dof();
    it = cache.emplace(key, exact ? exact_base_parameters(Y, symbols, n, kParametersPerLink * n) : ExactBaseParameters{}).first;
  }
  return it->second;
}
}  // namespace

std::vector<FunctionSpec> record_regressor(const RobotDescription& robot, const SymbolTable& symbols,
                                           const SimplifyOptions& options) {
  const int n = robot.dof();
  const Argument q{"q", n}, qd{"qd", n}, qdd{"qdd", n};
  std::vector<FunctionSpec> specs;
  // The regressor of the file's kinematics: its parameters do not enter.
  const int p = kParametersPerLink * n;
  SimplifyOptions o = options;
  o.group = false;
  Program Y = record(robot, symbols, o, [](const auto& m, const auto& q_, const auto& qd_, const auto& qdd_) {
    const RegressorMatrix<Sym> R = regressor(m, q_, qd_, qdd_);
    std::vector<Sym> out;
    for (int i = 0; i < R.rows(); ++i)
      for (int k = 0; k < R.cols(); ++k) out.push_back(R(i, k));
    return out;
  });
  const BaseParameters base = find_base_parameters(build_model<double>(robot));
  const int r = base.rank();
  // K exactly where the arm's numbers are exact and the exact base set is the numeric one (every
  // DH file); else (a URDF's rounded rotations) the numeric K, rounded to short decimals.
  const ExactBaseParameters& exact = exact_base_for(robot, Y, symbols);
  const bool exact_k = exact.independent == base.independent;
  Program Y_base = Y;
  Y_base.outputs.clear();
  for (int i = 0; i < n; ++i)
    for (int b : base.independent) Y_base.outputs.push_back(Y.outputs[static_cast<std::size_t>(i * p + b)]);
  Program map{{}, {}, {}, options.factor}, own{{}, {}, {}, options.factor};
  for (int b = 0; b < r; ++b) {
    GiNaC::ex sum = 0;
    for (int k = 0; k < p; ++k)
      sum += (exact_k ? GiNaC::ex(exact.K[static_cast<std::size_t>(b)][static_cast<std::size_t>(k)])
                      : GiNaC::ex(exact_decimal(base.K(b, k)))) * symbols.pi[static_cast<std::size_t>(k)];
    map.outputs.push_back(sum);
  }
  const ParameterVector<double> pi = parameter_vector(build_model<double>(robot));
  for (int k = 0; k < p; ++k) own.outputs.push_back(exact_decimal(pi[k]));
  specs.push_back({robot.name + "_regressor",
                   fmt::format("Y(q, qd, qdd), {} x {} row-major: tau = Y pi, pi as {}_parameters orders it", n, p,
                               robot.name),
                   {q, qd, qdd}, {{"Y", n * p}}, std::move(Y)});
  specs.push_back({robot.name + "_base_regressor",
                   fmt::format("Y_B(q, qd, qdd), {} x {} row-major: tau = Y_B pi_B, the columns of Y kept as base", n, r),
                   {q, qd, qdd}, {{"YB", n * r}}, std::move(Y_base)});
  specs.push_back({robot.name + "_base_parameters",
                   fmt::format("pi_B = K pi: the {} base parameters, the combinations of pi that the torques depend on",
                               r),
                   {{"pi", p}}, {{"piB", r}}, std::move(map)});
  specs.push_back({robot.name + "_parameters",
                   "pi of the robot file: per link m, m r-bar (3), I about the link origin (Ixx Ixy Iyy Ixz Iyz Izz, Pinocchio's order; Ixy = -sum m x y), "
                   "fv, fc+, fc-, Ia",
                   {}, {{"pi", p}}, std::move(own)});
  return specs;
}

}  // namespace dyngen::gen
