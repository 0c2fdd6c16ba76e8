#include "program.hpp"

#include <fmt/core.h>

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

void renumber(Program& p) {
  GiNaC::exmap rename;
  std::vector<Temp> temps;
  for (std::size_t i = 0; i < p.temps.size(); ++i) {
    GiNaC::symbol t(fmt::format("t{}", i + 1));
    const ex d = rename.empty() ? p.temps[i].definition
                                : p.temps[i].definition.subs(rename, GiNaC::subs_options::no_pattern);
    rename[p.temps[i].name] = t;
    temps.push_back({t, d});
  }
  for (ex& o : p.outputs) o = o.subs(rename, GiNaC::subs_options::no_pattern);
  p.temps = std::move(temps);
}

}  // namespace dyngen::gen
