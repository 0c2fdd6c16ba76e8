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
/// N cos" line names the (void or int) function whose definition follows it.
std::map<std::string, Ops> generated_ops(const std::filesystem::path& dir);

/// Formulation name -> ops of the interpreted formulation, from the file `dyngen ops ROBOT.toml
/// --json` writes: the "interpreted" counts of the "functions" entry whose "function" is
/// "<formulation>_tau", for each of the five formulations. Throws std::runtime_error if the file
/// is unreadable, is not JSON (naming the byte position), or lacks any of those fields. Also, keyed
/// by "function" (e.g. "inertia_matrix", "lagrange_euler_gravity", "forward_dynamics"), every
/// other entry with complete non-zero "interpreted" counts.
std::map<std::string, Ops> interpreted_ops_from_json(const std::filesystem::path& file);

}  // namespace dyngen_bench
