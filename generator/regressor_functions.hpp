// The regressor file: Y(q, qd, qdd) with tau = Y pi, the base regressor (Y's independent
// columns), the map pi -> pi_B = K pi and the robot file's pi (base_parameters.hpp,
// exact_base_parameters.hpp).
#pragma once
#include <vector>

#include "record.hpp"

namespace dyngen::gen {

/// The regressor file's four functions, recorded on the file's kinematics (its parameters do
/// not enter Y); symbols.pi must hold the parameter symbols.
std::vector<FunctionSpec> record_regressor(const RobotDescription& robot, const SymbolTable& symbols,
                                           const SimplifyOptions& options);

}  // namespace dyngen::gen
