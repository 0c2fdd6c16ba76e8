// From a simplified Program to C++ text. The layout lives in templates/ (rendered with fmt);
// this file only prints expressions and fills in the placeholders.
#pragma once
#include <stdexcept>
#include <string>
#include <vector>

#include "program.hpp"
#include "symbolic.hpp"

namespace dyngen::gen {

enum class ScalarType { double_, float_ };

/// Where a function's joint sines and cosines come from: computed from q, or passed in by a
/// controller that has them already (the _sc entry points: s[i], c[i] replace q; for a
/// prismatic joint s[i] carries q_i and c[i] is unused).
enum class Trig { computed, given };

/// How computed sines and cosines are evaluated (--trig): by libm's std::sin and std::cos, side
/// by side per joint (GCC fuses them into sincos calls), or by the one polynomial kernel of
/// runtime/include/dyngen/sincos.hpp over all the angles a function needs, printed into the
/// file (`kernel_text`).
enum class TrigMethod { libm, builtin };
const char* name(TrigMethod m);
/// The default, per scalar type, fixed here and never chosen at generation time: the one that
/// measured faster for the PUMA-600's improved N-E tau on the development machine
/// (generator/README.md, "Joint trigonometry"): the kernel, in double and in float. In float at
/// -O2 on x86-64 the two tie within noise; the kernel is faster with -march=native
/// (dyngen-bench) and its trigonometry executes under half of libm's instructions on the
/// Cortex-M4F (the firmware test), float's home.
constexpr TrigMethod default_trig_method(ScalarType) { return TrigMethod::builtin; }

struct Argument {
  std::string name;  // q, qd, qdd, s, c
  int size;
};

/// One C entry point computing `outputs` from `inputs`.
struct FunctionSpec {
  std::string name;         // C name without the float suffix
  std::string description;  // one line, for the comment above it
  std::vector<Argument> inputs;
  std::vector<Argument> outputs;  // program.outputs in this order, then the pivots and their scales
  Program program;
  // The last 2 * pivots outputs of the program are the pivots d_j of a factorization of D, then
  // their scales D_jj: the function returns int, 0 if each d_j is positive (above a rounding
  // threshold of D_jj) and finite, else the 1-based index of the first that is not.
  int pivots = 0;
  bool pivots_tip_first = false;  // the pivots are joint n's first (articulated body): the index returned is the joint's
  // Also emitted as a batch over many states (<name>_batch, generator/emit_batch.cpp): set where
  // the function is recorded, for tau, forward dynamics and the inverse-dynamics derivatives.
  bool batch = false;
  int output_size() const {
    int k = 0;
    for (const Argument& a : outputs) k += a.size;
    return k;
  }
};

/// A constant of a function is outside the range of the scalar type (float, mostly): names
/// the function and the temp or output that holds it.
struct UnprintableConstant : std::runtime_error {
  using std::runtime_error::runtime_error;
};

/// The text of one function (double or float twin). Throws UnprintableConstant.
std::string emit_function(const FunctionSpec& f, const SymbolTable& symbols, ScalarType type, Trig trig,
                          TrigMethod method);
/// The statements of the function's body. With lane, the body of one lane of a batch
/// (emit_batch.hpp): with Trig::computed, the joints' sines and cosines are not computed (the
/// caller declares s<i> and c<i>, 1-based, as the function would), and the pivot tests end it as
/// selects into a local `status` of the scalar type (0, or the index the function would
/// return) instead of returns.
std::string function_body(const FunctionSpec& f, const SymbolTable& symbols, ScalarType type, Trig trig,
                          TrigMethod method, bool lane);
/// Which joints' sines (s[k]) and cosines (c[k]) the function's program reads.
void trig_used(const FunctionSpec& f, const SymbolTable& symbols, std::vector<bool>& s, std::vector<bool>& c);
/// Whether the function's text calls the builtin kernel (it computes some joint's sin or cos).
bool uses_kernel(const FunctionSpec& f, const SymbolTable& symbols, Trig trig, TrigMethod method);
/// The kernel as a generated file holds it, once, before its functions.
std::string kernel_text();
/// The C declaration of one function.
std::string emit_declaration(const FunctionSpec& f, ScalarType type, Trig trig);
/// Arithmetic plus the sin/cos calls the emitted function makes (none when they are given).
OpCount function_ops(const FunctionSpec& f, const SymbolTable& symbols, Trig trig = Trig::computed);

/// A number as the shortest literal that round-trips (never %.15g); std::range_error if the
/// type cannot hold it.
std::string literal(double v, ScalarType type);

}  // namespace dyngen::gen
