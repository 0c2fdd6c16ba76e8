// Operation counts for the summary table: of the generated functions, from the "// ops:" comment
// above each function in the committed generated sources; of the interpreted formulations,
// optionally from a JSON file (`dyngen ops --json`).
#pragma once
#include <filesystem>
#include <map>
#include <string>

#include "summary.hpp"

namespace dyngen_bench {

/// Function name -> ops, from every *.cpp in `dir`: each "// ops: N mul, N add, N div, N sin,
/// N cos" line names the function whose definition follows it.
std::map<std::string, Ops> generated_ops(const std::filesystem::path& dir);

/// Formulation name -> ops of the interpreted formulation, from a JSON file whose exact layout
/// is not fixed yet. Accepted: any object holding numeric "mul" and "add" (and optionally "div",
/// "sin", "cos") that is reached through a key equal to a formulation name or sits in an object
/// with a string value equal to it; an object reached through a key or string "interpreted" is
/// preferred, and one reached through "generated" is never taken. Throws std::runtime_error on
/// unreadable or malformed JSON.
std::map<std::string, Ops> interpreted_ops_from_json(const std::filesystem::path& file);

}  // namespace dyngen_bench
