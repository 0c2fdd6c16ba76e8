// The form in which an expression is counted and printed: a tree of sums and products whose
// numeric content sits where the recorded program had it, not where GiNaC puts it.
//
// GiNaC keeps every sum inside a product integer-primitive: it pulls the rational content out,
// c1 * (t79 + 0.0026662223 s1) becomes 1e-10 * (1e10 t79 + 26662223 s1) * c1, and nested sums
// multiply such contents up (1e-10 * ((1e10 t79 + ...) c1 + ...); for a URDF's 15-digit
// decimals 3.9e39 * ... * 1.8e-42, which float cannot hold). Those numbers cannot be kept in
// a GiNaC expression, so this pass builds its own tree: every sum factor is scaled so that its
// largest coefficient is 1 in magnitude (bottom up, so nested contents cancel), and the
// product's remaining coefficient goes back into one sum factor where that costs no extra
// multiplication. The choices depend on exact rationals and on the printed names only, never
// on GiNaC's internal (hash) order. ops.cpp counts this tree and emit.cpp prints it.
#pragma once
#include <ginac/ginac.h>

#include <string>
#include <utility>
#include <vector>

namespace dyngen::gen {

struct Node {
  enum class Kind { number, atom, sum, product };
  Kind kind = Kind::number;
  GiNaC::numeric value{0};  // number: its value; product: its coefficient
  GiNaC::ex atom;           // atom: a symbol
  std::vector<Node> terms;  // sum: two or more terms, none of them a sum
  std::vector<std::pair<Node, long>> factors;  // product: atoms and sums, each to a non-zero integer power
};

/// e in normal form (throws std::logic_error on anything but numbers, symbols, sums, products
/// and integer powers).
Node normal_form(const GiNaC::ex& e);

/// A text of the node that depends only on symbol names and exact values, up to the sign of a
/// sum (GiNaC may hold A * c or (-A) * (-c)): for choosing between sums.
std::string node_text(const Node& n);

}  // namespace dyngen::gen
