#include "record.hpp"

#include <fmt/core.h>

#include "dyngen/grouped_parameters.hpp"
#include "dyngen/parameters.hpp"
#include "renormalize.hpp"
#include "schedule.hpp"

namespace dyngen::gen {

Program record(const RobotDescription& robot, const SymbolTable& symbols, const SimplifyOptions& options,
               const SymbolicBody& body) {
  Tape tape(symbols, options);
  std::vector<Sym> outputs;
  {
    const Recording recording(tape);
    Model<Sym> model = build_model<Sym>(robot);
    if (!symbols.pi.empty()) {
      ParameterVector<Sym> pi(static_cast<int>(symbols.pi.size()));
      for (std::size_t k = 0; k < symbols.pi.size(); ++k) pi[static_cast<int>(k)] = Sym(symbols.pi[k]);
      model = with_parameters(model, pi);
    }
    if (options.group) model = group_inertial_parameters(model);
    const int n = robot.dof();
    JointVector<Sym> q(n), qd(n), qdd(n);
    for (int i = 0; i < n; ++i) {
      const auto k = static_cast<std::size_t>(i);
      q[i] = Sym(symbols.q[k]);
      qd[i] = Sym(symbols.qd[k]);
      qdd[i] = Sym(symbols.qdd[k]);
    }
    outputs = body(model, q, qd, qdd);
  }
  Program p{{}, {}, tape.parameters(), options.factor};
  if (options.trig && options.angle_sums)  // defined up front; dead-code elimination drops the unused
    for (const SymbolTable::AngleSum& a : symbols.angle_sums) {
      const auto i = static_cast<std::size_t>(a.i), j = static_cast<std::size_t>(a.j);
      p.temps.push_back({a.s, symbols.s[i] * symbols.c[j] + symbols.c[i] * symbols.s[j],
                         fmt::format("angle sums of parallel axes {} and {}", a.i + 1, a.j + 1), true});
      p.temps.push_back({a.c, symbols.c[i] * symbols.c[j] - symbols.s[i] * symbols.s[j], {}, true});
    }
  p.temps.insert(p.temps.end(), tape.temps().begin(), tape.temps().end());
  for (const Sym& o : outputs) p.outputs.push_back(o.expr());
  return p;
}

void simplify(Program& p, const SymbolTable& symbols, const SimplifyOptions& options) {
  auto inline_all = [&] {
    // Inlining can cancel a temp's last use (t - t), so inline until nothing changes.
    for (std::size_t before = p.temps.size() + 1; p.temps.size() < before;) {
      before = p.temps.size();
      inline_single_use(p);  // drops dead temps first
    }
  };
  inline_all();
  if (options.trig && cancel_rotations(p, symbols)) inline_all();
  if (renormalize(p, symbols, options)) inline_all();  // what inlining brought together
  if (options.factor) factor_common_symbols(p);  // last: the passes above expand
  if (options.cse) share_products(p);     // after it: products it left shared
  eliminate_dead_code(p);  // taking a symbol out can cancel terms, and a temp's last use
  schedule_if_dividing(p);
  renumber(p);
}

SymbolTable symbols_for(const RobotDescription& robot) {
  SymbolTable symbols(robot.dof());
  for (std::size_t i = 0; i < robot.links.size(); ++i)
    for (std::size_t k = 0; k < 2; ++k) symbols.coulomb[i][k] = exact_decimal(robot.links[i].coulomb[k]);
  const Model<double> model = build_model<double>(robot);
  for (int i = 1; i < robot.dof(); ++i) {
    const Link<double>& L = model.link(i);
    // Joint i+1 turns about the same axis direction as joint i: C_i maps z onto z.
    const bool parallel = L.R_C(0, 2) == 0 && L.R_C(1, 2) == 0 && L.R_C(2, 2) == 1;
    if (L.revolute() && model.link(i + 1).revolute() && parallel) symbols.add_angle_sum(i - 1, i);
  }
  return symbols;
}

}  // namespace dyngen::gen
