#include "ops.hpp"

#include <fmt/core.h>

#include <charconv>
#include <cstdlib>
#include <set>

namespace dyngen::gen {

using GiNaC::ex;
using GiNaC::is_a;

std::string OpCount::str() const { return fmt::format("{} mul, {} add, {} div, {} sin, {} cos", mul, add, div, sin, cos); }

namespace {

bool is_unit(const GiNaC::numeric& c) { return c.is_equal(1) || c.is_equal(-1); }

// Would c * sum need more products written out than c times the sum? Every term that is not
// a number and has no coefficient of its own would gain one.
bool worth_distributing(const ex& sum) {
  for (const ex& term : sum) {
    if (is_a<GiNaC::numeric>(term)) continue;
    const ex c = is_a<GiNaC::mul>(term) ? term.op(term.nops() - 1) : ex(1);
    if (!is_a<GiNaC::numeric>(c) || is_unit(GiNaC::ex_to<GiNaC::numeric>(c))) return false;
  }
  return true;
}

void count(const ex& e, OpCount& n, bool factor);

void count_product(const Product& p, OpCount& n, bool factor) {
  long factors = is_unit(p.coefficient) ? 0 : 1, divisors = 0;
  for (const auto& [base, k] : p.factors) {
    for (long j = 0; j < std::abs(k); ++j) count(base, n, factor);  // printed |k| times
    if (k > 0) factors += k;
    else divisors -= k;
  }
  if (factors > 0) n.mul += factors - 1;
  n.div += divisors;
}

void count(const ex& e, OpCount& n, bool factor) {
  if (is_a<GiNaC::add>(e)) {
    n.add += static_cast<long>(e.nops()) - 1;
    std::set<std::string> coefficients;
    for (const ex& term : e) {
      count(term, n, factor);
      const std::string key = coefficient_key(term, factor);
      if (!key.empty() && !coefficients.insert(key).second) --n.mul;  // c * (a + b): one product saved
    }
  } else if (is_a<GiNaC::mul>(e) || is_a<GiNaC::power>(e)) {
    count_product(product_form(e, factor), n, factor);
  } else if (!is_a<GiNaC::numeric>(e) && !is_a<GiNaC::symbol>(e)) {
    throw std::logic_error("unexpected expression in generated code");
  }
}

}  // namespace

Product product_form(const ex& e, bool /*factor: grouping only, see coefficient_key*/) {
  Product p;
  auto take = [&](const ex& f) {
    if (is_a<GiNaC::numeric>(f)) {
      p.coefficient *= GiNaC::ex_to<GiNaC::numeric>(f);
    } else if (is_a<GiNaC::power>(f)) {
      if (!is_a<GiNaC::numeric>(f.op(1)) || !GiNaC::ex_to<GiNaC::numeric>(f.op(1)).is_integer())
        throw std::logic_error("non-integer power in generated expression");
      p.factors.emplace_back(f.op(0), GiNaC::ex_to<GiNaC::numeric>(f.op(1)).to_long());
    } else {
      p.factors.emplace_back(f, 1);
    }
  };
  if (is_a<GiNaC::mul>(e)) {
    for (const ex& f : e) take(f);
  } else {
    take(e);
  }
  // Pushing the content back is not optional: GiNaC's content can be a tiny rational times sums
  // of huge integers (1.7e-16 * (1e16 x + ...)), which float cannot even represent.
  if (is_unit(p.coefficient)) return p;
  // Such contents are far from any physical constant (URDF data, whose constants are 15-digit
  // decimals, gives 1.6e-36 * (2.5e35 c2 + ...)): those go into the sum even when that costs a
  // product, or float code could not hold them.
  const double magnitude = GiNaC::abs(p.coefficient).to_double();
  const bool extreme = magnitude < 1e-15 || magnitude > 1e15;
  std::size_t sums = 0, at = p.factors.size();
  for (std::size_t i = 0; i < p.factors.size(); ++i)
    if (is_a<GiNaC::add>(p.factors[i].first) && p.factors[i].second == 1) {
      if (at == p.factors.size()) at = i;
      ++sums;
    }
  if ((sums == 1 && worth_distributing(p.factors[at].first)) || (sums >= 1 && extreme)) {
    ex scaled = 0;  // c times each term; expand() would also multiply out nested products
    for (const ex& term : p.factors[at].first) scaled += p.coefficient * term;
    p.factors[at].first = scaled;
    p.coefficient = 1;
  }
  return p;
}

std::string coefficient_key(const ex& term, bool factor) {
  if (!factor || !is_a<GiNaC::mul>(term)) return {};
  const Product p = product_form(term, factor);
  const GiNaC::numeric a = GiNaC::abs(p.coefficient);
  if (a.is_equal(1) || p.factors.empty()) return {};
  char buf[32];
  return std::string(buf, std::to_chars(buf, buf + sizeof buf, a.to_double()).ptr);
}

OpCount count_ops(const ex& e, bool factor) {
  OpCount n;
  count(e, n, factor);
  return n;
}

}  // namespace dyngen::gen
