// A straight-line program: named intermediates in dependency order, then the outputs.
// The simplification passes after recording work on this form.
#pragma once
#include <ginac/ginac.h>

#include <set>
#include <string>
#include <vector>

#include "ops.hpp"
#include "symbolic.hpp"

namespace dyngen::gen {

struct Program {
  std::vector<Temp> temps;         // each definition uses only inputs and earlier temps
  std::vector<GiNaC::ex> outputs;  // out[k] = outputs[k]
  std::vector<std::pair<GiNaC::symbol, double>> parameters;  // robot constants left unfolded
  bool factor = true;              // SimplifyOptions::factor, for counting and printing
  OpCount ops() const;             // arithmetic of all temps and outputs (no trig)
  // Every symbol the temps' definitions and the outputs read (inputs, sines and cosines, friction
  // signs, parameters, temps): the one scan of what a program uses.
  std::set<GiNaC::ex, GiNaC::ex_is_less> symbols() const;
};

/// Drops every temp that no output depends on.
void eliminate_dead_code(Program& p);
/// Writes each temp used only once into its user: names are kept for shared values only.
void inline_single_use(Program& p);
/// Where a temp multiplies by sin q_k or cos q_k and a user multiplies it back (a vector rotated
/// into a frame and out again), writes the temp out in that user and applies s_k^2 + c_k^2 = 1,
/// if the program gets cheaper by it. Returns whether it changed anything.
bool cancel_rotations(Program& p, const SymbolTable& symbols);
/// Renumbers temps t1, t2, ... in program order (stable names in the emitted text).
void renumber(Program& p);

}  // namespace dyngen::gen
