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
  for (int i = 1; i <= n; ++i) fc.emplace_back(fmt::format("fc{}", i));
  coulomb.assign(static_cast<std::size_t>(n), {GiNaC::ex(0), GiNaC::ex(0)});
}

void SymbolTable::add_tau() {
  for (int i = 1; i <= dof; ++i) tau.emplace_back(fmt::format("tau{}", i));
}

void SymbolTable::add_parameters(int count) {
  for (int k = 0; k < count; ++k) pi.emplace_back(fmt::format("pi{}", k));
}

void SymbolTable::add_motion_signs() {
  for (int i = 1; i <= dof; ++i) {
    moving_up.emplace_back(fmt::format("up{}", i));
    moving_down.emplace_back(fmt::format("down{}", i));
  }
}

void SymbolTable::add_angle_sum(int i, int j) {
  const std::string ij = j < 9 ? fmt::format("{}{}", i + 1, j + 1) : fmt::format("{}_{}", i + 1, j + 1);
  angle_sums.push_back({i, j, GiNaC::realsymbol("s" + ij), GiNaC::realsymbol("c" + ij)});
}

int SymbolTable::joint_of_q(const ex& e) const {
  for (int i = 0; i < dof; ++i)
    if (e.is_equal(q[static_cast<std::size_t>(i)])) return i;
  return -1;
}

int SymbolTable::joint_of_qd(const ex& e) const {
  for (int i = 0; i < dof; ++i)
    if (e.is_equal(qd[static_cast<std::size_t>(i)])) return i;
  return -1;
}

namespace {
thread_local Tape* active_tape = nullptr;
}

Tape* current_tape() { return active_tape; }
Recording::Recording(Tape& tape) : previous_(active_tape) { active_tape = &tape; }
Recording::~Recording() { active_tape = previous_; }

Tape::Tape(const SymbolTable& symbols, const SimplifyOptions& options) : symbols_(symbols), options_(options) {}

ex reduce_trig(const ex& e, const SymbolTable& symbols, bool factor, bool angle_sums) {
  // Each rule is substituted on its own, in a fixed order (joints in order; for an angle sum the
  // cosine before the sine), never as one exmap: a map is ordered by GiNaC's hash order, and
  // where two rules match one term (c_i c_j and s_i c_j in s_i c_i c_j) the first applied wins.
  using Rule = std::pair<ex, ex>;
  auto apply = [](const ex& x, const std::vector<Rule>& rules) {
    ex r = x.expand();
    for (const Rule& rule : rules) r = r.subs(rule.first == rule.second, GiNaC::subs_options::algebraic).expand();
    return r;
  };
  std::vector<Rule> cos_squared;
  for (int i = 0; i < symbols.dof; ++i) {
    const auto k = static_cast<std::size_t>(i);
    if (e.has(symbols.c[k])) cos_squared.emplace_back(GiNaC::pow(symbols.c[k], 2), 1 - GiNaC::pow(symbols.s[k], 2));
  }
  if (cos_squared.empty()) return e;
  ex best = e;
  long best_cost = count_ops(best, factor).arithmetic();
  auto try_rewrite = [&](const std::vector<Rule>& rules) {
    const ex r = apply(best, rules);
    const long cost = count_ops(r, factor).arithmetic();
    if (cost < best_cost) best = r, best_cost = cost;
  };
  try_rewrite(cos_squared);
  for (const SymbolTable::AngleSum& a : symbols.angle_sums) {
    if (!angle_sums) break;
    const auto i = static_cast<std::size_t>(a.i), j = static_cast<std::size_t>(a.j);
    if (!best.has(symbols.c[i]) || !best.has(symbols.c[j])) continue;
    // cos(qi + qj) = ci cj - si sj, sin(qi + qj) = si cj + ci sj
    try_rewrite({{symbols.c[i] * symbols.c[j], a.c + symbols.s[i] * symbols.s[j]},
                 {symbols.s[i] * symbols.c[j], a.s - symbols.c[i] * symbols.s[j]}});
  }
  return best;
}

ex Tape::settle(const ex& e) {
  if (GiNaC::is_a<GiNaC::numeric>(e) || GiNaC::is_a<GiNaC::symbol>(e)) return e;
  const ex expanded = options_.trig ? reduce_trig(e.expand(), symbols_, options_.factor, options_.angle_sums) : e.expand();
  const long cost_expanded = count_ops(expanded, options_.factor).arithmetic();
  if (cost_expanded <= options_.keep_ops && !GiNaC::is_a<GiNaC::add>(expanded)) return expanded;
  return name(cost_expanded <= count_ops(e, options_.factor).arithmetic() ? expanded : e);
}

ex Tape::name(const ex& e) {
  if (options_.cse) {
    if (auto it = index_.find(e); it != index_.end()) return it->second;
    if (auto it = index_.find(-e); it != index_.end()) return -it->second;
  }
  GiNaC::symbol t(fmt::format("t{}", temps_.size() + 1));  // fmt: GCC 12 warns falsely on "t" + to_string
  temps_.push_back({t, e, std::move(pending_banner_)});
  pending_banner_.clear();
  if (options_.cse) index_.emplace(e, t);
  return t;
}

ex Tape::parameter(double value) {
  if (auto it = parameter_index_.find(value); it != parameter_index_.end()) return it->second;
  GiNaC::symbol k(fmt::format("k{}", parameters_.size() + 1));
  parameters_.emplace_back(k, value);
  parameter_index_.emplace(value, k);
  return k;
}

GiNaC::numeric exact_decimal(double v) {
  char buf[64];
  const auto res = std::to_chars(buf, buf + sizeof buf, v);  // shortest text that round-trips
  std::string digits;  // the decimal digits, sign first, without the point
  long exponent = 0;
  bool after_point = false;
  for (const char* p = buf; p != res.ptr; ++p) {
    if (*p == 'e') {
      long e = 0;
      const char* q = p + 1;
      if (q != res.ptr && *q == '+') ++q;  // to_chars writes "1e+300"; from_chars takes no '+'
      std::from_chars(q, res.ptr, e);      // bounded: buf is not NUL-terminated (strtol read on)
      exponent += e;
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
void LinkMarker<gen::Sym>::mark(int link, const char* pass) {
  if (gen::Tape* tape = gen::current_tape()) tape->banner(fmt::format("link {}, {}", link, pass));
}

gen::Sym CoulombFriction<gen::Sym>::of(const gen::Sym& qd, const gen::Sym& positive, const gen::Sym& negative) {
  gen::Tape* tape = gen::current_tape();
  const int i = tape ? tape->symbols().joint_of_qd(qd.expr()) : -1;
  if (i < 0) throw std::logic_error("Coulomb friction of an expression that is not a joint velocity");
  const gen::SymbolTable& t = tape->symbols();
  const auto k = static_cast<std::size_t>(i);
  if (!t.moving_up.empty())  // the regressor: any values, by the two switches
    return positive * gen::Sym(t.moving_up[k]) + negative * gen::Sym(t.moving_down[k]);
  return gen::Sym(t.fc[k]);  // its values: SymbolTable::coulomb
}

gen::Sym ScalarTraits<gen::Sym>::constant(double v) {
  gen::Tape* tape = gen::current_tape();
  if (tape && !tape->options().fold) return gen::Sym(tape->parameter(v));
  return gen::Sym(gen::exact_decimal(v));
}
}  // namespace dyngen
