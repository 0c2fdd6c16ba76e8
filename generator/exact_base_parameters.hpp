// The base-parameter matrix K in exact rationals (issue #13: K must not depend on the machine,
// the standard library or the sampler). The generator's regressor program is evaluated in exact
// arithmetic at states whose sines and cosines are rational (s = 2u/(1+u^2), c = (1-u^2)/(1+u^2),
// u a small rational from std::mt19937, whose output the standard fixes), and the stacked rows
// are reduced by Gauss-Jordan elimination with the columns in find_base_parameters' priority
// order: a column is kept iff it is not in the exact span of those before it, and each other
// column's coefficients in the kept ones are K's entries. Where the arm's numbers are exact
// (every DH file; not a URDF's rounded rpy rotations, whose tiny residues make more columns
// independent in exact arithmetic than in any real one), this is the base set the numeric
// search finds, and K exactly.
#pragma once
#include <ginac/ginac.h>

#include <vector>

#include "program.hpp"
#include "symbolic.hpp"

namespace dyngen::gen {

struct ExactBaseParameters {
  std::vector<int> independent;                // indices into pi of the kept columns, increasing
  std::vector<std::vector<GiNaC::numeric>> K;  // rank x p: pi_B = K pi
};

/// Y: the regressor program, outputs n x p row-major; symbols with the motion signs (the
/// regressor's Coulomb switches). Deterministic given seed; another seed gives the same result
/// (a test checks it) unless the states happen to be degenerate.
ExactBaseParameters exact_base_parameters(const Program& Y, const SymbolTable& symbols, int n, int p, unsigned seed = 7);

}  // namespace dyngen::gen
