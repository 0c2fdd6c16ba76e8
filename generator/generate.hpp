// dyngen generate: run each formulation on the symbolic scalar, simplify, emit C++.
#pragma once
#include <array>
#include <functional>
#include <optional>
#include <string_view>
#include <stdexcept>
#include <string>
#include <vector>

#include "dyngen/formulations.hpp"
#include "dyngen/robot.hpp"
#include "emit.hpp"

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

struct GeneratedFile {
  std::string filename;
  std::string text;
};

struct GeneratedFunction {
  std::string name;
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

/// The joint symbols of an arm, with angle sums for consecutive parallel revolute axes.
SymbolTable symbols_for(const RobotDescription& robot);

/// The straight-line program of one function, recorded and simplified.
/// body(model, q, qd, qdd) returns the outputs, in order.
using SymbolicBody = std::function<std::vector<Sym>(const Model<Sym>&, const JointVector<Sym>&,
                                                    const JointVector<Sym>&, const JointVector<Sym>&)>;
/// The model is the robot file's, with pi as its parameters if symbols.pi is not empty, grouped
/// if options.group.
Program record(const RobotDescription& robot, const SymbolTable& symbols, const SimplifyOptions& options,
               const SymbolicBody& body);
void simplify(Program& p, const SymbolTable& symbols, const SimplifyOptions& options);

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

GenerateResult generate(const RobotDescription& robot, const GenerateOptions& options, const Progress& progress);

/// SHA-256 of a byte string, as 64 hex digits.
std::string sha256_hex(const std::string& bytes);

/// What was asked for cannot be made from this arm (a singular D(q) for forward dynamics).
struct ModelError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

/// Why the arm's D(q) is singular at every q (a joint whose pivot vanishes at random
/// configurations), or empty if it is not: then nothing that divides by D's pivots is generated.
std::string singular_inertia(const RobotDescription& robot);

/// The output cannot be written (missing parent, not writable).
struct OutputError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

/// Writes every file into dir (created if its parent exists) through temporaries renamed at
/// the end; a failure restores what was there. Files in `owned` that this run did not write
/// (a formulation generated before, not now) are removed. Throws OutputError.
void write_files(const std::string& dir, const std::vector<GeneratedFile>& files,
                 const std::vector<std::string>& owned);
/// Every file name generate() can write for this arm with these parameters.
std::vector<std::string> output_names(const RobotDescription& robot, Parameters parameters);
/// The names of the files generate() writes with these options.
std::vector<std::string> output_names(const RobotDescription& robot, const GenerateOptions& options);

}  // namespace dyngen::gen
