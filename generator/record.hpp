// Recording: one run of a runtime template on the symbolic scalar, taped into a straight-line
// program, and that program simplified (generator/README.md, "How a program is recorded").
#pragma once
#include <functional>
#include <vector>

#include "dyngen/robot.hpp"
#include "emit.hpp"

namespace dyngen::gen {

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

}  // namespace dyngen::gen
