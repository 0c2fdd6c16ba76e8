// dyngen generate: run each formulation on the symbolic scalar, simplify, emit C++. The
// orchestration; the steps are in record, functions, regressor_functions, units, policy_search,
// model_checks, provenance and atomic_write.
#pragma once
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "atomic_write.hpp"
#include "dyngen/formulations.hpp"
#include "dyngen/robot.hpp"
#include "emit.hpp"
#include "functions.hpp"
#include "model_checks.hpp"
#include "record.hpp"

namespace dyngen::gen {

/// Where the dynamic parameters of the emitted functions come from.
enum class Parameters {
  baked,   // the robot file's numbers, folded into the code
  runtime  // an argument pi[] (parameters.hpp's order); names and files get the suffix _p
};

struct GenerateOptions {
  std::vector<Formulation> formulations{kFormulations.begin(), kFormulations.end()};
  std::vector<Extra> extras{kExtras.begin(), kExtras.end()};
  Parameters parameters = Parameters::baked;
  // The extras were asked for by name: one that cannot be made is an error (ModelError), not
  // skipped (forward dynamics of an arm whose D(q) is singular; the regressor with runtime
  // parameters, which has none).
  bool extras_requested = false;
  // The forward dynamics' algorithm, an index of kForwardDynamicsAlgorithms; -1: the one with fewer operations.
  int forward_dynamics_algorithm = -1;
  bool emit_double = true, emit_float = true;
  // --trig: how the joints' sin and cos are computed; unset, default_trig_method() of each type.
  std::optional<TrigMethod> trig_method;
  SimplifyOptions simplify;
  std::string source_name;  // the robot file as the user named it, for provenance
  std::string source_sha256;
  std::string regenerate;   // the command that regenerates the output
};

/// What an output file holds: one formulation's functions, a part of the dynamics family
/// (inertia, bias, forward_dynamics, derivatives), or the regressor and base parameters.
enum class UnitKind { formulation, family, regressor };

struct GeneratedFunction {
  std::string name;
  UnitKind unit_kind = UnitKind::formulation;
  std::string unit;  // the file's stem: a formulation's or an extra's name
  OpCount ops;
  // Where two algorithms compute the function (forward dynamics: composite rigid body + LDL^T,
  // articulated body), the best count of each; the one kept is the cheaper.
  std::vector<std::pair<std::string, OpCount>> algorithms;
};

struct GenerateResult {
  std::vector<GeneratedFile> files;
  std::vector<GeneratedFunction> functions;
  double seconds_expand = 0, seconds_simplify = 0, seconds_emit = 0;
  std::vector<std::string> warnings;  // what was left out, and why
  // Float twins left out because a constant is beyond float (each names the function and the
  // output); the files are complete otherwise, the double code included. dyngen generate writes
  // them and then fails.
  std::vector<std::string> errors;
};

/// Called with a line of progress ("expand improved_newton_euler: 0.12 s").
using Progress = std::function<void(const std::string&)>;

GenerateResult generate(const RobotDescription& robot, const GenerateOptions& options, const Progress& progress);

/// Every file name generate() can write for this arm with these parameters.
std::vector<std::string> output_names(const RobotDescription& robot, Parameters parameters);
/// The names of the files generate() writes with these options.
std::vector<std::string> output_names(const RobotDescription& robot, const GenerateOptions& options);

}  // namespace dyngen::gen
