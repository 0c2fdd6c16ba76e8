#include "generate.hpp"

#include <fmt/core.h>
#include <openssl/evp.h>

#include <chrono>
#include <random>
#include <algorithm>
#include <filesystem>
#include <fstream>
#include <map>

#include "emit_batch.hpp"
#include "dyngen/articulated_body.hpp"
#include "dyngen/base_parameters.hpp"
#include "dyngen/bias_forces.hpp"
#include "dyngen/composite_rigid_body.hpp"
#include "dyngen/coriolis_matrix.hpp"
#include "dyngen/forward_dynamics.hpp"
#include "dyngen/forward_dynamics_derivatives.hpp"
#include "dyngen/inverse_dynamics_derivatives.hpp"
#include "dyngen/inverse_inertia_matrix.hpp"
#include "dyngen/ldlt.hpp"
#include "dyngen/grouped_parameters.hpp"
#include "dyngen/parameters.hpp"
#include "dyngen/regressor.hpp"
#include "exact_base_parameters.hpp"
#include "renormalize.hpp"
#include "templates.hpp"

namespace dyngen::gen {

namespace {

std::vector<Sym> as_vector(const JointVector<Sym>& v) { return {v.data(), v.data() + v.size()}; }

std::vector<Sym> row_major(const JointMatrix<Sym>& D) {
  std::vector<Sym> out;
  for (int i = 0; i < D.rows(); ++i)
    for (int j = 0; j < D.cols(); ++j) out.push_back(D(i, j));
  return out;
}

std::string title(Formulation f) {
  switch (f) {
    case Formulation::lagrange_euler:
      return "Lagrange-Euler, Uicker/Kahn 4x4 form (paper section II): runtime/include/dyngen/lagrange_euler.hpp";
    case Formulation::recursive_lagrange:
      return "recursive Lagrange-Euler, Hollerbach 4x4 (paper III-1/2): runtime/include/dyngen/recursive_lagrange.hpp";
    case Formulation::recursive_lagrange_3x3:
      return "recursive Lagrange-Euler, Hollerbach 3x3 (paper III-3): "
             "runtime/include/dyngen/recursive_lagrange_3x3.hpp";
    case Formulation::newton_euler:
      return "Newton-Euler in base coordinates (paper section IV): runtime/include/dyngen/newton_euler.hpp";
    case Formulation::improved_newton_euler:
      return "improved Newton-Euler, link frames (paper section V): "
             "runtime/include/dyngen/improved_newton_euler.hpp";
  }
  return {};
}

// The recording policies tried, {keep_ops, angle_sums}: name everything, or keep small products
// unnamed; with or without angle sums, which pay only where a sum is used often.
constexpr std::pair<int, bool> kCandidates[] = {{0, false}, {2, false}, {0, true}, {2, true}};

bool better(const OpCount& a, const OpCount& b) {
  return a.arithmetic() != b.arithmetic() ? a.arithmetic() < b.arithmetic() : a.mul < b.mul;
}

std::string formulation_list(const std::vector<Formulation>& fs) {
  if (fs.size() == kFormulations.size()) return "each formulation of the seed paper";
  std::string s;
  for (std::size_t i = 0; i < fs.size(); ++i) s += fmt::format("{}{}", i ? ", " : "", name(fs[i]));
  return s;
}

std::string macro_name(const RobotDescription& robot) {
  std::string macro = robot.name;
  for (char& ch : macro) ch = static_cast<char>(std::toupper(static_cast<unsigned char>(ch)));
  return macro;
}

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

std::string simplify_summary(const SimplifyOptions& o) {
  std::string s;
  auto add = [&](bool on, const char* name) { s += fmt::format("{}{}{}", s.empty() ? "" : ", ", on ? "" : "no ", name); };
  add(o.fold, "fold");
  add(o.trig, "trig");
  add(o.cse, "cse");
  add(o.factor, "factor");
  add(o.group, "group");
  return s;
}

}  // namespace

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
  renumber(p);
}

namespace {
// With runtime parameters every function takes pi[] first and has the suffix _p.
void take_parameters(std::vector<FunctionSpec>& specs, const SymbolTable& symbols) {
  if (symbols.pi.empty()) return;
  for (FunctionSpec& s : specs) {
    s.name += "_p";
    s.inputs.insert(s.inputs.begin(), {"pi", static_cast<int>(symbols.pi.size())});
    s.description += "; parameters pi[] at run time";
  }
}
}  // namespace

std::vector<FunctionSpec> record_formulation(const RobotDescription& robot, const SymbolTable& symbols, Formulation f,
                                             const SimplifyOptions& options) {
  const int n = robot.dof();
  const std::string prefix = robot.name;
  const Argument q{"q", n}, qd{"qd", n}, qdd{"qdd", n};
  std::vector<FunctionSpec> specs;
  specs.push_back({fmt::format("{}_{}_tau", prefix, name(f)),
                   fmt::format("tau = inverse dynamics by {} (friction and rotor inertia included)", name(f)),
                   {q, qd, qdd},
                   {{"tau", n}},
                   record(robot, symbols, options, [f](const auto& m, const auto& q_, const auto& qd_, const auto& qdd_) {
                     return as_vector(inverse_dynamics(f, m, q_, qd_, qdd_));
                   })});
  // A batch twin only for the improved N-E, the fastest: batches of every formulation's tau add
  // 37% to the compile time of an arm's code (the PUMA-600's: 24.3 s -> 33.2 s of CPU at -O3,
  // Lagrange-Euler alone +5.5 s), which the test build, compiling every arm, cannot afford.
  specs.back().batch = f == Formulation::improved_newton_euler;
  if (f == Formulation::lagrange_euler) {
    // The paper's section II-4 terms, by-products of Lagrange-Euler; the dynamics family
    // (record_extra) computes the same at Newton-Euler cost.
    specs.push_back({prefix + "_lagrange_euler_inertia_matrix", "D(q), the inertia matrix of section II-4, row-major",
                     {q}, {{"D", n * n}},
                     record(robot, symbols, options, [](const auto& m, const auto& q_, const auto&, const auto&) {
                       return row_major(inertia_matrix(m, q_));
                     })});
    specs.push_back({prefix + "_lagrange_euler_coriolis_centrifugal",
                     "h(q, qd), the Coriolis and centrifugal vector of section II-4",
                     {q, qd}, {{"h", n}},
                     record(robot, symbols, options, [](const auto& m, const auto& q_, const auto& qd_, const auto&) {
                       return as_vector(coriolis_centrifugal(m, q_, qd_));
                     })});
    specs.push_back({prefix + "_lagrange_euler_coriolis_matrix",
                     "C(q, qd), row-major, from the Christoffel symbols of D: C qd = h, dD/dt - 2C skew-symmetric",
                     {q, qd}, {{"C", n * n}},
                     record(robot, symbols, options, [](const auto& m, const auto& q_, const auto& qd_, const auto&) {
                       return row_major(coriolis_matrix(m, q_, qd_));
                     })});
    specs.push_back({prefix + "_lagrange_euler_gravity", "G(q), the gravity loading vector of section II-4",
                     {q}, {{"g", n}},
                     record(robot, symbols, options, [](const auto& m, const auto& q_, const auto&, const auto&) {
                       return as_vector(gravity_loading(m, q_));
                     })});
  }
  take_parameters(specs, symbols);
  return specs;
}

namespace {
// The exact base parameters of an arm, computed once per arm and run (generate() records the
// regressor under every naming policy; the values do not depend on the policy).
const ExactBaseParameters& exact_base_for(const RobotDescription& robot, const Program& Y, const SymbolTable& symbols) {
  static std::map<std::string, ExactBaseParameters> cache;  // by what Y depends on: kinematics, gravity
  std::string key = fmt::format("{} {:a} {:a} {:a}", static_cast<int>(robot.convention), robot.gravity[0],
                                robot.gravity[1], robot.gravity[2]);
  for (double x : robot.base_rotation) key += fmt::format(" {:a}", x);
  for (const LinkDescription& l : robot.links) {
    key += fmt::format("; {} {:a} {:a} {:a} {:a}", static_cast<int>(l.joint), l.alpha_deg, l.a, l.d, l.theta_deg);
    for (double x : l.R_C) key += fmt::format(" {:a}", x);
    for (double x : l.p_C) key += fmt::format(" {:a}", x);
  }
  auto it = cache.find(key);
  if (it == cache.end()) {
    // Only for exact kinematics: with a rotation that is orthogonal only to 1e-17 (a URDF's rpy,
    // a 30 deg twist) exact arithmetic sees dependencies the arm has as broken, and its rationals
    // grow long; such an arm keeps the numeric K (an empty result here).
    const Model<Sym> exact_model = build_model<Sym>(robot);
    bool exact = true;
    for (int i = 1; i <= exact_model.n; ++i) exact = exact && detail::exactly_orthogonal(exact_model.link(i).R_C);
    const int n = robot.dof();
    it = cache.emplace(key, exact ? exact_base_parameters(Y, symbols, n, kParametersPerLink * n) : ExactBaseParameters{}).first;
  }
  return it->second;
}
}  // namespace

std::vector<FunctionSpec> record_extra(const RobotDescription& robot, const SymbolTable& symbols, Extra e,
                                       const SimplifyOptions& options, int algorithm) {
  const int n = robot.dof();
  const Argument q{"q", n}, qd{"qd", n}, qdd{"qdd", n};
  std::vector<FunctionSpec> specs;
  auto tau_symbols = [&symbols, n] {
    JointVector<Sym> tau(n);
    for (int i = 0; i < n; ++i) tau[i] = Sym(symbols.tau[static_cast<std::size_t>(i)]);
    return tau;
  };
  const std::string& name = robot.name;
  // D^-1 divides by D's pivots: an arm whose D(q) is singular everywhere has none (units()).
  const bool invertible = singular_inertia(robot).empty();
  if (e == Extra::inertia) {
    specs.push_back({name + "_inertia_matrix",
                     "D(q), row-major, rotor inertias on the diagonal: the composite-rigid-body algorithm "
                     "(Walker & Orin 1982, method 3) in link frames",
                     {q}, {{"D", n * n}},
                     record(robot, symbols, options, [](const auto& m, const auto& q_, const auto&, const auto&) {
                       return row_major(composite_rigid_body_inertia(m, q_));
                     })});
    if (invertible)
      specs.push_back({name + "_inverse_inertia_matrix",
                       "D(q)^-1, row-major: the composite-rigid-body D, D = L diag(d) L^T, L^-T diag(1/d) L^-1",
                       {q}, {{"Dinv", n * n}},
                       record(robot, symbols, options, [](const auto& m, const auto& q_, const auto&, const auto&) {
                         return row_major(inverse_inertia_matrix(m, q_));
                       })});
  } else if (e == Extra::bias) {
    specs.push_back({name + "_coriolis_centrifugal",
                     "h(q, qd): Coriolis and centrifugal torques of the rigid bodies (no gravity, no friction), "
                     "by the improved Newton-Euler at qdd = 0",
                     {q, qd}, {{"h", n}},
                     record(robot, symbols, options, [](const auto& m, const auto& q_, const auto& qd_, const auto&) {
                       return as_vector(coriolis_centrifugal_newton_euler(m, q_, qd_));
                     })});
    specs.push_back({name + "_gravity", "g(q): the torques that hold the arm at rest, by the improved Newton-Euler",
                     {q}, {{"g", n}},
                     record(robot, symbols, options, [](const auto& m, const auto& q_, const auto&, const auto&) {
                       return as_vector(gravity_newton_euler(m, q_));
                     })});
    specs.push_back({name + "_coriolis_matrix",
                     "C(q, qd), row-major, the Christoffel form (C qd = h, C + C^T = dD/dt): half the Jacobian of h "
                     "in qd, by the improved Newton-Euler on dual numbers",
                     {q, qd}, {{"C", n * n}},
                     record(robot, symbols, options, [](const auto& m, const auto& q_, const auto& qd_, const auto&) {
                       return row_major(coriolis_matrix_newton_euler(m, q_, qd_));
                     })});
  } else if (e == Extra::forward_dynamics) {
    specs.push_back({name + "_forward_dynamics",
                     "qdd = D(q)^-1 (tau - tau(q, qd, 0)); returns 0, or the 1-based index of the first pivot of D "
                     "that is not positive and finite (D singular)",
                     {q, qd, {"tau", n}},
                     {{"qdd", n}},
                     record(robot, symbols, options, [&](const auto& m, const auto& q_, const auto& qd_, const auto&) {
                       std::vector<Sym> out;
                       if (algorithm == 0) {
                         const ForwardDynamics<Sym> fd = forward_dynamics_composite(m, q_, qd_, tau_symbols());
                         out = as_vector(fd.qdd);
                         for (int i = 0; i < n; ++i) out.push_back(fd.pivots[i]);
                         for (int i = 0; i < n; ++i) out.push_back(fd.scales[i]);
                       } else {
                         // Its pivots factorize D tip first: checked in that order, each compared
                         // with its D_jj (which the check then costs), and reported by joint.
                         const ArticulatedBodyResult<Sym> fd = articulated_body(m, q_, qd_, tau_symbols());
                         const JointMatrix<Sym> D = composite_rigid_body_inertia(m, q_);
                         out = as_vector(fd.qdd);
                         for (int i = n - 1; i >= 0; --i) out.push_back(fd.pivots[i]);
                         for (int i = n - 1; i >= 0; --i) out.push_back(D(i, i));
                       }
                       return out;
                     })});
    specs.back().description += "; by the " + kForwardDynamicsAlgorithms[static_cast<std::size_t>(algorithm)];
    specs.back().pivots = n;
    specs.back().pivots_tip_first = algorithm == 1;
    specs.back().batch = true;
  } else if (e == Extra::derivatives) {
    specs.push_back({name + "_inverse_dynamics_derivatives",
                     "d tau / dq and d tau / dqd, row-major, (i, j) = d tau_i / d x_j, friction included (viscous on "
                     "the diagonal, Coulomb 0 away from qd = 0): the improved Newton-Euler on dual numbers",
                     {q, qd, qdd}, {{"dtau_dq", n * n}, {"dtau_dqd", n * n}},
                     record(robot, symbols, options, [](const auto& m, const auto& q_, const auto& qd_, const auto& qdd_) {
                       const InverseDynamicsDerivatives<Sym> d = inverse_dynamics_derivatives(m, q_, qd_, qdd_);
                       std::vector<Sym> out = row_major(d.dtau_dq);
                       for (const Sym& x : row_major(d.dtau_dqd)) out.push_back(x);
                       return out;
                     })});
    specs.back().batch = true;
    if (invertible) {
      specs.push_back({name + "_forward_dynamics_derivatives",
                       "d qdd / dq, d qdd / dqd, d qdd / dtau = D^-1, row-major, at qdd = FD(q, qd, tau); returns 0, "
                       "or the 1-based index of the first pivot of D that is not positive and finite",
                       {q, qd, {"tau", n}}, {{"dqdd_dq", n * n}, {"dqdd_dqd", n * n}, {"dqdd_dtau", n * n}},
                       record(robot, symbols, options, [&](const auto& m, const auto& q_, const auto& qd_, const auto&) {
                         const ForwardDynamicsDerivatives<Sym> d = forward_dynamics_derivatives(m, q_, qd_, tau_symbols());
                         std::vector<Sym> out = row_major(d.dqdd_dq);
                         for (const Sym& x : row_major(d.dqdd_dqd)) out.push_back(x);
                         for (const Sym& x : row_major(d.dqdd_dtau)) out.push_back(x);
                         for (int i = 0; i < n; ++i) out.push_back(d.pivots[i]);
                         for (int i = 0; i < n; ++i) out.push_back(d.scales[i]);
                         return out;
                       })});
      specs.back().pivots = n;
    }
  }
  if (e != Extra::regressor) {
    take_parameters(specs, symbols);
    return specs;
  }
  // The regressor of the file's kinematics: its parameters do not enter.
  const int p = kParametersPerLink * n;
  SimplifyOptions o = options;
  o.group = false;
  Program Y = record(robot, symbols, o, [](const auto& m, const auto& q_, const auto& qd_, const auto& qdd_) {
    const RegressorMatrix<Sym> R = regressor(m, q_, qd_, qdd_);
    std::vector<Sym> out;
    for (int i = 0; i < R.rows(); ++i)
      for (int k = 0; k < R.cols(); ++k) out.push_back(R(i, k));
    return out;
  });
  const BaseParameters base = find_base_parameters(build_model<double>(robot));
  const int r = base.rank();
  // K exactly where the arm's numbers are exact and the exact base set is the numeric one (every
  // DH file); else (a URDF's rounded rotations) the numeric K, rounded to short decimals.
  const ExactBaseParameters& exact = exact_base_for(robot, Y, symbols);
  const bool exact_k = exact.independent == base.independent;
  Program Y_base = Y;
  Y_base.outputs.clear();
  for (int i = 0; i < n; ++i)
    for (int b : base.independent) Y_base.outputs.push_back(Y.outputs[static_cast<std::size_t>(i * p + b)]);
  Program map{{}, {}, {}, options.factor}, own{{}, {}, {}, options.factor};
  for (int b = 0; b < r; ++b) {
    GiNaC::ex sum = 0;
    for (int k = 0; k < p; ++k)
      sum += (exact_k ? GiNaC::ex(exact.K[static_cast<std::size_t>(b)][static_cast<std::size_t>(k)])
                      : GiNaC::ex(exact_decimal(base.K(b, k)))) * symbols.pi[static_cast<std::size_t>(k)];
    map.outputs.push_back(sum);
  }
  const ParameterVector<double> pi = parameter_vector(build_model<double>(robot));
  for (int k = 0; k < p; ++k) own.outputs.push_back(exact_decimal(pi[k]));
  specs.push_back({robot.name + "_regressor",
                   fmt::format("Y(q, qd, qdd), {} x {} row-major: tau = Y pi, pi as {}_parameters orders it", n, p,
                               robot.name),
                   {q, qd, qdd}, {{"Y", n * p}}, std::move(Y)});
  specs.push_back({robot.name + "_base_regressor",
                   fmt::format("Y_B(q, qd, qdd), {} x {} row-major: tau = Y_B pi_B, the columns of Y kept as base", n, r),
                   {q, qd, qdd}, {{"YB", n * r}}, std::move(Y_base)});
  specs.push_back({robot.name + "_base_parameters",
                   fmt::format("pi_B = K pi: the {} base parameters, the combinations of pi that the torques depend on",
                               r),
                   {{"pi", p}}, {{"piB", r}}, std::move(map)});
  specs.push_back({robot.name + "_parameters",
                   "pi of the robot file: per link m, m r-bar (3), I about the link origin (Ixx Ixy Ixz Iyy Iyz Izz), "
                   "fv, fc+, fc-, Ia",
                   {}, {{"pi", p}}, std::move(own)});
  return specs;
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

std::string_view name(Extra e) {
  switch (e) {
    case Extra::regressor: return "regressor";
    case Extra::inertia: return "inertia";
    case Extra::bias: return "bias";
    case Extra::forward_dynamics: return "forward_dynamics";
    case Extra::derivatives: return "derivatives";
  }
  return {};
}

namespace {

// One output file: a formulation, or an extra.
struct Unit {
  std::string stem;  // "lagrange_euler", "regressor"
  std::string title;
  std::function<std::vector<FunctionSpec>(const SymbolTable&, const SimplifyOptions&, int algorithm)> record;
  bool tries_angle_sums = true;
  bool regressor = false;  // switches Coulomb friction by motion signs, and has no runtime parameters
  bool extra = false;      // needs the symbols made after the formulations' (tau, pi, motion signs)
  std::vector<std::string> algorithms = {""};  // record's alternatives, each tried; the cheaper kept
  int only_algorithm = -1;                      // >= 0: the one alternative tried (--forward-dynamics)
};

std::string suffix(Parameters p) { return p == Parameters::runtime ? "_p" : ""; }

std::vector<Unit> units(const RobotDescription& robot, const GenerateOptions& options) {
  std::vector<Unit> out;
  for (Formulation f : options.formulations)
    out.push_back({std::string(name(f)), title(f), [&robot, f](const SymbolTable& t, const SimplifyOptions& o, int) {
                     return record_formulation(robot, t, f, o);
                   }});
  for (Extra e : options.extras) {
    if (e == Extra::regressor && options.parameters == Parameters::runtime) {  // it has no parameters
      if (options.extras_requested)
        throw ModelError("--extra regressor: the regressor has no parameters; generate it with --parameters baked");
      continue;
    }
    if (e == Extra::forward_dynamics || e == Extra::inertia || e == Extra::derivatives) {
      if (const std::string why = singular_inertia(robot); !why.empty()) {
        // Asked for by name, what cannot be made is an error: D^-1 (inertia) and the forward-dynamics
        // derivatives (derivatives) too, not only the forward dynamics.
        const char* what = e == Extra::forward_dynamics ? "no forward dynamics"
                           : e == Extra::inertia        ? "no D^-1 (--extra inertia)"
                                                        : "no forward-dynamics derivatives (--extra derivatives)";
        if (options.extras_requested)
          throw ModelError(fmt::format("{}: {}: {}", robot.source.empty() ? robot.name : robot.source, what, why));
        if (e == Extra::forward_dynamics) continue;  // generate() says so; the others keep what needs no D^-1
      }
    }
    std::string t;
    switch (e) {
      case Extra::regressor: t = "regressor Y and base parameters: runtime/include/dyngen/regressor.hpp, base_parameters.hpp"; break;
      case Extra::inertia:
        t = "D(q) and D(q)^-1: runtime/include/dyngen/composite_rigid_body.hpp, inverse_inertia_matrix.hpp";
        break;
      case Extra::bias:
        t = "h(q, qd), g(q), C(q, qd): runtime/include/dyngen/bias_forces.hpp, inverse_dynamics_derivatives.hpp";
        break;
      case Extra::forward_dynamics: t = "forward dynamics: runtime/include/dyngen/forward_dynamics.hpp"; break;
      case Extra::derivatives:
        t = "derivatives of the inverse and forward dynamics: runtime/include/dyngen/inverse_dynamics_derivatives.hpp, "
            "forward_dynamics_derivatives.hpp";
        break;
    }
    out.push_back({std::string(name(e)), t, [&robot, e](const SymbolTable& s, const SimplifyOptions& o, int algorithm) {
                     return record_extra(robot, s, e, o, algorithm);
                   }, true, e == Extra::regressor, true});
    if (e == Extra::forward_dynamics) {
      out.back().algorithms = kForwardDynamicsAlgorithms;
      out.back().only_algorithm = options.forward_dynamics_algorithm;
    }
  }
  return out;
}

}  // namespace

std::string singular_inertia(const RobotDescription& robot) {
  const Model<double> arm = build_model<double>(robot);
  const int n = arm.n;
  std::mt19937 rng(1);
  for (int sample = 0; sample < 3; ++sample) {
    JointVector<double> q(n);  // detail::uniform: the same states with every standard library
    for (int i = 0; i < n; ++i) q[i] = arm.link(i + 1).revolute() ? detail::uniform(rng, -3.0, 3.0) : 0.5;
    // Pivot j of D = L diag(d) L^T in joint order, as the generated solve has it, is what joint j adds.
    const JointMatrix<double> D = composite_rigid_body_inertia(arm, q);
    if (const int j = first_bad_pivot(ldlt(D), D.diagonal()))
      return fmt::format("D(q) is singular at joint {}: the links from joint {} on have no inertia about it, "
                         "and it has no armature", j, j);
  }
  return {};
}

// A URDF arm's joints by name, in the order of q, and the links its frames are those of; nothing
// for a robot file (whose generated/ must not change).
static std::string c_string(const std::string& s) {
  std::string out = "\"";
  for (char ch : s) {
    if (ch == '"' || ch == '\\') out += '\\';
    if (static_cast<unsigned char>(ch) < 0x20 || ch == 0x7f || ch == '?') {  // '?': no trigraphs
      out += fmt::format("\\{:03o}", static_cast<unsigned char>(ch));
      continue;
    }
    out += ch;
  }
  return out + "\"";
}

static std::string urdf_names(const RobotDescription& robot) {
  if (robot.urdf_base.empty()) return "";
  const std::string macro = macro_name(robot);
  std::string names;
  for (const LinkDescription& L : robot.links) names += (names.empty() ? "" : ", ") + c_string(L.joint_name);
  return fmt::format("/* URDF: q[i] and tau[i] are the position and effort of joint i of this list, gravity is in the\n"
                     " * base link's frame, and the chain ends at the tip link (dyngen check prints its frames). */\n"
                     "#define {0}_JOINT_NAMES {{{1}}}\n#define {0}_BASE_LINK {2}\n#define {0}_TIP_LINK {3}\n",
                     macro, names, c_string(robot.urdf_base), c_string(robot.urdf_tip));
}

GenerateResult generate(const RobotDescription& robot, const GenerateOptions& options, const Progress& progress) {
  GenerateResult result;
  const auto divides = [](Extra e) { return e == Extra::inertia || e == Extra::forward_dynamics || e == Extra::derivatives; };
  if (std::any_of(options.extras.begin(), options.extras.end(), divides))
    if (const std::string why = singular_inertia(robot); !why.empty() && !options.extras_requested)
      result.warnings.push_back("no D^-1, forward dynamics or its derivatives generated: " + why);
  SymbolTable symbols = symbols_for(robot);
  const std::string header = robot.name + "_dynamics" + suffix(options.parameters) + ".h";
  auto fill = [&](const std::string& file) {
    return std::make_tuple(fmt::arg("file", file), fmt::arg("version", DYNGEN_VERSION),
                           fmt::arg("source", options.source_name), fmt::arg("sha256", options.source_sha256),
                           fmt::arg("regenerate", options.regenerate));
  };
  std::vector<ScalarType> types;
  if (options.emit_double) types.push_back(ScalarType::double_);
  if (options.emit_float) types.push_back(ScalarType::float_);
  const int p = kParametersPerLink * robot.dof();
  std::string declarations;
  if (options.parameters == Parameters::runtime || !options.extras.empty())
    declarations += fmt::format("#define {}_PARAMETERS {} /* entries of pi[] */\n", macro_name(robot), p);
  // The symbols an extra needs are made after the formulations' runs: GiNaC orders terms by
  // creation serial, and the formulations' code stays as it was before the extras existed.
  bool extra_symbols = false;
  for (const Unit& unit : units(robot, options)) {
    if ((unit.extra || options.parameters == Parameters::runtime) && !extra_symbols) {
      symbols.add_tau();
      symbols.add_parameters(p);
      symbols.add_motion_signs();
      extra_symbols = true;
    }
    SymbolTable table = symbols;  // the regressor switches Coulomb friction by motion signs, the rest not
    if (!unit.regressor) table.moving_up.clear(), table.moving_down.clear();
    if (options.parameters == Parameters::baked || unit.regressor) {
      if (!unit.regressor) table.pi.clear();
    } else {
      for (std::size_t i = 0; i < robot.links.size(); ++i)
        for (std::size_t k = 0; k < 2; ++k)
          table.coulomb[i][k] = table.pi[i * kParametersPerLink + 11 + k];
    }
    auto t0 = std::chrono::steady_clock::now();
    double t_expand = 0, t_simplify = 0;
    // Record under each naming policy and keep, per function, the program with the fewest operations.
    std::vector<FunctionSpec> specs;
    // best[k][a]: function k's fewest operations by algorithm a, for the op tables.
    std::vector<std::vector<OpCount>> best;
    for (std::size_t algorithm = 0; algorithm < unit.algorithms.size(); ++algorithm)
      for (const auto& [keep, angle_sums] : kCandidates) {
        if (unit.only_algorithm >= 0 && static_cast<int>(algorithm) != unit.only_algorithm) continue;
        if (angle_sums && (table.angle_sums.empty() || !options.simplify.trig)) continue;
        SimplifyOptions o = options.simplify;
        o.keep_ops = keep;
        o.angle_sums = angle_sums;
        t0 = std::chrono::steady_clock::now();
        std::vector<FunctionSpec> candidate = unit.record(table, o, static_cast<int>(algorithm));
        t_expand += seconds_since(t0);
        t0 = std::chrono::steady_clock::now();
        for (FunctionSpec& s : candidate) simplify(s.program, table, o);
        t_simplify += seconds_since(t0);
        if (best.empty()) best.assign(candidate.size(), std::vector<OpCount>(unit.algorithms.size()));
        for (std::size_t k = 0; k < candidate.size(); ++k) {
          const OpCount c = function_ops(candidate[k], table);
          if (best[k][algorithm].arithmetic() == 0 || better(c, best[k][algorithm])) best[k][algorithm] = c;
        }
        if (specs.empty()) {
          specs = std::move(candidate);
          continue;
        }
        for (std::size_t k = 0; k < specs.size(); ++k)
          if (better(function_ops(candidate[k], table), function_ops(specs[k], table))) specs[k] = std::move(candidate[k]);
      }
    t0 = std::chrono::steady_clock::now();
    std::string functions;
    bool kernel = false;  // the file holds the builtin sincos kernel only if one of its functions calls it
    for (const FunctionSpec& s : specs)
      if (s.outputs[0].name == "piB")
        declarations += fmt::format("#define {}_BASE_PARAMETERS {} /* entries of piB[] */\n", macro_name(robot),
                                    s.outputs[0].size);
    for (std::size_t k = 0; k < specs.size(); ++k) {
      const FunctionSpec& s = specs[k];
      result.functions.push_back({s.name, function_ops(s, table), {}});
      if (unit.algorithms.size() > 1)
        for (std::size_t a = 0; a < unit.algorithms.size(); ++a)
          if (best[k][a].arithmetic() > 0)  // tried
            result.functions.back().algorithms.emplace_back(unit.algorithms[a], best[k][a]);
      declarations += fmt::format("/* {} */\n", s.description);
      // The torque functions also come with precomputed sines and cosines (_sc).
      std::vector<Trig> trigs{Trig::computed};
      if (s.outputs[0].name == "tau") trigs.push_back(Trig::given);
      for (Trig trig : trigs)
        for (ScalarType t : types) {
          const TrigMethod method = options.trig_method.value_or(default_trig_method(t));
          try {
            functions += emit_function(s, table, t, trig, method) + "\n";
          } catch (const UnprintableConstant& e) {
            if (t == ScalarType::double_) throw;  // a double that overflows: no code can be right
            result.errors.push_back(fmt::format("{} (its float twin is left out; the double code is written)", e.what()));
            continue;
          }
          kernel = kernel || uses_kernel(s, table, trig, method);
          declarations += emit_declaration(s, t, trig) + "\n";
        }
      if (s.batch)  // emit_batch.hpp: count states per call, vectorized across them
        for (ScalarType t : types) {
          const TrigMethod method = options.trig_method.value_or(default_trig_method(t));
          try {
            functions += emit_batch_function(s, table, t, method) + "\n";
          } catch (const UnprintableConstant& e) {
            if (t == ScalarType::double_) throw;
            continue;  // the single function's error has said it
          }
          kernel = kernel || uses_kernel(s, table, Trig::computed, method);
          declarations += emit_batch_declaration(s, t) + "\n";
        }
    }
    const std::string file = fmt::format("{}_{}{}.cpp", robot.name, unit.stem, suffix(options.parameters));
    const auto [a_file, a_version, a_source, a_sha, a_regen] = fill(file);
    result.files.push_back({file, fmt::format(fmt::runtime(templates::source), a_file, a_version, a_source, a_sha,
                                              a_regen, fmt::arg("formulation", unit.title),
                                              fmt::arg("simplify", simplify_summary(options.simplify)),
                                              fmt::arg("ginac", fmt::format("{}.{}.{}", GINACLIB_MAJOR_VERSION,
                                                                            GINACLIB_MINOR_VERSION,
                                                                            GINACLIB_MICRO_VERSION)),
                                              fmt::arg("ops", function_ops(specs[0], table).str()),
                                              fmt::arg("header", header),
                                              fmt::arg("kernel", kernel ? kernel_text() + "\n" : ""),
                                              fmt::arg("functions", functions))});
    const double t_emit = seconds_since(t0);
    result.seconds_expand += t_expand;
    result.seconds_simplify += t_simplify;
    result.seconds_emit += t_emit;
    if (progress)
      progress(fmt::format("{:<24} expand {:6.3f} s   simplify {:6.3f} s   emit {:6.3f} s", unit.stem, t_expand,
                           t_simplify, t_emit));
  }
  const std::string macro = macro_name(robot);
  const auto [a_file, a_version, a_source, a_sha, a_regen] = fill(header);
  std::string what = formulation_list(options.formulations);
  if (options.parameters == Parameters::runtime)
    what += fmt::format(",\n * with the dynamic parameters an argument pi[{}_PARAMETERS] (suffix _p): per link, link 1\n"
                        " * first, m, m*rbar (3), inertia about the link origin (Ixx Ixy Ixz Iyy Iyz Izz), viscous,\n"
                        " * Coulomb for qd > 0, for qd < 0, rotor inertia (runtime/include/dyngen/parameters.hpp);\n"
                        " * {}_parameters() of the baked regressor file gives the robot file's pi", macro, robot.name);
  result.files.insert(result.files.begin(),
                      {header, fmt::format(fmt::runtime(templates::header), a_file, a_version, a_source, a_sha, a_regen,
                                           fmt::arg("dof", robot.dof()), fmt::arg("robot", robot.name),
                                           fmt::arg("urdf", urdf_names(robot)),
                                           fmt::arg("guard", macro + "_DYNAMICS" + (options.parameters == Parameters::runtime ? "_P" : "") + "_H"),
                                           fmt::arg("macro", macro),
                                           fmt::arg("formulations", what),
                                           fmt::arg("scalars", types.size() == 2 ? "Every function has a float twin with the suffix _f."
                                                               : types[0] == ScalarType::float_ ? "Every function is in float (suffix _f)."
                                                                                                : "Every function is in double."),
                                           fmt::arg("declarations", declarations))});
  return result;
}

std::string sha256_hex(const std::string& bytes) {
  unsigned char digest[EVP_MAX_MD_SIZE];
  unsigned int length = 0;
  EVP_Digest(bytes.data(), bytes.size(), digest, &length, EVP_sha256(), nullptr);
  std::string hex;
  for (unsigned int i = 0; i < length; ++i) hex += fmt::format("{:02x}", digest[i]);
  return hex;
}

void write_files(const std::string& dir, const std::vector<GeneratedFile>& files,
                 const std::vector<std::string>& owned) {
  namespace fs = std::filesystem;
  fs::path out = fs::path(dir).lexically_normal();
  if (out.filename().empty()) out = out.parent_path();  // "a/b/" is the directory a/b
  const fs::path parent = out.has_parent_path() ? out.parent_path() : fs::path(".");
  if (!fs::is_directory(parent))
    throw OutputError(fmt::format("{}: the output directory's parent {} does not exist", dir, parent.string()));
  std::error_code ec;
  const bool created = fs::create_directory(out, ec);
  if (!fs::is_directory(out)) throw OutputError(fmt::format("{}: cannot create the output directory", dir));
  // Three steps, each undone on failure: write temporaries; move the old files aside; move the
  // new ones in. Only then are the old files, and outputs of an earlier run that this one no
  // longer makes, removed.
  std::vector<fs::path> temporaries, set_aside, moved_in;
  auto undo = [&] {
    for (const fs::path& f : moved_in) fs::remove(f, ec);
    for (const fs::path& old : set_aside) {
      std::string name = old.filename().string();  // ".x.cpp.old" -> "x.cpp"
      fs::rename(old, out / name.substr(1, name.size() - 5), ec);
    }
    for (const fs::path& t : temporaries) fs::remove(t, ec);
    if (created) fs::remove(out, ec);  // only if empty
  };
  try {
    for (const GeneratedFile& f : files) {
      const fs::path tmp = out / ("." + f.filename + ".tmp");
      std::ofstream s(tmp, std::ios::binary);
      if (s) temporaries.push_back(tmp);
      s << f.text;
      s.close();
      if (!s) throw OutputError(fmt::format("{}: cannot write (is the directory writable?)", tmp.string()));
    }
    for (const GeneratedFile& f : files) {
      if (!fs::exists(out / f.filename)) continue;
      const fs::path old = out / ("." + f.filename + ".old");
      fs::rename(out / f.filename, old, ec);
      if (ec) throw OutputError(fmt::format("{}: cannot replace: {}", (out / f.filename).string(), ec.message()));
      set_aside.push_back(old);
    }
    for (std::size_t i = 0; i < files.size(); ++i) {
      fs::rename(temporaries[i], out / files[i].filename, ec);
      if (ec) throw OutputError(fmt::format("{}: cannot write: {}", (out / files[i].filename).string(), ec.message()));
      moved_in.push_back(out / files[i].filename);
    }
  } catch (...) {
    undo();
    throw;
  }
  for (const fs::path& old : set_aside) fs::remove(old, ec);
  for (const std::string& name : owned) {
    const bool written = std::any_of(files.begin(), files.end(), [&](const GeneratedFile& f) { return f.filename == name; });
    if (!written) fs::remove(out / name, ec);
  }
}

std::vector<std::string> output_names(const RobotDescription& robot, Parameters parameters) {
  GenerateOptions all;
  all.parameters = parameters;
  return output_names(robot, all);
}

std::vector<std::string> output_names(const RobotDescription& robot, const GenerateOptions& options) {
  std::vector<std::string> names{robot.name + "_dynamics" + suffix(options.parameters) + ".h"};
  for (const Unit& u : units(robot, options))
    names.push_back(fmt::format("{}_{}{}.cpp", robot.name, u.stem, suffix(options.parameters)));
  return names;
}

}  // namespace dyngen::gen
