// The units of a run: one output file each, a formulation or an extra, in the order generate()
// records them (the formulations first: the extras' symbols are made after them).
#pragma once
#include <functional>
#include <string>
#include <vector>

#include "generate.hpp"

namespace dyngen::gen {

// One output file: a formulation, or an extra.
struct Unit {
  UnitKind kind;
  std::string stem;  // "lagrange_euler", "regressor"
  std::string title;
  std::function<std::vector<FunctionSpec>(const SymbolTable&, const SimplifyOptions&, int algorithm)> record;
  std::vector<std::string> algorithms = {""};  // record's alternatives, each tried; the cheaper kept
  int only_algorithm = -1;                      // >= 0: the one alternative tried (--forward-dynamics)

  // Switches Coulomb friction by motion signs, and has no runtime parameters.
  bool regressor() const { return kind == UnitKind::regressor; }
  // Needs the symbols made after the formulations' (tau, pi, motion signs).
  bool extra() const { return kind != UnitKind::formulation; }
};

/// "_p" for runtime parameters, else nothing: the suffix of file and function names.
std::string suffix(Parameters p);

/// The units options ask for, less what the arm cannot have (a singular D(q): no forward
/// dynamics, unless asked for by name, which throws ModelError).
std::vector<Unit> units(const RobotDescription& robot, const GenerateOptions& options);

}  // namespace dyngen::gen
