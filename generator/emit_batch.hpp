// Batches of states: <name>_batch(count, rows of inputs..., rows of outputs...) for the
// functions whose FunctionSpec::batch is set (tau of each formulation, forward dynamics, the
// inverse-dynamics derivatives), with float twins.
#pragma once
#include <string>

#include "emit.hpp"

namespace dyngen::gen {

/// States per block: 8 doubles fill an AVX-512 register (two AVX2 ones), 8 floats an AVX2 one.
constexpr int kBatchLanes = 8;

/// The text of the batch twin of f (double or float); throws UnprintableConstant as emit_function.
std::string emit_batch_function(const FunctionSpec& f, const SymbolTable& symbols, ScalarType type, TrigMethod method);
/// Its C declaration.
std::string emit_batch_declaration(const FunctionSpec& f, ScalarType type);

}  // namespace dyngen::gen
