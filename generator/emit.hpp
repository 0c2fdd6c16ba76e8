// From a simplified Program to C++ text. The layout lives in templates/ (rendered with fmt);
// this file only prints expressions and fills in the placeholders.
#pragma once
#include <string>
#include <vector>

#include "program.hpp"
#include "symbolic.hpp"

namespace dyngen::gen {

enum class ScalarType { double_, float_ };

struct Argument {
  std::string name;  // q, qd, qdd, s, c
  int size;
};

/// One C entry point computing `output` from `inputs`.
struct FunctionSpec {
  std::string name;         // C name without the float suffix
  std::string description;  // one line, for the comment above it
  std::vector<Argument> inputs;
  Argument output;
  Program program;
};

/// The text of one function (double or float twin).
std::string emit_function(const FunctionSpec& f, const SymbolTable& symbols, ScalarType type);
/// The C declaration of one function.
std::string emit_declaration(const FunctionSpec& f, ScalarType type);
/// Arithmetic plus the sin/cos calls the emitted function makes.
OpCount function_ops(const FunctionSpec& f, const SymbolTable& symbols);

/// A number as the shortest literal that round-trips (never %.15g).
std::string literal(double v, ScalarType type);

}  // namespace dyngen::gen
