#include "program.hpp"

#include <map>
#include <set>

namespace dyngen::gen {

using GiNaC::ex;
using GiNaC::ex_is_less;

OpCount Program::ops() const {
  OpCount n;
  for (const Temp& t : temps) n += count_ops(t.definition);
  for (const ex& o : outputs) n += count_ops(o);
  return n;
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
  for (const ex& child : e) for_each_temp(child, index, use);
}

std::vector<int> use_counts(const Program& p, const Index& index) {
  std::vector<int> uses(p.temps.size(), 0);
  std::vector<bool> live(p.temps.size(), false);
  auto count = [&](std::size_t k) { ++uses[k]; live[k] = true; };
  for (const ex& o : p.outputs) for_each_temp(o, index, count);
  for (std::size_t i = p.temps.size(); i-- > 0;)
    if (live[i]) for_each_temp(p.temps[i].definition, index, count);
  return uses;
}

}  // namespace

void eliminate_dead_code(Program& p) {
  const Index index = index_of(p);
  const std::vector<int> uses = use_counts(p, index);
  std::vector<Temp> kept;
  for (std::size_t i = 0; i < p.temps.size(); ++i)
    if (uses[i] > 0) kept.push_back(p.temps[i]);
  p.temps = std::move(kept);
}

void inline_single_use(Program& p) {
  eliminate_dead_code(p);
  const Index index = index_of(p);
  const std::vector<int> uses = use_counts(p, index);
  GiNaC::exmap inlined;  // temp symbol -> its definition, itself already inlined
  std::vector<Temp> kept;
  for (std::size_t i = 0; i < p.temps.size(); ++i) {
    const ex definition = inlined.empty() ? p.temps[i].definition
                                          : p.temps[i].definition.subs(inlined, GiNaC::subs_options::no_pattern);
    if (uses[i] == 1)
      inlined[p.temps[i].name] = definition;
    else
      kept.push_back({p.temps[i].name, definition});
  }
  for (ex& o : p.outputs) o = o.subs(inlined, GiNaC::subs_options::no_pattern);
  p.temps = std::move(kept);
}

namespace {

ex rebuild(const ex& e, const std::vector<ex>& parts) {
  if (GiNaC::is_a<GiNaC::add>(e)) {
    ex sum = 0;
    for (const ex& x : parts) sum += x;
    return sum;
  }
  if (GiNaC::is_a<GiNaC::mul>(e)) {
    ex product = 1;
    for (const ex& x : parts) product *= x;
    return product;
  }
  return GiNaC::pow(parts[0], parts[1]);
}

bool is_compound(const ex& e) {
  return GiNaC::is_a<GiNaC::add>(e) || GiNaC::is_a<GiNaC::mul>(e) || GiNaC::is_a<GiNaC::power>(e);
}

void count_subexpressions(const ex& e, std::map<ex, int, ex_is_less>& seen) {
  if (!is_compound(e)) return;
  if (++seen[e] > 1) return;  // its parts are counted once per distinct parent
  for (const ex& child : e) count_subexpressions(child, seen);
}

class CommonSubexpressions {
 public:
  CommonSubexpressions(std::map<ex, int, ex_is_less> counts, std::size_t first_number)
      : counts_(std::move(counts)), next_(first_number) {}

  // e with every repeated compound part replaced by a name; new temps go to `before`.
  ex rewrite(const ex& e, std::vector<Temp>& before, bool top) {
    if (!is_compound(e)) return e;
    if (!top)
      if (auto it = named_.find(e); it != named_.end()) return it->second;
    std::vector<ex> parts;
    for (const ex& child : e) parts.push_back(rewrite(child, before, false));
    const ex rebuilt = rebuild(e, parts);
    const auto c = counts_.find(e);
    if (top || c == counts_.end() || c->second < 2 || count_ops(rebuilt).arithmetic() == 0) return rebuilt;
    GiNaC::symbol t("t" + std::to_string(next_++));
    before.push_back({t, rebuilt});
    named_.emplace(e, t);
    return t;
  }
  // Later occurrences of a temp's own definition use its name.
  void remember(const ex& definition, const ex& name) { named_.emplace(definition, name); }

 private:
  std::map<ex, int, ex_is_less> counts_;
  std::map<ex, ex, ex_is_less> named_;
  std::size_t next_;
};

}  // namespace

void eliminate_common_subexpressions(Program& p) {
  std::map<ex, int, ex_is_less> counts;
  for (const Temp& t : p.temps) count_subexpressions(t.definition, counts);
  for (const ex& o : p.outputs) count_subexpressions(o, counts);
  CommonSubexpressions cse(std::move(counts), p.temps.size() + 1000000);
  std::vector<Temp> temps;
  for (const Temp& t : p.temps) {
    const ex d = cse.rewrite(t.definition, temps, true);
    temps.push_back({t.name, d});
    cse.remember(t.definition, t.name);
  }
  for (ex& o : p.outputs) o = cse.rewrite(o, temps, true);
  p.temps = std::move(temps);
}

void renumber(Program& p) {
  GiNaC::exmap rename;
  std::vector<Temp> temps;
  for (std::size_t i = 0; i < p.temps.size(); ++i) {
    GiNaC::symbol t("t" + std::to_string(i + 1));
    const ex d = rename.empty() ? p.temps[i].definition
                                : p.temps[i].definition.subs(rename, GiNaC::subs_options::no_pattern);
    rename[p.temps[i].name] = t;
    temps.push_back({t, d});
  }
  for (ex& o : p.outputs) o = o.subs(rename, GiNaC::subs_options::no_pattern);
  p.temps = std::move(temps);
}

}  // namespace dyngen::gen
