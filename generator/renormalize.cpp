#include "renormalize.hpp"

#include <cmath>

namespace dyngen::gen {

using GiNaC::ex;
using GiNaC::is_a;

namespace {

// An upper bound on the terms of e.expand(): products of sums multiply out. Expressions whose
// expansion would be far larger than their printed cost are not tried (it could not be cheaper
// unless almost everything cancels, and expanding them is what takes the time).
double expanded_terms(const ex& e) {
  if (is_a<GiNaC::add>(e)) {
    double n = 0;
    for (const ex& t : e) n += expanded_terms(t);
    return n;
  }
  if (is_a<GiNaC::mul>(e)) {
    double n = 1;
    for (const ex& f : e) n *= expanded_terms(f);
    return n;
  }
  if (is_a<GiNaC::power>(e) && is_a<GiNaC::add>(e.op(0)) && is_a<GiNaC::numeric>(e.op(1))) {
    const double k = GiNaC::ex_to<GiNaC::numeric>(e.op(1)).to_double();
    return k > 0 ? std::pow(expanded_terms(e.op(0)), k) : 1;
  }
  return 1;
}

// Kept only where no count gets worse: trading multiplications for additions is the recording
// policies' choice (generate.cpp), not this pass's.
bool cheaper(const OpCount& a, const OpCount& b) {
  return a.mul <= b.mul && a.add <= b.add && a.div <= b.div && a.arithmetic() < b.arithmetic();
}

}  // namespace

bool renormalize(Program& p, const SymbolTable& symbols, const SimplifyOptions& options) {
  bool changed = false;
  auto redo = [&](ex& e) {
    if (is_a<GiNaC::numeric>(e) || is_a<GiNaC::symbol>(e)) return;
    const OpCount now = count_ops(e, p.factor);
    if (expanded_terms(e) > 8.0 * static_cast<double>(now.arithmetic() + 8)) return;
    const ex expanded = e.expand();
    const ex r = options.trig ? reduce_trig(expanded, symbols, p.factor, false) : expanded;
    if (cheaper(count_ops(r, p.factor), now)) {
      e = r;
      changed = true;
    }
  };
  for (Temp& t : p.temps)
    if (!t.fixed_name) redo(t.definition);
  for (ex& o : p.outputs) redo(o);
  return changed;
}

}  // namespace dyngen::gen
