// dyngen ops: the generations it compares, run side by side in child processes. GiNaC is not
// thread-safe, so each generation is a fork() of the process that has already made the first one
// (its per-arm caches filled); a child sends back only the operation counts of its functions.
#pragma once

#include <vector>

#include "generate.hpp"

namespace dyngen::cli {

/// The operation counts of every function each `options[i]` generates, in order; at most
/// `workers` generations at a time (1, or a failed fork(): one after the other, here).
/// Throws std::runtime_error naming the generation that failed.
std::vector<std::vector<gen::OpCount>> function_counts(const RobotDescription& robot,
                                                       const std::vector<gen::GenerateOptions>& options, unsigned workers);

}  // namespace dyngen::cli
