#include "renormalize.hpp"

#include <fmt/core.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <string>
#include <unordered_map>
#include <vector>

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

namespace {

std::string name_of(const ex& symbol) { return GiNaC::ex_to<GiNaC::symbol>(symbol).get_name(); }

// The symbols a term of a sum multiplies by (to a positive power).
std::vector<ex> factors_of(const ex& term) {
  std::vector<ex> out;
  auto take = [&out](const ex& f) {
    if (is_a<GiNaC::symbol>(f)) out.push_back(f);
    else if (is_a<GiNaC::power>(f) && is_a<GiNaC::symbol>(f.op(0)) && is_a<GiNaC::numeric>(f.op(1)) &&
             GiNaC::ex_to<GiNaC::numeric>(f.op(1)).is_pos_integer())
      out.push_back(f.op(0));
  };
  if (is_a<GiNaC::mul>(term)) {
    for (const ex& f : term) take(f);
  } else {
    take(term);
  }
  return out;
}

// Results of factor_symbols by expression and tries: without common-subexpression elimination
// the same subexpressions recur all over a program, and factoring each again was most of the
// Lagrange-Euler's simplification time.
using FactorMemo = std::unordered_map<ex, ex, std::hash<ex>, GiNaC::ex_is_equal>;

ex factor_symbols_uncached(const ex& e, bool factor, int tries, FactorMemo (&memo)[2]);

// e with sums inside products factored; for a sum, the best of leaving it (its terms factored)
// and taking out each of its `tries` most frequent shared symbols (inner sums greedily, tries = 1).
ex factor_symbols(const ex& e, bool factor, int tries, FactorMemo (&memo)[2]) {
  if (!is_a<GiNaC::mul>(e) && !is_a<GiNaC::add>(e)) return e;
  FactorMemo& known = memo[tries == 1 ? 0 : 1];
  if (auto it = known.find(e); it != known.end()) return it->second;
  ex r = factor_symbols_uncached(e, factor, tries, memo);
  known.emplace(e, r);
  return r;
}

ex factor_symbols_uncached(const ex& e, bool factor, int tries, FactorMemo (&memo)[2]) {
  if (is_a<GiNaC::mul>(e)) {
    ex r = 1;
    for (const ex& f : e) r *= is_a<GiNaC::add>(f) ? factor_symbols(f, factor, 1, memo) : f;
    return r;
  }
  if (!is_a<GiNaC::add>(e)) return e;
  ex best = 0;
  for (const ex& term : e) best += is_a<GiNaC::mul>(term) ? factor_symbols(term, factor, 1, memo) : term;
  // By name, not by GiNaC's order: that compares hashes, which differ from run to run.
  std::map<std::string, std::pair<ex, int>> frequency;
  for (const ex& term : e)
    for (const ex& s : factors_of(term)) {
      auto& entry = frequency[name_of(s)];
      entry.first = s;
      ++entry.second;
    }
  std::vector<std::pair<ex, int>> shared;
  for (const auto& [name, entry] : frequency)
    if (entry.second >= 2) shared.push_back(entry);
  if (shared.empty()) return best;  // nothing to try: no need to count
  OpCount best_cost = count_ops(best, factor);
  std::stable_sort(shared.begin(), shared.end(), [](const auto& a, const auto& b) { return a.second > b.second; });
  if (static_cast<int>(shared.size()) > tries) shared.resize(static_cast<std::size_t>(tries));
  for (const auto& [s, count] : shared) {
    ex inside = 0, rest = 0;
    for (const ex& term : e) {
      const std::vector<ex> f = factors_of(term);
      if (std::any_of(f.begin(), f.end(), [&s = s](const ex& x) { return x.is_equal(s); })) inside += term / s;
      else rest += term;
    }
    const ex candidate = s * factor_symbols(inside, factor, 1, memo) + factor_symbols(rest, factor, 1, memo);
    const OpCount cost = count_ops(candidate, factor);
    if (cheaper(cost, best_cost)) best = candidate, best_cost = cost;
  }
  return best;
}

}  // namespace

bool factor_common_symbols(Program& p) {
  constexpr int kTries = 3;  // 1 to 8 gave the same PUMA-600 counts
  bool changed = false;
  FactorMemo memo[2];  // one program, one factor setting
  auto redo = [&](ex& e) {
    if (!is_a<GiNaC::add>(e) && !is_a<GiNaC::mul>(e)) return;
    const ex r = factor_symbols(e, p.factor, kTries, memo);
    if (cheaper(count_ops(r, p.factor), count_ops(e, p.factor))) {
      e = r;
      changed = true;
    }
  };
  for (Temp& t : p.temps)
    if (!t.fixed_name) redo(t.definition);
  for (ex& o : p.outputs) redo(o);
  return changed;
}

namespace {

// Two symbols by their names (GiNaC's order compares hashes, which differ from run to run;
// the names of one program's symbols are distinct).
using Pair = std::pair<std::string, std::string>;
struct Counted {
  ex a, b;
  int count = 0;
};

// Every pair of distinct symbols some product in e multiplies by, once per product: added to
// count (sign +1) or taken from it (sign -1, for an expression being replaced).
void count_pairs(const ex& e, std::map<Pair, Counted>& count, int sign = 1) {
  for (auto it = e.preorder_begin(); it != e.preorder_end(); ++it) {
    if (!is_a<GiNaC::mul>(*it)) continue;
    std::vector<ex> f = factors_of(*it);
    std::sort(f.begin(), f.end(), [](const ex& x, const ex& y) { return name_of(x) < name_of(y); });
    for (std::size_t i = 0; i < f.size(); ++i)
      for (std::size_t j = i + 1; j < f.size(); ++j) {
        Counted& c = count[{name_of(f[i]), name_of(f[j])}];
        c.a = f[i];
        c.b = f[j];
        c.count += sign;
      }
  }
}

}  // namespace

bool share_products(Program& p) {
  bool changed = false;
  std::set<Pair> rejected;
  // At most 100 pairs named. The family's functions settle well within 100 (the same counts as
  // with 400); L-E keeps 2980 of the 2788 multiplications 400 rounds reach.
  constexpr int kRounds = 100;
  // Counted once, then kept up to date by the edits of each round: recounting the whole
  // program every round was most of this pass's time on the Lagrange-Euler's thousands of temps.
  std::map<Pair, Counted> count;
  for (const Temp& t : p.temps) count_pairs(t.definition, count);
  for (const ex& o : p.outputs) count_pairs(o, count);
  for (int round = 0; round < kRounds && rejected.size() < 40; ++round) {
    const Pair* best = nullptr;
    int most = 1;
    for (const auto& [pair, c] : count)
      if (c.count > most && !rejected.count(pair)) best = &pair, most = c.count;
    if (!best) break;
    const Pair pair = *best;
    const ex a = count[pair].a, b = count[pair].b;
    // After the definitions of both (inputs, sines and cosines come first); a temp that is the
    // product already lends its name.
    const ex product = a * b;
    std::size_t at = 0;
    ex name;
    for (std::size_t i = 0; i < p.temps.size(); ++i) {
      if (p.temps[i].name.is_equal(a) || p.temps[i].name.is_equal(b)) at = i + 1;
      if (!p.temps[i].fixed_name && p.temps[i].definition.is_equal(product)) {
        name = p.temps[i].name;
        at = i + 1;
        break;
      }
    }
    const bool existing = !name.is_zero();
    if (!existing) name = GiNaC::symbol(fmt::format("pair{}", round));
    OpCount before, after;
    after.mul = existing ? 0 : 1;  // the new temp
    std::vector<std::pair<ex*, ex>> edits;
    auto rewrite = [&](ex& e) {
      if (!e.has(a) || !e.has(b)) return;
      const ex r = e.subs(product == name, GiNaC::subs_options::algebraic);
      if (r.is_equal(e)) return;
      before += count_ops(e, p.factor);
      after += count_ops(r, p.factor);
      edits.emplace_back(&e, r);
    };
    for (std::size_t i = at; i < p.temps.size(); ++i)
      if (!p.temps[i].fixed_name) rewrite(p.temps[i].definition);
    for (ex& o : p.outputs) rewrite(o);
    if (!cheaper(after, before)) {
      rejected.insert(pair);
      continue;
    }
    for (auto& [e, r] : edits) {
      count_pairs(*e, count, -1);
      count_pairs(r, count);
      *e = r;
    }
    changed = true;
    if (existing) continue;
    count_pairs(product, count);
    const std::string banner = at < p.temps.size() ? std::move(p.temps[at].banner) : std::string();
    if (at < p.temps.size()) p.temps[at].banner.clear();
    p.temps.insert(p.temps.begin() + static_cast<std::ptrdiff_t>(at), Temp{name, product, banner});
  }
  return changed;
}

}  // namespace dyngen::gen
