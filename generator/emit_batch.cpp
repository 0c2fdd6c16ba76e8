// The batch twin of a function: the same straight-line body, evaluated for kBatchLanes states
// at once in structure-of-arrays form, so that the compiler's loop vectorizer (GCC -O2 and -O3,
// no intrinsics) runs one state per vector lane.
//
// Per block of W = kBatchLanes states:
//   1. gather: each input row (state k's q[0..n-1] at q + k n) into a local in_q[n][W], the last
//      block padded with copies of its last state (finite inputs, so the padding lanes raise no
//      exception the real ones do not), through a padded local copy of its rows;
//   2. the joints' sines and cosines of all W states: --trig builtin, one call of the sincos
//      kernel over the A * W angles (it is elementwise, so each value is the single call's);
//      libm, std::sin and std::cos in a scalar loop (glibc's have no vector variant without
//      -ffast-math, so only this step stays scalar);
//   3. one loop over the W lanes whose body is the function's own body (emit.cpp's
//      function_body, without its trigonometry) on lane-local copies of the inputs, the
//      sines and cosines taken from step 2's arrays: every temp is a
//      scalar of that loop, which GCC vectorizes W / VF iterations at a time (VF = 4 doubles
//      with AVX2, 8 with AVX-512); the results go to local out_x[size][W];
//   4. scatter: the first min(W, count - b) lanes to the output rows.
// Everything the lane loop touches is local, so the vectorizer needs no alias check (GCC's
// -O2 cost model refuses any run-time check) and no epilogue (W is a multiple of VF).
#include "emit_batch.hpp"

#include <fmt/core.h>

#include <vector>

#include "templates.hpp"

namespace dyngen::gen {

namespace {

const char* type_name(ScalarType t) { return t == ScalarType::float_ ? "float" : "double"; }

std::string batch_name(const FunctionSpec& f, ScalarType type) {
  return f.name + "_batch" + (type == ScalarType::float_ ? "_f" : "");
}

// pi (--parameters runtime) is one vector for every state; every other input is a row per state.
bool per_state(const Argument& a) { return a.name != "pi"; }

std::string parameters(const FunctionSpec& f, ScalarType type) {
  const char* T = type_name(type);
  std::string s = "size_t count";
  for (const Argument& a : f.inputs)
    s += per_state(a) ? fmt::format(", const {}* {}", T, a.name) : fmt::format(", const {} {}[{}]", T, a.name, a.size);
  // Outputs never alias each other or an input (header.h.in's DYNGEN_RESTRICT), as for the single calls.
  for (const Argument& a : f.outputs) s += fmt::format(", {}* DYNGEN_RESTRICT {}", T, a.name);
  if (f.pivots) s += ", int* status";
  return s;
}

}  // namespace

std::string emit_batch_declaration(const FunctionSpec& f, ScalarType type) {
  return fmt::format("{} {}({}) DYNGEN_NOEXCEPT;", f.pivots ? "size_t" : "void", batch_name(f, type), parameters(f, type));
}

std::string emit_batch_function(const FunctionSpec& f, const SymbolTable& symbols, ScalarType type, TrigMethod method) {
  const char* T = type_name(type);
  const int W = kBatchLanes;
  std::string text;
  auto line = [&text](int indent, const std::string& s) { text += std::string(static_cast<std::size_t>(indent), ' ') + s + "\n"; };

  // Which joints' sin and cos the body reads.
  std::vector<bool> s, c;
  trig_used(f, symbols, s, c);
  std::vector<int> angles;  // joints whose sin or cos is computed, in order
  for (std::size_t k = 0; k < s.size(); ++k)
    if (s[k] || c[k]) angles.push_back(static_cast<int>(k));
  const std::size_t A = angles.size();

  line(2, fmt::format("const size_t W = {};", W));
  if (f.pivots) line(2, "size_t failed = 0;");
  line(2, "for (size_t b = 0; b < count; b += W) {");
  line(4, "const size_t m = count - b < W ? count - b : W;  // states in this block; the rest pad");
  // 1. gather: the block's rows from the caller's array, or for a last block of m < W states
  // from a local copy padded with its last state, so that the transposition reads rows at fixed
  // strides (GCC loads them whole and shuffles; with the lane index clamped to m - 1 inside it,
  // it issued a gather per row and lane block, a quarter of the PUMA-600 batch's time).
  for (const Argument& a : f.inputs)
    if (per_state(a)) {
      line(4, fmt::format("{} in_{}[{}][{}];", T, a.name, a.size, W));
      line(4, fmt::format("const {}* rows_{} = {} + b * {};", T, a.name, a.name, a.size));
      line(4, fmt::format("{} pad_{}[{}];", T, a.name, W * a.size));
    }
  line(4, "if (m < W) {");
  for (const Argument& a : f.inputs)
    if (per_state(a)) {
      line(6, fmt::format("for (size_t j = 0; j < {}; ++j) pad_{}[j] = {}[(b + (j / {} < m ? j / {} : m - 1)) * {} + j % {}];",
                          W * a.size, a.name, a.name, a.size, a.size, a.size, a.size));
      line(6, fmt::format("rows_{} = pad_{};", a.name, a.name));
    }
  line(4, "}");
  for (const Argument& a : f.inputs)
    if (per_state(a)) {
      line(4, fmt::format("for (size_t i = 0; i < {}; ++i)", a.size));
      line(6, fmt::format("for (size_t l = 0; l < W; ++l) in_{}[i][l] = rows_{}[l * {} + i];", a.name, a.name, a.size));
    }
  // 2. trigonometry
  if (A > 0) {
    line(4, fmt::format("{} trig_q[{}], trig_s[{}], trig_c[{}];", T, A * W, A * W, A * W));
    line(4, "for (size_t l = 0; l < W; ++l) {");
    for (std::size_t j = 0; j < A; ++j) line(6, fmt::format("trig_q[{} + l] = in_q[{}][l];", j * W, angles[j]));
    line(4, "}");
    if (method == TrigMethod::builtin) {
      line(4, "dyngen_sincos(trig_q, trig_s, trig_c);");
    } else {
      line(4, fmt::format("for (size_t i = 0; i < {}; ++i) {{", A * W));
      line(6, "trig_s[i] = std::sin(trig_q[i]);");
      line(6, "trig_c[i] = std::cos(trig_q[i]);");
      line(4, "}");
    }
  }
  // 3. the lanes
  for (const Argument& a : f.outputs) line(4, fmt::format("{} out_{}[{}][{}];", T, a.name, a.size, W));
  if (f.pivots) line(4, fmt::format("{} out_status[{}];", T, W));
  line(4, "for (size_t l = 0; l < W; ++l) {");
  // The inputs under their own names, then s<i>, c<i> as the function declares them: the body
  // is then the function's text exactly (its terms are sorted by their text, so other names
  // could change the order of the additions, and the rounding).
  for (const Argument& a : f.inputs) {
    if (!per_state(a)) continue;
    std::string list;
    for (int i = 0; i < a.size; ++i) list += fmt::format("{}in_{}[{}][l]", i ? ", " : "", a.name, i);
    line(6, fmt::format("const {} {}[{}] = {{{}}};", T, a.name, a.size, list));
  }
  for (std::size_t j = 0; j < A; ++j) {
    const auto k = static_cast<std::size_t>(angles[j]);
    if (s[k]) line(6, fmt::format("const {} s{} = trig_s[{} + l];", T, angles[j] + 1, j * W));
    if (c[k]) line(6, fmt::format("const {} c{} = trig_c[{} + l];", T, angles[j] + 1, j * W));
  }
  for (const Argument& a : f.outputs) line(6, fmt::format("{} {}[{}];", T, a.name, a.size));
  const std::string body = function_body(f, symbols, type, Trig::computed, method, true);
  std::size_t from = 0;
  while (from < body.size()) {
    const std::size_t to = body.find('\n', from);
    text += "    " + body.substr(from, to - from) + "\n";
    from = to + 1;
  }
  // Unrolled: at -O2 GCC does not unroll an inner loop here before vectorizing, and the lane loop
  // with a loop inside is not vectorized ("complicated access pattern").
  for (const Argument& a : f.outputs)
    for (int i = 0; i < a.size; ++i) line(6, fmt::format("out_{}[{}][l] = {}[{}];", a.name, i, a.name, i));
  if (f.pivots) line(6, "out_status[l] = status;");
  line(4, "}");
  // 4. scatter
  line(4, "for (size_t l = 0; l < m; ++l) {");
  for (const Argument& a : f.outputs)
    line(6, fmt::format("for (size_t i = 0; i < {}; ++i) {}[(b + l) * {} + i] = out_{}[i][l];", a.size, a.name, a.size, a.name));
  if (f.pivots) {
    line(6, "const int st = static_cast<int>(out_status[l]);");
    line(6, "if (status) status[b + l] = st;");
    line(6, "failed += st != 0;");
  }
  line(4, "}");
  line(2, "}");
  if (f.pivots) line(2, "return failed;");

  const std::string description =
      fmt::format("{} states, rows one after the other: {} for state k at x + k * size{}", "count", f.name,
                  f.pivots ? "; status[k] (if status is not NULL) as its return value; returns the number of states "
                             "whose status is not 0"
                           : "");
  return fmt::format(fmt::runtime(templates::function), fmt::arg("description", description),
                     fmt::arg("ops", fmt::format("per state those of {}", f.name)),
                     fmt::arg("declaration", fmt::format("{} {}({}) DYNGEN_NOEXCEPT", f.pivots ? "size_t" : "void", batch_name(f, type),
                                                         parameters(f, type))),
                     fmt::arg("body", text));
}

}  // namespace dyngen::gen
