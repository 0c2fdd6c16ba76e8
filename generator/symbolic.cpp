#include "symbolic.hpp"

#include <fmt/core.h>

#include <charconv>
#include <cstdlib>
#include <stdexcept>

#include "ops.hpp"

namespace dyngen::gen {

using GiNaC::ex;

SymbolTable::SymbolTable(int n) : dof(n) {
  for (int i = 1; i <= n; ++i) {
    q.emplace_back(fmt::format("q{}", i));
    qd.emplace_back(fmt::format("qd{}", i));
    qdd.emplace_back(fmt::format("qdd{}", i));
    s.emplace_back(fmt::format("s{}", i));
    c.emplace_back(fmt::format("c{}", i));
  }
}

int SymbolTable::joint_of_q(const ex& e) const {
  for (int i = 0; i < dof; ++i)
    if (e.is_equal(q[static_cast<std::size_t>(i)])) return i;
  return -1;
}

namespace {
thread_local Tape* active_tape = nullptr;
}

Tape* current_tape() { return active_tape; }
Recording::Recording(Tape& tape) { active_tape = &tape; }
Recording::~Recording() { active_tape = nullptr; }

Tape::Tape(const SymbolTable& symbols, const SimplifyOptions& options) : symbols_(symbols), options_(options) {
  for (int i = 0; i < symbols.dof; ++i) {
    const auto k = static_cast<std::size_t>(i);
    cos_squared_[GiNaC::pow(symbols.c[k], 2)] = 1 - GiNaC::pow(symbols.s[k], 2);
  }
}

ex Tape::reduce_trig(const ex& e) const {
  if (!options_.trig) return e;
  const ex reduced = e.subs(cos_squared_, GiNaC::subs_options::algebraic).expand();
  return count_ops(reduced).arithmetic() < count_ops(e).arithmetic() ? reduced : e;
}

ex Tape::settle(const ex& e) {
  if (GiNaC::is_a<GiNaC::numeric>(e) || GiNaC::is_a<GiNaC::symbol>(e)) return e;
  const ex expanded = reduce_trig(e.expand());
  const int cost_expanded = count_ops(expanded).arithmetic();
  if (cost_expanded <= options_.keep_ops) return expanded;
  return name(cost_expanded <= count_ops(e).arithmetic() ? expanded : e);
}

ex Tape::name(const ex& e) {
  if (options_.cse) {
    if (auto it = index_.find(e); it != index_.end()) return it->second;
    if (auto it = index_.find(-e); it != index_.end()) return -it->second;
  }
  GiNaC::symbol t(fmt::format("t{}", temps_.size() + 1));  // fmt: GCC 12 warns falsely on "t" + to_string
  temps_.push_back({t, e});
  if (options_.cse) index_.emplace(e, t);
  return t;
}

GiNaC::numeric exact_decimal(double v) {
  char buf[64];
  const auto res = std::to_chars(buf, buf + sizeof buf, v);  // shortest text that round-trips
  std::string digits;  // the decimal digits, sign first, without the point
  long exponent = 0;
  bool after_point = false;
  for (const char* p = buf; p != res.ptr; ++p) {
    if (*p == 'e') {
      exponent += std::strtol(p + 1, nullptr, 10);
      break;
    }
    if (*p == '.') {
      after_point = true;
      continue;
    }
    digits.push_back(*p);
    if (after_point) --exponent;
  }
  const GiNaC::numeric value(digits.c_str());
  const GiNaC::numeric scale = GiNaC::pow(GiNaC::numeric(10), GiNaC::numeric(exponent < 0 ? -exponent : exponent));
  return exponent >= 0 ? value * scale : value / scale;
}

Sym Sym::settle(const GiNaC::ex& e) {
  Tape* tape = active_tape;
  return Sym(tape ? tape->settle(e) : e);
}

namespace {
int joint_index(const Sym& x, const char* function) {
  Tape* tape = active_tape;
  const int i = tape ? tape->symbols().joint_of_q(x.expr()) : -1;
  if (i < 0) throw std::logic_error(std::string(function) + " of an expression that is not a joint variable");
  return i;
}
}  // namespace

Sym sin(const Sym& x) { return Sym(active_tape->symbols().s[static_cast<std::size_t>(joint_index(x, "sin"))]); }
Sym cos(const Sym& x) { return Sym(active_tape->symbols().c[static_cast<std::size_t>(joint_index(x, "cos"))]); }

}  // namespace dyngen::gen

namespace dyngen {
gen::Sym ScalarTraits<gen::Sym>::constant(double v) { return gen::Sym(gen::exact_decimal(v)); }
}  // namespace dyngen
