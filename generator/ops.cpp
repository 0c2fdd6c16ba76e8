#include "ops.hpp"

#include <fmt/core.h>

namespace dyngen::gen {

using GiNaC::ex;
using GiNaC::is_a;

std::string OpCount::str() const { return fmt::format("{} mul, {} add, {} div, {} sin, {} cos", mul, add, div, sin, cos); }

namespace {

bool is_unit(const GiNaC::numeric& c) { return c.is_equal(1) || c.is_equal(-1); }

void count(const ex& e, OpCount& n);

// x^k as a factor: k copies of x (a negative k divides).
void count_power_factor(const ex& e, OpCount& n, long& factors, long& divisors) {
  const ex base = e.op(0), exponent = e.op(1);
  if (!is_a<GiNaC::numeric>(exponent) || !GiNaC::ex_to<GiNaC::numeric>(exponent).is_integer())
    throw std::logic_error("non-integer power in generated expression");
  const long k = GiNaC::ex_to<GiNaC::numeric>(exponent).to_long();
  count(base, n);
  if (k > 0) factors += k;
  else divisors += -k;
}

void count(const ex& e, OpCount& n) {
  if (is_a<GiNaC::add>(e)) {
    n.add += static_cast<long>(e.nops()) - 1;
    for (const ex& term : e) count(term, n);
  } else if (is_a<GiNaC::mul>(e)) {
    long factors = 0, divisors = 0;
    for (const ex& f : e) {
      if (is_a<GiNaC::numeric>(f)) {
        if (!is_unit(GiNaC::ex_to<GiNaC::numeric>(f))) ++factors;
      } else if (is_a<GiNaC::power>(f)) {
        count_power_factor(f, n, factors, divisors);
      } else {
        ++factors;
        count(f, n);
      }
    }
    if (factors > 0) n.mul += factors - 1;
    n.div += divisors;
  } else if (is_a<GiNaC::power>(e)) {
    long factors = 0, divisors = 0;
    count_power_factor(e, n, factors, divisors);
    if (factors > 0) n.mul += factors - 1;
    n.div += divisors;
  } else if (!is_a<GiNaC::numeric>(e) && !is_a<GiNaC::symbol>(e)) {
    throw std::logic_error("unexpected expression in generated code");
  }
}

}  // namespace

OpCount count_ops(const ex& e) {
  OpCount n;
  count(e, n);
  return n;
}

}  // namespace dyngen::gen
