// The functions of one output file, recorded but not yet simplified: a formulation's torque
// function (and Lagrange-Euler's section II-4 terms), or an extra of the dynamics family.
#pragma once
#include <array>
#include <string>
#include <string_view>
#include <vector>

#include "dyngen/formulations.hpp"
#include "record.hpp"

namespace dyngen::gen {

/// What generate() makes beside the formulations' torque functions, one file each: the
/// regressor; and the dynamics family at Newton-Euler cost (issue #11): D and D^-1; h, g and C;
/// the forward dynamics; the derivatives of the inverse and forward dynamics.
enum class Extra { regressor, inertia, bias, forward_dynamics, derivatives };
inline constexpr std::array<Extra, 5> kExtras = {Extra::regressor, Extra::inertia, Extra::bias,
                                                 Extra::forward_dynamics, Extra::derivatives};
std::string_view name(Extra e);
/// The family without the regressor: what dyngen_add_robot() generates by default.
inline constexpr std::array<Extra, 4> kFamily = {Extra::inertia, Extra::bias, Extra::forward_dynamics,
                                                 Extra::derivatives};

/// The functions of one formulation (tau; for Lagrange-Euler also D, h, C, G), unsimplified.
/// With symbols.pi, each takes pi[] first and has the suffix _p.
std::vector<FunctionSpec> record_formulation(const RobotDescription& robot, const SymbolTable& symbols,
                                             Formulation f, const SimplifyOptions& options);
/// The functions of an extra (the dynamics family; the regressor, base regressor and parameter
/// maps). Where a function has two algorithms, `algorithm` indexes kForwardDynamicsAlgorithms.
std::vector<FunctionSpec> record_extra(const RobotDescription& robot, const SymbolTable& symbols, Extra e,
                                       const SimplifyOptions& options, int algorithm = 0);
/// The forward dynamics' algorithms: generate() records both and keeps the cheaper for the arm.
inline const std::vector<std::string> kForwardDynamicsAlgorithms = {
    "composite-rigid-body algorithm + LDL^T (Walker & Orin 1982, method 3)",
    "articulated-body algorithm (Featherstone 1983)"};

}  // namespace dyngen::gen
