#include "program.hpp"

#include <fmt/core.h>

#include <cstdlib>
#include <map>

namespace dyngen::gen {

using GiNaC::ex;
using GiNaC::ex_is_less;

OpCount Program::ops() const {
  OpCount n;
  for (const Temp& t : temps) n += count_ops(t.definition, factor);
  for (const ex& o : outputs) n += count_ops(o, factor);
  return n;
}

std::set<ex, ex_is_less> Program::symbols() const {
  std::set<ex, ex_is_less> out;
  auto scan = [&out](const ex& e) {
    for (auto it = e.preorder_begin(); it != e.preorder_end(); ++it)
      if (GiNaC::is_a<GiNaC::symbol>(*it)) out.insert(*it);
  };
  for (const Temp& t : temps) scan(t.definition);
  for (const ex& o : outputs) scan(o);
  return out;
}

namespace {

using Index = std::map<ex, std::size_t, ex_is_less>;  // temp symbol -> position; lookups only

Index index_of(const Program& p) {
  Index index;
  for (std::size_t i = 0; i < p.temps.size(); ++i) index.emplace(p.temps[i].name, i);
  return index;
}

// Calls use(k) for every occurrence of temp k in e.
template <class F> void for_each_temp(const ex& e, const Index& index, F&& use) {
  if (GiNaC::is_a<GiNaC::symbol>(e)) {
    if (auto it = index.find(e); it != index.end()) use(it->second);
    return;
  }
  if (GiNaC::is_a<GiNaC::power>(e) && GiNaC::is_a<GiNaC::symbol>(e.op(0))) {  // t^k is printed t * ... * t
    const long k = GiNaC::ex_to<GiNaC::numeric>(e.op(1)).to_long();
    for (long j = 0; j < std::abs(k); ++j) for_each_temp(e.op(0), index, use);
    return;
  }
  for (const ex& child : e) for_each_temp(child, index, use);
}

// e with symbols replaced by their values in m. GiNaC's subs() with a map of thousands of
// entries was the slowest step of the generator; this visits each node once and rebuilds only
// what changed.
class Substitute : public GiNaC::map_function {
 public:
  explicit Substitute(const std::map<ex, ex, ex_is_less>& m) : m_(m) {}
  ex operator()(const ex& e) override {
    if (GiNaC::is_a<GiNaC::symbol>(e)) {
      auto it = m_.find(e);
      return it == m_.end() ? e : it->second;
    }
    if (GiNaC::is_a<GiNaC::numeric>(e) || !has_symbol_in_map(e)) return e;
    return e.map(*this);
  }

 private:
  bool has_symbol_in_map(const ex& e) {
    if (auto it = seen_.find(e); it != seen_.end()) return it->second;
    bool found = false;
    for (const ex& child : e) {
      found = GiNaC::is_a<GiNaC::symbol>(child) ? m_.count(child) > 0
                                               : !GiNaC::is_a<GiNaC::numeric>(child) && has_symbol_in_map(child);
      if (found) break;
    }
    seen_.emplace(e, found);
    return found;
  }
  const std::map<ex, ex, ex_is_less>& m_;
  std::map<ex, bool, ex_is_less> seen_;
};

std::vector<int> use_counts(const Program& p, const Index& index) {
  std::vector<int> uses(p.temps.size(), 0);
  std::vector<bool> live(p.temps.size(), false);
  auto count = [&](std::size_t k) { ++uses[k]; live[k] = true; };
  for (const ex& o : p.outputs) for_each_temp(o, index, count);
  for (std::size_t i = p.temps.size(); i-- > 0;)
    if (live[i]) for_each_temp(p.temps[i].definition, index, count);
  return uses;
}

// Temps that some expression divides by. They keep their names: inlined, a sum as a divisor
// would have GiNaC take out its content (1/(c A) = c^-1 A^-1, A with integer coefficients), and
// for the rationals of a URDF's decimals that content is far beyond float (1.25e43 / (1e41 x + ...)).
std::vector<bool> divisors(const Program& p, const Index& index) {
  std::vector<bool> divisor(p.temps.size(), false);
  auto scan = [&](const ex& e) {
    for (GiNaC::const_preorder_iterator it = e.preorder_begin(); it != e.preorder_end(); ++it)
      if (GiNaC::is_a<GiNaC::power>(*it) && GiNaC::is_a<GiNaC::symbol>(it->op(0)) &&
          GiNaC::ex_to<GiNaC::numeric>(it->op(1)).is_negative())
        if (auto t = index.find(it->op(0)); t != index.end()) divisor[t->second] = true;
  };
  for (const Temp& t : p.temps) scan(t.definition);
  for (const ex& o : p.outputs) scan(o);
  return divisor;
}

}  // namespace

void eliminate_dead_code(Program& p) {
  const Index index = index_of(p);
  const std::vector<int> uses = use_counts(p, index);
  std::vector<Temp> kept;
  std::string banner;  // of dropped temps, carried to the next kept one
  for (std::size_t i = 0; i < p.temps.size(); ++i) {
    if (!p.temps[i].banner.empty()) banner = p.temps[i].banner;
    if (uses[i] == 0) continue;
    kept.push_back(p.temps[i]);
    kept.back().banner = std::move(banner);
    banner.clear();
  }
  p.temps = std::move(kept);
}

void inline_single_use(Program& p) {
  eliminate_dead_code(p);
  const Index index = index_of(p);
  const std::vector<int> uses = use_counts(p, index);
  const std::vector<bool> divisor = divisors(p, index);
  std::map<ex, ex, ex_is_less> inlined;  // temp symbol -> its definition, itself already inlined
  std::vector<Temp> kept;
  std::string banner;
  for (std::size_t i = 0; i < p.temps.size(); ++i) {
    Substitute substitute(inlined);
    const ex definition = substitute(p.temps[i].definition);
    if (!p.temps[i].banner.empty()) banner = p.temps[i].banner;
    // A temp that simplified to a number or to another name (t = 0 where terms cancelled, t = t5)
    // is propagated into all its users, where GiNaC folds it (x + 0, 0 * y).
    const bool trivial = GiNaC::is_a<GiNaC::numeric>(definition) || GiNaC::is_a<GiNaC::symbol>(definition);
    if ((uses[i] == 1 || trivial) && !divisor[i]) {
      inlined[p.temps[i].name] = definition;
    } else {
      kept.push_back({p.temps[i].name, definition, std::move(banner), p.temps[i].fixed_name});
      banner.clear();
    }
  }
  Substitute substitute(inlined);
  for (ex& o : p.outputs) o = substitute(o);
  p.temps = std::move(kept);
}

bool cancel_rotations(Program& p, const SymbolTable& symbols) {
  bool improved = false;
  for (int k = 0; k < symbols.dof; ++k) {
    const ex& s_k = symbols.s[static_cast<std::size_t>(k)];
    const ex& c_k = symbols.c[static_cast<std::size_t>(k)];
    auto has_trig = [&](const ex& e) { return e.has(s_k) || e.has(c_k); };
    std::map<ex, ex, ex_is_less> rotated;  // temps that multiply by s_k or c_k -> their definitions
    for (const Temp& t : p.temps)
      if (!t.fixed_name && has_trig(t.definition)) rotated.emplace(t.name, t.definition);
    if (rotated.empty()) continue;
    auto uses_rotated = [&](const ex& e) {  // one walk over e, not one e.has() per rotated temp
      for (auto it = e.preorder_begin(); it != e.preorder_end(); ++it)
        if (GiNaC::is_a<GiNaC::symbol>(*it) && rotated.count(*it)) return true;
      return false;
    };
    // In each user that itself multiplies by s_k or c_k, the terms that do are expanded with the
    // rotated temps written out, and s_k^2 + c_k^2 = 1 is applied; the other terms stay as they are.
    auto rewrite = [&](const ex& e) -> ex {
      if (!has_trig(e) || !uses_rotated(e)) return e;
      ex touched = 0, rest = 0;
      if (GiNaC::is_a<GiNaC::add>(e)) {
        for (const ex& term : e) (has_trig(term) && uses_rotated(term) ? touched : rest) += term;
      } else {
        touched = e;
      }
      Substitute substitute(rotated);
      return rest + reduce_trig(substitute(touched).expand(), symbols, p.factor, false);
    };
    Program trial = p;
    for (Temp& t : trial.temps) t.definition = rewrite(t.definition);
    for (ex& o : trial.outputs) o = rewrite(o);
    eliminate_dead_code(trial);
    const OpCount before = p.ops(), after = trial.ops();
    if (after.arithmetic() < before.arithmetic() || (after.arithmetic() == before.arithmetic() && after.mul < before.mul)) {
      p = std::move(trial);
      improved = true;
    }
  }
  return improved;
}

void renumber(Program& p) {
  std::map<ex, ex, ex_is_less> rename;
  std::vector<Temp> temps;
  std::size_t number = 0;
  for (const Temp& old : p.temps) {
    Substitute substitute(rename);
    const ex d = substitute(old.definition);
    if (old.fixed_name) {
      temps.push_back({old.name, d, old.banner, true});
      continue;
    }
    GiNaC::symbol t(fmt::format("t{}", ++number));
    rename[old.name] = t;
    temps.push_back({t, d, old.banner});
  }
  Substitute substitute(rename);
  for (ex& o : p.outputs) o = substitute(o);
  p.temps = std::move(temps);
}

}  // namespace dyngen::gen
