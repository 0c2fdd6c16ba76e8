#include "exact_base_parameters.hpp"

#include <map>
#include <random>
#include <stdexcept>

#include "dyngen/parameters.hpp"

namespace dyngen::gen {

using GiNaC::ex;
using GiNaC::numeric;

namespace {

using Values = std::map<ex, numeric, GiNaC::ex_is_less>;

// e at `values`, exactly. A walk over e, not e.subs(values): subs looks every subexpression up
// in the map of all the temps' values, which made this most of the regressor's generation time.
numeric value_of(const ex& e, const Values& values) {
  if (GiNaC::is_a<numeric>(e)) return GiNaC::ex_to<numeric>(e);
  if (GiNaC::is_a<GiNaC::symbol>(e)) {
    const auto it = values.find(e);
    if (it == values.end()) throw std::logic_error("regressor: no value for " + GiNaC::ex_to<GiNaC::symbol>(e).get_name());
    return it->second;
  }
  if (GiNaC::is_a<GiNaC::add>(e)) {
    numeric sum = 0;
    for (const ex& term : e) sum += value_of(term, values);
    return sum;
  }
  if (GiNaC::is_a<GiNaC::mul>(e)) {
    numeric product = 1;
    for (const ex& factor : e) product *= value_of(factor, values);
    return product;
  }
  if (GiNaC::is_a<GiNaC::power>(e) && GiNaC::is_a<numeric>(e.op(1)) && GiNaC::ex_to<numeric>(e.op(1)).is_integer())
    return GiNaC::pow(value_of(e.op(0), values), GiNaC::ex_to<numeric>(e.op(1)));
  throw std::logic_error("regressor entry not a rational function of the state");
}

// Y(q, qd, qdd) of the generator's regressor program at `values` (s, c, q, qd, qdd, up, down).
std::vector<numeric> evaluate(const Program& Y, Values values) {
  for (const Temp& t : Y.temps) values[t.name] = value_of(t.definition, values);
  std::vector<numeric> out;
  for (const ex& o : Y.outputs) out.push_back(value_of(o, values));
  return out;
}

}  // namespace

ExactBaseParameters exact_base_parameters(const Program& Y, const SymbolTable& symbols, int n, int p, unsigned seed) {
  // Rows: 2p/n states, every third with some joints at rest (Coulomb friction 0 there).
  std::mt19937 rng(seed);
  auto small = [&](int range, int denominator) {
    return numeric(static_cast<int>(rng() % static_cast<unsigned>(2 * range + 1)) - range, denominator);
  };
  std::vector<std::vector<numeric>> rows;
  const int states = (2 * p + n - 1) / n;
  for (int s = 0; s < states; ++s) {
    Values v;
    for (int j = 0; j < n; ++j) {
      const auto k = static_cast<std::size_t>(j);
      const numeric u = small(20, 7), qd = s % 3 == 2 && rng() % 2 ? numeric(0) : small(9, 4), qdd = small(9, 4);
      v[symbols.s[k]] = numeric(2) * u / (numeric(1) + u * u);
      v[symbols.c[k]] = (numeric(1) - u * u) / (numeric(1) + u * u);
      v[symbols.q[k]] = u;  // a prismatic joint's extension
      v[symbols.qd[k]] = qd;
      v[symbols.qdd[k]] = qdd;
      v[symbols.moving_up[k]] = qd.is_positive() ? 1 : 0;
      v[symbols.moving_down[k]] = qd.is_negative() ? 1 : 0;
    }
    // With --no-fold the robot's constants are symbols k1, k2, ...: their values, as folding
    // would have put them in.
    for (const auto& [k, value] : Y.parameters) v[k] = exact_decimal(value);
    for (const auto& a : symbols.angle_sums) {  // the generator may name s_ij, c_ij
      const numeric si = v[symbols.s[static_cast<std::size_t>(a.i)]], ci = v[symbols.c[static_cast<std::size_t>(a.i)]];
      const numeric sj = v[symbols.s[static_cast<std::size_t>(a.j)]], cj = v[symbols.c[static_cast<std::size_t>(a.j)]];
      v[a.s] = si * cj + ci * sj;
      v[a.c] = ci * cj - si * sj;
    }
    const std::vector<numeric> y = evaluate(Y, v);
    for (int i = 0; i < n; ++i) rows.emplace_back(y.begin() + i * p, y.begin() + (i + 1) * p);
  }
  // Columns in find_base_parameters' priority order; Gauss-Jordan keeps a column iff it is not
  // in the span of those before it, and leaves each other column's coefficients in the pivot rows.
  std::vector<int> order;
  for (int j = 0; j < n; ++j)
    for (int c : kBaseParameterPriority) order.push_back(kParametersPerLink * j + c);
  std::vector<int> pivot_row(static_cast<std::size_t>(p), -1);
  std::size_t next = 0;
  for (int k : order) {
    std::size_t r = next;
    while (r < rows.size() && rows[r][static_cast<std::size_t>(k)].is_zero()) ++r;
    if (r == rows.size()) continue;
    std::swap(rows[r], rows[next]);
    const numeric inv = rows[next][static_cast<std::size_t>(k)].inverse();
    for (numeric& x : rows[next]) x *= inv;
    for (std::size_t i = 0; i < rows.size(); ++i) {
      if (i == next || rows[i][static_cast<std::size_t>(k)].is_zero()) continue;
      const numeric f = rows[i][static_cast<std::size_t>(k)];
      for (std::size_t c = 0; c < static_cast<std::size_t>(p); ++c) rows[i][c] -= f * rows[next][c];
    }
    pivot_row[static_cast<std::size_t>(k)] = static_cast<int>(next++);
  }
  ExactBaseParameters b;
  for (int k = 0; k < p; ++k)
    if (pivot_row[static_cast<std::size_t>(k)] >= 0) b.independent.push_back(k);
  for (int k : b.independent) {
    std::vector<numeric> row(static_cast<std::size_t>(p), numeric(0));
    for (int d = 0; d < p; ++d)
      row[static_cast<std::size_t>(d)] = rows[static_cast<std::size_t>(pivot_row[static_cast<std::size_t>(k)])][static_cast<std::size_t>(d)];
    b.K.push_back(row);
  }
  return b;
}

}  // namespace dyngen::gen
