// dyngen-bench: run time of the PUMA-600's inverse dynamics, generated (double, precomputed
// sin/cos, float), interpreted (the formulation templates on double) and by Orocos KDL, with the
// dynamics family and the paper's Lagrange-Euler terms (family.cpp), the regressor and the
// trigonometry alone for reference. Every call gets the
// next of 1024 seeded random states; the result is a Markdown summary (and --out DIR: bench.md,
// bench.json, bench.svg). Run with --help for the options.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <map>
#include <numbers>
#include <random>
#include <string>
#include <vector>

#include "bench.hpp"
#include "dyngen/formulations.hpp"
#include "dyngen/regressor.hpp"
#include "dyngen/robot_file.hpp"
#include "ops.hpp"
#include "puma600_dynamics.h"
#include "puma600_dynamics_p.h"
#include "summary.hpp"

namespace {

using namespace dyngen_bench;
using dyngen::Formulation;

States make_states(unsigned seed) {
  std::mt19937 rng(seed);
  auto uniform = [&](double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng); };
  States st;
  for (std::size_t k = 0; k < kStates; ++k) {
    D6 q, qd, qdd, s, c;
    for (int i = 0; i < kDof; ++i) {
      q[i] = uniform(-std::numbers::pi, std::numbers::pi);
      qd[i] = uniform(-2.0, 2.0);
      qdd[i] = uniform(-5.0, 5.0);
      s[i] = std::sin(q[i]);
      c[i] = std::cos(q[i]);
    }
    st.q.push_back(q), st.qd.push_back(qd), st.qdd.push_back(qdd), st.s.push_back(s), st.c.push_back(c);
    auto to_float = [](const D6& v) {
      F6 f;
      for (int i = 0; i < kDof; ++i) f[i] = static_cast<float>(v[i]);
      return f;
    };
    st.qf.push_back(to_float(q)), st.qdf.push_back(to_float(qd)), st.qddf.push_back(to_float(qdd));
    F6 sf, cf;
    for (int i = 0; i < kDof; ++i) sf[i] = std::sin(st.qf.back()[i]), cf[i] = std::cos(st.qf.back()[i]);
    st.sf.push_back(sf), st.cf.push_back(cf);
    auto to_vec = [](const D6& v) { return Vec(Eigen::Map<const Eigen::Matrix<double, kDof, 1>>(v.data())); };
    st.vq.push_back(to_vec(q)), st.vqd.push_back(to_vec(qd)), st.vqdd.push_back(to_vec(qdd));
    auto to_jnt = [](const D6& v) {
      KDL::JntArray a(kDof);
      for (int i = 0; i < kDof; ++i) a(static_cast<unsigned>(i)) = v[i];
      return a;
    };
    st.kq.push_back(to_jnt(q)), st.kqd.push_back(to_jnt(qd)), st.kqdd.push_back(to_jnt(qdd));
  }
  return st;
}

using TauFn = void (*)(const double*, const double*, const double*, double*);
using TauScFn = void (*)(const double*, const double*, const double*, const double*, double*);
using TauFFn = void (*)(const float*, const float*, const float*, float*);

template <TauFn Fn> void bm_tau(benchmark::State& st, const Bench& b) {
  D6 tau{};
  const States& s = b.states;
  timed(st, [&](std::size_t k) {
    Fn(s.q[k].data(), s.qd[k].data(), s.qdd[k].data(), tau.data());
    benchmark::DoNotOptimize(tau);
  });
}

template <TauScFn Fn> void bm_tau_sc(benchmark::State& st, const Bench& b) {
  D6 tau{};
  const States& s = b.states;
  timed(st, [&](std::size_t k) {
    Fn(s.s[k].data(), s.c[k].data(), s.qd[k].data(), s.qdd[k].data(), tau.data());
    benchmark::DoNotOptimize(tau);
  });
}

template <TauFFn Fn> void bm_tau_f(benchmark::State& st, const Bench& b) {
  F6 tau{};
  const States& s = b.states;
  timed(st, [&](std::size_t k) {
    Fn(s.qf[k].data(), s.qdf[k].data(), s.qddf[k].data(), tau.data());
    benchmark::DoNotOptimize(tau);
  });
}

template <Formulation F> void bm_interpreted(benchmark::State& st, const Bench& b) {
  const States& s = b.states;
  timed(st, [&](std::size_t k) {
    Vec tau = dyngen::inverse_dynamics(F, b.model, s.vq[k], s.vqd[k], s.vqdd[k]);
    benchmark::DoNotOptimize(tau);
  });
}

void bm_kdl(benchmark::State& st, const Bench& b) {
  const States& s = b.states;
  Kdl& kdl = *b.kdl;
  timed(st, [&](std::size_t k) {
    int rc = kdl.solver.CartToJnt(s.kq[k], s.kqd[k], s.kqdd[k], kdl.f_ext, kdl.tau);
    benchmark::DoNotOptimize(rc);
    benchmark::DoNotOptimize(kdl.tau.data.data());
  });
}

// Issue #6: forward dynamics with the parameters an argument (qdd from q, qd and tau; the states'
// qdd serve as tau), the regressor, and the improved N-E with the parameters an argument. The
// dynamics family (D, D^-1, h, C, g, forward dynamics, derivatives) is in family.cpp.
void bm_forward_dynamics_p(benchmark::State& st, const Bench& b) {
  D6 qdd{};
  timed(st, [&](std::size_t k) {
    puma600_forward_dynamics_p(b.pi.data(), b.states.q[k].data(), b.states.qd[k].data(), b.states.qdd[k].data(), qdd.data());
    benchmark::DoNotOptimize(qdd);
  });
}

void bm_improved_newton_euler_p(benchmark::State& st, const Bench& b) {
  D6 tau{};
  const States& s = b.states;
  timed(st, [&](std::size_t k) {
    puma600_improved_newton_euler_tau_p(b.pi.data(), s.q[k].data(), s.qd[k].data(), s.qdd[k].data(), tau.data());
    benchmark::DoNotOptimize(tau);
  });
}

template <TauFn Fn, std::size_t N> void bm_regressor(benchmark::State& st, const Bench& b) {
  std::array<double, N> Y{};
  const States& s = b.states;
  timed(st, [&](std::size_t k) {
    Fn(s.q[k].data(), s.qd[k].data(), s.qdd[k].data(), Y.data());
    benchmark::DoNotOptimize(Y);
  });
}

void bm_interpreted_regressor(benchmark::State& st, const Bench& b) {
  const States& s = b.states;
  timed(st, [&](std::size_t k) {
    dyngen::RegressorMatrix<double> Y = dyngen::regressor(b.model, s.vq[k], s.vqd[k], s.vqdd[k]);
    benchmark::DoNotOptimize(Y.data());
  });
}

void bm_trig(benchmark::State& st, const Bench& b) {
  D6 s{}, c{};
  timed(st, [&](std::size_t k) {
    const D6& q = b.states.q[k];
    for (int i = 0; i < kDof; ++i) {
      const double x = q[i];  // one load for both, as in the generated code: GCC fuses them into sincos
      s[i] = std::sin(x);
      c[i] = std::cos(x);
    }
    benchmark::DoNotOptimize(s);
    benchmark::DoNotOptimize(c);
  });
}

struct Row {
  Formulation f;
  TauFn tau;
  TauScFn tau_sc;
  TauFFn tau_f;
  BenchFn bm_tau, bm_sc, bm_f, bm_interpreted;
};
#define DYNGEN_ROW(F)                                                                                                \
  Row {                                                                                                              \
    Formulation::F, puma600_##F##_tau, puma600_##F##_tau_sc, puma600_##F##_tau_f, bm_tau<puma600_##F##_tau>,        \
        bm_tau_sc<puma600_##F##_tau_sc>, bm_tau_f<puma600_##F##_tau_f>, bm_interpreted<Formulation::F>               \
  }
const std::array<Row, 5> kRows = {DYNGEN_ROW(lagrange_euler), DYNGEN_ROW(recursive_lagrange),
                                  DYNGEN_ROW(recursive_lagrange_3x3), DYNGEN_ROW(newton_euler),
                                  DYNGEN_ROW(improved_newton_euler)};
#undef DYNGEN_ROW

/// Before timing anything: every contender gives the same torques at every state.
bool agree(const Bench& b) {
  const States& s = b.states;
  int bad = 0;
  auto expect = [&](const char* what, Formulation f, std::size_t k, const D6& ref, const D6& got, double rel) {
    const double err = torque_error(ref, got);
    if (!(err <= rel) && bad++ < 5)
      std::fprintf(stderr, "dyngen-bench: %s %s differs at state %zu by %g (relative)\n", what,
                   std::string(dyngen::name(f)).c_str(), k, err);
  };
  for (std::size_t k = 0; k < kStates; ++k) {
    const Vec ref_v = dyngen::improved_newton_euler(b.model, s.vq[k], s.vqd[k], s.vqdd[k]);
    D6 ref, got;
    for (int i = 0; i < kDof; ++i) ref[i] = ref_v[i];
    for (const Row& r : kRows) {
      const Vec v = dyngen::inverse_dynamics(r.f, b.model, s.vq[k], s.vqd[k], s.vqdd[k]);
      for (int i = 0; i < kDof; ++i) got[i] = v[i];
      expect("interpreted", r.f, k, ref, got, 1e-9);
      r.tau(s.q[k].data(), s.qd[k].data(), s.qdd[k].data(), got.data());
      expect("generated", r.f, k, ref, got, 1e-9);
      r.tau_sc(s.s[k].data(), s.c[k].data(), s.qd[k].data(), s.qdd[k].data(), got.data());
      expect("generated sc", r.f, k, ref, got, 1e-9);
      F6 tf;
      r.tau_f(s.qf[k].data(), s.qdf[k].data(), s.qddf[k].data(), tf.data());
      for (int i = 0; i < kDof; ++i) got[i] = tf[i];
      expect("float", r.f, k, ref, got, 1e-3);
    }
    std::array<double, kDof * kDof> D;
    D6 h, g;
    puma600_inertia_matrix(s.q[k].data(), D.data());
    puma600_coriolis_centrifugal(s.q[k].data(), s.qd[k].data(), h.data());
    puma600_gravity(s.q[k].data(), g.data());
    for (int i = 0; i < kDof; ++i) {
      got[i] = h[i] + g[i] + b.model.links[static_cast<std::size_t>(i)].friction(s.qd[k][i]);
      for (int j = 0; j < kDof; ++j) got[i] += D[static_cast<std::size_t>(i * kDof + j)] * s.qdd[k][j];
    }
    expect("D qdd + h + g + friction (dynamics family) vs", Formulation::improved_newton_euler, k, ref, got, 1e-9);
    puma600_lagrange_euler_inertia_matrix(s.q[k].data(), D.data());
    puma600_lagrange_euler_coriolis_centrifugal(s.q[k].data(), s.qd[k].data(), h.data());
    puma600_lagrange_euler_gravity(s.q[k].data(), g.data());
    for (int i = 0; i < kDof; ++i) {
      got[i] = h[i] + g[i] + b.model.links[static_cast<std::size_t>(i)].friction(s.qd[k][i]);
      for (int j = 0; j < kDof; ++j) got[i] += D[static_cast<std::size_t>(i * kDof + j)] * s.qdd[k][j];
    }
    expect("D qdd + h + G + b qd (Lagrange-Euler terms) of", Formulation::lagrange_euler, k, ref, got, 1e-9);
    if (b.kdl->solver.CartToJnt(s.kq[k], s.kqd[k], s.kqdd[k], b.kdl->f_ext, b.kdl->tau) < 0) ++bad;
    for (int i = 0; i < kDof; ++i) got[i] = b.kdl->tau(static_cast<unsigned>(i));
    expect("KDL vs", Formulation::improved_newton_euler, k, ref, got, 1e-9);
    puma600_improved_newton_euler_tau_p(b.pi.data(), s.q[k].data(), s.qd[k].data(), s.qdd[k].data(), got.data());
    expect("runtime-parameter", Formulation::improved_newton_euler, k, ref, got, 1e-9);
    std::array<double, kDof * PUMA600_PARAMETERS> Y;
    puma600_regressor(s.q[k].data(), s.qd[k].data(), s.qdd[k].data(), Y.data());
    for (int i = 0; i < kDof; ++i) {
      got[i] = 0;
      for (int j = 0; j < PUMA600_PARAMETERS; ++j) got[i] += Y[static_cast<std::size_t>(i * PUMA600_PARAMETERS + j)] * b.pi[static_cast<std::size_t>(j)];
    }
    expect("Y pi of the regressor vs", Formulation::improved_newton_euler, k, ref, got, 1e-9);
    D6 qdd_back;  // forward dynamics undoes the inverse
    if (puma600_forward_dynamics(s.q[k].data(), s.qd[k].data(), ref.data(), qdd_back.data()) != 0) ++bad;
    for (int i = 0; i < kDof; ++i) ref[i] = s.qdd[k][i];
    expect("forward dynamics of", Formulation::improved_newton_euler, k, ref, qdd_back, 1e-8);
    if (puma600_forward_dynamics_p(b.pi.data(), s.q[k].data(), s.qd[k].data(), ref_v.data(), qdd_back.data()) != 0) ++bad;
    expect("runtime-parameter forward dynamics of", Formulation::improved_newton_euler, k, ref, qdd_back, 1e-8);
  }
  return bad + family_disagreements(b) + family_native_disagreements(b) + trig_disagreements(b) + batch_disagreements(b) +
             anchor_disagreements(b) ==
         0;
}

/// Collects every run for the summary; shows the aggregates (or the single run) on the console.
class Collector : public benchmark::ConsoleReporter {
 public:
  Collector() : ConsoleReporter(OO_Tabular) {}
  std::map<std::string, std::vector<double>> ns;
  std::map<std::string, double> median_aggregate, allocs;

  void ReportRuns(const std::vector<Run>& runs) override {
    std::vector<Run> shown;
    for (const Run& run : runs) {
      const std::string& name = run.run_name.function_name;
      double t = run.GetAdjustedCPUTime() * 1e9 / benchmark::GetTimeUnitMultiplier(run.time_unit);
      // A batch row (batch.cpp) times one call over several states: its rows show ns per state.
      if (auto it = run.counters.find("states/call"); it != run.counters.end() && it->second.value > 0)
        t /= it->second.value;
      if (run.error_occurred) {
        shown.push_back(run);
      } else if (run.run_type == Run::RT_Iteration) {
        ns[name].push_back(t);
        if (auto it = run.counters.find("allocs/call"); it != run.counters.end())
          allocs[name] = std::max(allocs[name], it->second.value);
        if (run.repetitions <= 1) shown.push_back(run);
      } else {
        if (run.aggregate_name == "median") median_aggregate[name] = t;
        shown.push_back(run);
      }
    }
    if (!shown.empty()) ConsoleReporter::ReportRuns(shown);
  }
};

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

void usage() {
  std::printf(
      "usage: dyngen-bench [--robot FILE] [--out DIR] [--ops FILE.json] [--seed N] [--benchmark_...]\n"
      "  --robot FILE   the PUMA-600 robot file (default %s)\n"
      "  --out DIR      also write DIR/bench.md, DIR/bench.json, DIR/bench.svg\n"
      "  --ops FILE     op counts of the interpreted rows (`dyngen ops --json`), optional\n"
      "  --seed N       seed of the %zu random states (default 600)\n"
      "Defaults passed to Google Benchmark: --benchmark_repetitions=9 --benchmark_min_time=0.05\n"
      "--benchmark_enable_random_interleaving=true (repetitions of all benchmarks shuffled, so that a\n"
      "burst of load on a shared machine spreads over all of them and the ratios stay put; override\n"
      "them, or add any other --benchmark_ flag):\n\n",
      DYNGEN_DEFAULT_ROBOT, kStates);
  benchmark::PrintDefaultHelp();
}

}  // namespace

int main(int argc, char** argv) {
  std::string robot_path = DYNGEN_DEFAULT_ROBOT, out_dir, ops_file;
  unsigned seed = 600;
  std::vector<std::string> bench_args = {"--benchmark_repetitions=9", "--benchmark_min_time=0.05",
                                         "--benchmark_enable_random_interleaving=true"};
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto value = [&](const std::string& opt, std::string& into) {
      if (a == opt && i + 1 < argc) return into = argv[++i], true;
      if (a.rfind(opt + "=", 0) == 0) return into = a.substr(opt.size() + 1), true;
      return false;
    };
    std::string seed_text;
    if (a == "--help" || a == "-h") return usage(), 0;
    if (value("--robot", robot_path) || value("--out", out_dir) || value("--ops", ops_file)) continue;
    if (value("--seed", seed_text)) {
      seed = static_cast<unsigned>(std::stoul(seed_text));
      continue;
    }
    if (a.rfind("--benchmark_", 0) == 0) {  // a later flag replaces a default or earlier one
      const std::string key = a.substr(0, a.find('='));
      std::erase_if(bench_args, [&](const std::string& b) { return b.substr(0, b.find('=')) == key; });
      bench_args.push_back(a);
      continue;
    }
    std::fprintf(stderr, "dyngen-bench: unknown argument '%s' (try --help)\n", a.c_str());
    return 2;
  }

  Report report;
  Bench bench;
  try {
    const dyngen::LoadResult loaded = dyngen::load_robot_file(robot_path);
    if (loaded.robot.name != "puma600" || loaded.robot.dof() != kDof) {
      std::fprintf(stderr, "dyngen-bench: %s is \"%s\"; the generated code linked in is the puma600's\n",
                   robot_path.c_str(), loaded.robot.name.c_str());
      return 2;
    }
    report.robot = loaded.robot.name;
    report.robot_file = robot_path;
    bench.model = dyngen::build_model<double>(loaded.robot);
    bench.states = make_states(seed);
    puma600_parameters(bench.pi.data());
    static Kdl kdl(loaded.robot);
    bench.kdl = &kdl;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "dyngen-bench: %s\n", e.what());
    return 2;
  }
  if (!agree(bench)) {
    std::fprintf(stderr, "dyngen-bench: the contenders disagree; not timing wrong code\n");
    return 1;
  }
  std::printf("dyngen-bench: %s; generated, interpreted and KDL torques (and the dynamics family) agree at all %zu states; "
              "allocation counting %s\n",
              robot_path.c_str(), kStates, allocation_counting_works() ? "on" : "UNAVAILABLE");

  // Registration order is the order of the table and the chart.
  const Add add = [&](const std::string& name, Kind kind, std::string formulation, std::string function, BenchFn fn) {
    Result r;
    r.name = name, r.kind = kind, r.formulation = std::move(formulation), r.function = std::move(function);
    report.results.push_back(r);
    benchmark::RegisterBenchmark(name.c_str(), [fn, &bench](benchmark::State& st) { fn(st, bench); })
        ->Unit(benchmark::kNanosecond);
  };
  const std::string p = "puma600_";
  for (const Row& r : kRows) {
    const std::string f(dyngen::name(r.f));
    add("generated/" + f, Kind::generated, f, p + f + "_tau", r.bm_tau);
  }
  add_family_generated(add);
  add("generated/improved_newton_euler_p", Kind::generated, "", p + "improved_newton_euler_tau_p", bm_improved_newton_euler_p);
  add("generated/forward_dynamics_p", Kind::generated, "", p + "forward_dynamics_p", bm_forward_dynamics_p);
  add("generated/regressor", Kind::generated, "", p + "regressor", bm_regressor<puma600_regressor, kDof * PUMA600_PARAMETERS>);
  add("generated/base_regressor", Kind::generated, "", p + "base_regressor",
      bm_regressor<puma600_base_regressor, kDof * PUMA600_BASE_PARAMETERS>);
  for (const Row& r : kRows) {
    const std::string f(dyngen::name(r.f));
    add("generated_sc/" + f, Kind::generated_sc, f, p + f + "_tau_sc", r.bm_sc);
  }
  for (const Row& r : kRows) {
    const std::string f(dyngen::name(r.f));
    add("float/" + f, Kind::generated_float, f, p + f + "_tau_f", r.bm_f);
  }
  add_trig(add);
  add_batch(add);
  add_family_native(add);
  for (const Row& r : kRows) {
    const std::string f(dyngen::name(r.f));
    add("interpreted/" + f, Kind::interpreted, f, "", r.bm_interpreted);
  }
  add_family_interpreted(add);
  add("interpreted/regressor", Kind::interpreted, "", "", bm_interpreted_regressor);
  add("kdl/ChainIdSolver_RNE", Kind::kdl, "", "", bm_kdl);
  add_family_kdl(add);
  add_anchor(add);
  add("trig/6_sin_6_cos", Kind::trig, "", "", bm_trig);
  add_trig_kernel(add);

  std::vector<char*> bargv = {argv[0]};
  for (std::string& a : bench_args) bargv.push_back(a.data());
  int bargc = static_cast<int>(bargv.size());
  benchmark::Initialize(&bargc, bargv.data());
  if (benchmark::ReportUnrecognizedArguments(bargc, bargv.data())) return 2;
  Collector collector;
  benchmark::RunSpecifiedBenchmarks(&collector);
  benchmark::Shutdown();

  // The summary.
  report.states = static_cast<int>(kStates);
  report.seed = seed;
  report.benchmark_args = bench_args;
  report.machine = this_machine();
  report.machine.flags = "-O2 (generated code: C++17 -O2 -fno-exceptions -fno-rtti; native_* rows -O3 -march=native)";  // runtime/bench/CMakeLists.txt
  report.machine.libraries = "Google Benchmark " DYNGEN_BENCHMARK_VERSION ", Orocos KDL " DYNGEN_KDL_VERSION ", Eigen " +
                             std::to_string(EIGEN_WORLD_VERSION) + "." + std::to_string(EIGEN_MAJOR_VERSION) + "." +
                             std::to_string(EIGEN_MINOR_VERSION);
  auto gen_ops = generated_ops(DYNGEN_GENERATED_DIR);
  gen_ops.merge(generated_ops(DYNGEN_GENERATED_RUNTIME_DIR));
  for (const char* arm : {"/puma600_libm", "/puma600_builtin", "/puma600_native_libm", "/puma600_native_builtin"}) gen_ops.merge(generated_ops(DYNGEN_GENERATED_TRIG_DIR + std::string(arm)));
  if (gen_ops.empty()) std::fprintf(stderr, "dyngen-bench: no // ops: comments in %s\n", DYNGEN_GENERATED_DIR);
  std::map<std::string, Ops> interp_ops;
  if (!ops_file.empty()) {
    try {
      interp_ops = interpreted_ops_from_json(ops_file);
      if (interp_ops.empty()) std::fprintf(stderr, "dyngen-bench: no interpreted op counts found in %s\n", ops_file.c_str());
    } catch (const std::exception& e) {
      std::fprintf(stderr, "dyngen-bench: --ops %s: %s; op counts of the interpreted rows left blank\n", ops_file.c_str(), e.what());
    }
  }
  for (Result& r : report.results) {
    r.ns = collector.ns[r.name];
    r.median_ns = !r.ns.empty() ? median(r.ns) : collector.median_aggregate[r.name];
    r.allocs_per_call = collector.allocs[r.name];
    if (auto it = gen_ops.find(r.function); !r.function.empty() && it != gen_ops.end()) r.ops = it->second;
    // An interpreted row's counts: of its formulation, else of the function its name ends in.
    const std::string interp_key = !r.formulation.empty() ? r.formulation : r.name.substr(r.name.find('/') + 1);
    if (auto it = interp_ops.find(interp_key); r.kind == Kind::interpreted && it != interp_ops.end()) r.ops = it->second;
  }
  for (const auto& [anchor, ours] : anchor_counterparts())
    for (Result& r : report.results)
      if (r.name == anchor) r.counterpart = ours;
  if (collector.ns.empty() && collector.median_aggregate.empty()) return 0;  // e.g. --benchmark_list_tests
  const std::string md = markdown(report);
  std::cout << "\n" << md << batch_summary(report) << std::flush;
  if (!out_dir.empty()) {
    try {
      std::filesystem::create_directories(out_dir);
      write_file_atomic(std::filesystem::path(out_dir) / "bench.md", md);
      write_file_atomic(std::filesystem::path(out_dir) / "bench.json", json(report));
      write_file_atomic(std::filesystem::path(out_dir) / "bench.svg", svg(report));
      std::printf("\nwrote %s/bench.md, bench.json, bench.svg\n", out_dir.c_str());
    } catch (const std::exception& e) {
      std::fprintf(stderr, "dyngen-bench: %s\n", e.what());
      return 1;
    }
  }
  return 0;
}
