#include "units.hpp"

#include <fmt/core.h>

#include "model_checks.hpp"

namespace dyngen::gen {

namespace {

std::string title(Formulation f) {
  switch (f) {
    case Formulation::lagrange_euler:
      return "Lagrange-Euler, Uicker/Kahn 4x4 form (paper section II): runtime/include/dyngen/lagrange_euler.hpp";
    case Formulation::recursive_lagrange:
      return "recursive Lagrange-Euler, Hollerbach 4x4 (paper III-1/2): runtime/include/dyngen/recursive_lagrange.hpp";
    case Formulation::recursive_lagrange_3x3:
      return "recursive Lagrange-Euler, Hollerbach 3x3 (paper III-3): "
             "runtime/include/dyngen/recursive_lagrange_3x3.hpp";
    case Formulation::newton_euler:
      return "Newton-Euler in base coordinates (paper section IV): runtime/include/dyngen/newton_euler.hpp";
    case Formulation::improved_newton_euler:
      return "improved Newton-Euler, link frames (paper section V): "
             "runtime/include/dyngen/improved_newton_euler.hpp";
  }
  return {};
}

}  // namespace

std::string suffix(Parameters p) { return p == Parameters::runtime ? "_p" : ""; }

std::vector<Unit> units(const RobotDescription& robot, const GenerateOptions& options) {
  std::vector<Unit> out;
  for (Formulation f : options.formulations)
    out.push_back({UnitKind::formulation, std::string(name(f)), title(f),
                   [&robot, f](const SymbolTable& t, const SimplifyOptions& o, int) {
                     return record_formulation(robot, t, f, o);
                   }});
  for (Extra e : options.extras) {
    if (e == Extra::regressor && options.parameters == Parameters::runtime) {  // it has no parameters
      if (options.extras_requested)
        throw ModelError("--extra regressor: the regressor has no parameters; generate it with --parameters baked");
      continue;
    }
    if (e == Extra::forward_dynamics || e == Extra::inertia || e == Extra::derivatives) {
      if (const std::string why = singular_inertia(robot); !why.empty()) {
        // Asked for by name, what cannot be made is an error: D^-1 (inertia) and the forward-dynamics
        // derivatives (derivatives) too, not only the forward dynamics.
        const char* what = e == Extra::forward_dynamics ? "no forward dynamics"
                           : e == Extra::inertia        ? "no D^-1 (--extra inertia)"
                                                        : "no forward-dynamics derivatives (--extra derivatives)";
        if (options.extras_requested)
          throw ModelError(fmt::format("{}: {}: {}", robot.source.empty() ? robot.name : robot.source, what, why));
        if (e == Extra::forward_dynamics) continue;  // generate() says so; the others keep what needs no D^-1
      }
    }
    std::string t;
    switch (e) {
      case Extra::regressor: t = "regressor Y and base parameters: runtime/include/dyngen/regressor.hpp, base_parameters.hpp"; break;
      case Extra::inertia:
        t = "D(q) and D(q)^-1: runtime/include/dyngen/composite_rigid_body.hpp, inverse_inertia_matrix.hpp";
        break;
      case Extra::bias:
        t = "h(q, qd), g(q), C(q, qd): runtime/include/dyngen/bias_forces.hpp, inverse_dynamics_derivatives.hpp";
        break;
      case Extra::forward_dynamics: t = "forward dynamics: runtime/include/dyngen/forward_dynamics.hpp"; break;
      case Extra::derivatives:
        t = "derivatives of the inverse and forward dynamics: runtime/include/dyngen/inverse_dynamics_derivatives.hpp, "
            "forward_dynamics_derivatives.hpp";
        break;
    }
    const UnitKind kind = e == Extra::regressor ? UnitKind::regressor : UnitKind::family;
    out.push_back({kind, std::string(name(e)), t,
                   [&robot, e](const SymbolTable& s, const SimplifyOptions& o, int algorithm) {
                     return record_extra(robot, s, e, o, algorithm);
                   }});
    if (e == Extra::forward_dynamics) {
      out.back().algorithms = kForwardDynamicsAlgorithms;
      out.back().only_algorithm = options.forward_dynamics_algorithm;
    }
  }
  return out;
}

}  // namespace dyngen::gen
