#include "ops.hpp"

#include <fmt/core.h>

#include <charconv>
#include <cstdlib>
#include <set>
#include <unordered_map>

namespace dyngen::gen {

using GiNaC::ex;

std::string OpCount::str() const { return fmt::format("{} mul, {} add, {} div, {} sin, {} cos", mul, add, div, sin, cos); }

namespace {

bool is_unit(const GiNaC::numeric& c) { return c.is_equal(1) || c.is_equal(-1); }

void count(const Node& e, OpCount& n, bool factor) {
  switch (e.kind) {
    case Node::Kind::number:
    case Node::Kind::atom: return;
    case Node::Kind::sum: {
      n.add += static_cast<long>(e.terms.size()) - 1;
      std::set<std::string> coefficients;
      for (const Node& term : e.terms) {
        count(term, n, factor);
        const std::string key = coefficient_key(term, factor);
        if (!key.empty() && !coefficients.insert(key).second) --n.mul;  // c * (a + b): one product saved
      }
      return;
    }
    case Node::Kind::product: {
      long factors = is_unit(e.value) ? 0 : 1, divisors = 0;
      for (const auto& [base, k] : e.factors) {
        for (long j = 0; j < std::abs(k); ++j) count(base, n, factor);  // printed |k| times
        if (k > 0) factors += k;
        else divisors -= k;
      }
      if (factors > 0) n.mul += factors - 1;
      n.div += divisors;
      return;
    }
  }
}

}  // namespace

std::string coefficient_key(const Node& term, bool factor) {
  if (!factor || term.kind != Node::Kind::product) return {};
  const GiNaC::numeric a = GiNaC::abs(term.value);
  if (a.is_equal(1) || term.factors.empty()) return {};
  char buf[32];
  return std::string(buf, std::to_chars(buf, buf + sizeof buf, a.to_double()).ptr);
}

OpCount count_ops(const Node& e, bool factor) {
  OpCount n;
  count(e, n, factor);
  return n;
}

// Remembered: the passes count the same expressions again and again (every temp of a program
// per trial in cancel_rotations, each edited expression per round in share_products), and the
// normal form behind a count was a third of the generator's time. A cleared cache only costs time.
OpCount count_ops(const ex& e, bool factor) {
  if (GiNaC::is_a<GiNaC::symbol>(e) || GiNaC::is_a<GiNaC::numeric>(e)) return {};
  thread_local std::unordered_map<ex, OpCount, std::hash<ex>, GiNaC::ex_is_equal> known[2];
  auto& cache = known[factor ? 1 : 0];
  if (auto it = cache.find(e); it != cache.end()) return it->second;
  if (cache.size() > 200000) cache.clear();
  const OpCount n = count_ops(normal_form(e), factor);
  cache.emplace(e, n);
  return n;
}

}  // namespace dyngen::gen
