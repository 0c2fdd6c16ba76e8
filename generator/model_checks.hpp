// What the arm allows to be generated: checks made on the numeric model before recording.
#pragma once
#include <stdexcept>
#include <string>

#include "dyngen/robot.hpp"

namespace dyngen::gen {

/// What was asked for cannot be made from this arm (a singular D(q) for forward dynamics).
struct ModelError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

/// Why the arm's D(q) is singular at every q (a joint whose pivot vanishes at random
/// configurations), or empty if it is not: then nothing that divides by D's pivots is generated.
std::string singular_inertia(const RobotDescription& robot);

}  // namespace dyngen::gen
