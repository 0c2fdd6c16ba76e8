#include "normal_form.hpp"

#include <algorithm>
#include <map>
#include <sstream>
#include <stdexcept>

namespace dyngen::gen {

using GiNaC::ex;
using GiNaC::is_a;
using GiNaC::numeric;

namespace {

bool is_unit(const numeric& c) { return c.is_equal(1) || c.is_equal(-1); }

// The coefficient a term of a sum carries (1 for an atom).
numeric coefficient(const Node& n) {
  return n.kind == Node::Kind::number || n.kind == Node::Kind::product ? n.value : numeric(1);
}

// n times r, for a term of a sum (an atom becomes a product with coefficient r).
void scale(Node& n, const numeric& r) {
  switch (n.kind) {
    case Node::Kind::number:
    case Node::Kind::product: n.value *= r; break;
    case Node::Kind::atom: {
      Node p;
      p.kind = Node::Kind::product;
      p.value = r;
      p.factors.emplace_back(std::move(n), 1);
      n = std::move(p);
      break;
    }
    case Node::Kind::sum:
      for (Node& t : n.terms) scale(t, r);
      break;
  }
}

// How many more multiplications the terms of `sum` print with after scaling by c: a term with a
// coefficient other than +-1 keeps one (or loses it, if c makes it +-1), an atom or a product
// with a unit coefficient gains one; numbers are free.
long cost_of_scaling(const Node& sum, const numeric& c) {
  long delta = 0;
  for (const Node& t : sum.terms) {
    if (t.kind == Node::Kind::number) continue;
    const numeric k = coefficient(t);
    if (is_unit(k)) ++delta;
    else if (is_unit(k * c)) --delta;
  }
  return delta;
}

Node sum_of(const ex& e);

// A sum used as a factor: scaled so that as many of its terms as possible have a coefficient
// of +-1 (GiNaC's integer-primitive sum multiplied every coefficient of the recorded one by the
// same number, so the most frequent magnitude is most likely the recorded 1; between equally
// frequent ones the largest); but never leaving a coefficient 1e12 times the largest unit,
// then it is scaled by its largest coefficient (1e40 x + 3 y + 3 z: a round-off residue).
// Returns the factor taken out (positive: signs are the printer's, which orients sums by text).
numeric normalize_factor(Node& sum) {
  struct Less {
    bool operator()(const numeric& a, const numeric& b) const { return a.compare(b) < 0; }
  };
  std::map<numeric, int, Less> frequency;
  numeric largest(0);
  for (const Node& t : sum.terms) {
    if (t.kind == Node::Kind::number) continue;
    const numeric a = GiNaC::abs(coefficient(t));
    ++frequency[a];
    if (a > largest) largest = a;
  }
  if (frequency.empty()) return 1;
  numeric unit(0);
  int most = 0;
  for (const auto& [a, count] : frequency)
    if (count >= most) unit = a, most = count;  // increasing order: the largest of the most frequent
  if (largest > unit * numeric(1000000000000LL)) unit = largest;
  if (unit.is_equal(1)) return 1;
  const numeric r = unit.inverse();
  for (Node& t : sum.terms) scale(t, r);
  return unit;
}

Node product_of(const ex& e) {
  Node p;
  p.kind = Node::Kind::product;
  p.value = 1;
  auto take = [&](const ex& f) {
    if (is_a<numeric>(f)) {
      p.value *= GiNaC::ex_to<numeric>(f);
      return;
    }
    ex base = f;
    long k = 1;
    if (is_a<GiNaC::power>(f)) {
      if (!is_a<numeric>(f.op(1)) || !GiNaC::ex_to<numeric>(f.op(1)).is_integer())
        throw std::logic_error("non-integer power in generated expression");
      base = f.op(0);
      k = GiNaC::ex_to<numeric>(f.op(1)).to_long();
    }
    if (is_a<GiNaC::add>(base)) {  // sum_of gives a sum: an add has two or more terms
      Node s = sum_of(base);
      p.value *= GiNaC::pow(normalize_factor(s), numeric(k));
      p.factors.emplace_back(std::move(s), k);
      return;
    }
    if (!is_a<GiNaC::symbol>(base)) throw std::logic_error("unexpected factor in generated expression");
    Node a;
    a.kind = Node::Kind::atom;
    a.atom = base;
    p.factors.emplace_back(std::move(a), k);
  };
  if (is_a<GiNaC::mul>(e)) {
    for (const ex& f : e) take(f);
  } else {
    take(e);
  }
  if (is_unit(p.value)) return p;
  // The coefficient goes into the sum factor that takes it at least cost, if that is cheaper
  // than multiplying by it (between sums of equal cost: the one whose text sorts first). At equal
  // cost it stays out: pushed in, it would only undo the scaling above, and a sum around this
  // product could then not take the content out again (1e-10 * ((1e10 t79 + ...) c1 + ...)).
  std::size_t best = p.factors.size();
  long best_cost = 0;
  std::string best_text;
  for (std::size_t i = 0; i < p.factors.size(); ++i) {
    const auto& [f, k] = p.factors[i];
    if (f.kind != Node::Kind::sum || k != 1) continue;
    const long cost = cost_of_scaling(f, p.value);
    if (cost >= 1) continue;
    if (best == p.factors.size() || cost < best_cost || (cost == best_cost && node_text(f) < best_text)) {
      best = i;
      best_cost = cost;
      best_text = node_text(f);
    }
  }
  if (best != p.factors.size()) {
    scale(p.factors[best].first, p.value);
    p.value = 1;
  }
  return p;
}

// A sum's terms in normal form; a term that became a sum (c * (a + b) with c pushed in) is
// spliced in.
Node sum_of(const ex& e) {
  Node s;
  s.kind = Node::Kind::sum;
  for (const ex& term : e) {
    Node t = normal_form(term);
    if (t.kind == Node::Kind::sum) {
      for (Node& u : t.terms) s.terms.push_back(std::move(u));
    } else {
      s.terms.push_back(std::move(t));
    }
  }
  return s;
}

}  // namespace

Node normal_form(const ex& e) {
  if (is_a<numeric>(e)) {
    Node n;
    n.value = GiNaC::ex_to<numeric>(e);
    return n;
  }
  if (is_a<GiNaC::symbol>(e)) {
    Node n;
    n.kind = Node::Kind::atom;
    n.atom = e;
    return n;
  }
  if (is_a<GiNaC::add>(e)) return sum_of(e);
  if (is_a<GiNaC::mul>(e) || is_a<GiNaC::power>(e)) {
    Node p = product_of(e);
    // c * (a + b) with c taken in: the sum itself.
    if (p.value.is_equal(1) && p.factors.size() == 1 && p.factors[0].second == 1 &&
        p.factors[0].first.kind == Node::Kind::sum)
      return std::move(p.factors[0].first);
    return p;
  }
  throw std::logic_error("unexpected expression in generated code");
}

namespace {

// The text of sign * n with sums oriented (of a sum and its negation, the smaller text), so that
// it does not depend on whether GiNaC holds A * c or (-A) * (-c); `flipped` says the oriented
// text is of -(sign * n).
std::string oriented_text(const Node& n, int sign, bool& flipped) {
  flipped = false;
  switch (n.kind) {
    case Node::Kind::number: {
      std::ostringstream s;
      s << n.value * sign;
      return s.str();
    }
    case Node::Kind::atom: {  // not "-" + name: GCC 12 warns falsely (-Wrestrict) on that
      std::string s = GiNaC::ex_to<GiNaC::symbol>(n.atom).get_name();
      return sign < 0 ? s.insert(0, 1, '-') : s;
    }
    case Node::Kind::sum: {
      auto join = [&](int term_sign) {
        std::vector<std::string> texts;
        bool unused = false;
        for (const Node& t : n.terms) texts.push_back(oriented_text(t, term_sign, unused));
        std::sort(texts.begin(), texts.end());
        std::string s = "(";
        for (const std::string& t : texts) s += t + "+";
        return s + ")";
      };
      const std::string plus = join(sign), minus = join(-sign);
      flipped = minus < plus;
      return flipped ? minus : plus;
    }
    case Node::Kind::product: {
      bool negative = (n.value * sign).is_negative();
      std::vector<std::string> texts;
      for (const auto& [f, k] : n.factors) {
        bool flip = false;
        texts.push_back(oriented_text(f, 1, flip) + "^" + std::to_string(k));
        if (flip && k % 2 != 0) negative = !negative;
      }
      std::sort(texts.begin(), texts.end());
      std::ostringstream s;
      s << (negative ? "-" : "") << GiNaC::abs(n.value);
      for (const std::string& t : texts) s << "*" << t;
      return s.str();
    }
  }
  return {};
}

}  // namespace

std::string node_text(const Node& n) {
  bool flipped = false;
  return oriented_text(n, 1, flipped);
}

}  // namespace dyngen::gen
