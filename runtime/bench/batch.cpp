// dyngen-bench, issue #14 item 2: the _batch twins of the PUMA-600 improved N-E tau
// (generator/emit_batch.cpp) beside the single call, double and float, --trig libm and builtin,
// compiled twice (runtime/bench/CMakeLists.txt): as the other generated code, C++17 -O2 for
// baseline x86-64 (puma600_libm, puma600_builtin), and with -O3 -march=native
// (puma600_native_libm, puma600_native_builtin). A batch row times one call over kBatch states
// and reports ns per state (the "states/call" counter, which the collector divides by);
// batch_summary() prints single / batch from the same run. Before timing, every batch result is
// compared with the single call's, and the largest difference in ulp is printed: with
// -march=native GCC may contract a * b + c into an FMA in the vector code and not in the scalar
// code (or the other way), which is the only way the two can differ.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <limits>
#include <string>
#include <utility>
#include <vector>

#include "bench.hpp"
#include "dyngen/formulations.hpp"
#include "puma600_builtin_dynamics.h"
#include "puma600_libm_dynamics.h"
#include "puma600_native_builtin_dynamics.h"
#include "puma600_native_libm_dynamics.h"

namespace dyngen_bench {
namespace {

constexpr std::size_t kBatch = 256;  // states per batch call (issue #14's target)

using TauFn = void (*)(const double*, const double*, const double*, double*);
using TauFFn = void (*)(const float*, const float*, const float*, float*);
using BatchFn = void (*)(std::size_t, const double*, const double*, const double*, double*);
using BatchFFn = void (*)(std::size_t, const float*, const float*, const float*, float*);

// The states of b, as rows (state k at k * kDof), in double and float.
struct Rows {
  std::vector<double> q, qd, qdd;
  std::vector<float> qf, qdf, qddf;
};
const Rows& rows(const Bench& b) {
  static Rows r = [&b] {
    Rows out;
    for (std::size_t k = 0; k < kStates; ++k)
      for (int i = 0; i < kDof; ++i) {
        const auto j = static_cast<std::size_t>(i);
        out.q.push_back(b.states.q[k][j]), out.qd.push_back(b.states.qd[k][j]), out.qdd.push_back(b.states.qdd[k][j]);
        out.qf.push_back(b.states.qf[k][j]), out.qdf.push_back(b.states.qdf[k][j]), out.qddf.push_back(b.states.qddf[k][j]);
      }
    return out;
  }();
  return r;
}

template <TauFn Fn> void bm_single(benchmark::State& st, const Bench& b) {
  D6 tau{};
  const States& s = b.states;
  timed(st, [&](std::size_t k) {
    Fn(s.q[k].data(), s.qd[k].data(), s.qdd[k].data(), tau.data());
    benchmark::DoNotOptimize(tau);
  });
}

template <TauFFn Fn> void bm_single_f(benchmark::State& st, const Bench& b) {
  F6 tau{};
  const States& s = b.states;
  timed(st, [&](std::size_t k) {
    Fn(s.qf[k].data(), s.qdf[k].data(), s.qddf[k].data(), tau.data());
    benchmark::DoNotOptimize(tau);
  });
}

// The single call with the sines and cosines given (_tau_sc): its arithmetic alone, the floor that
// any trigonometry adds to.
template <class T, class Fn> void bm_single_sc(benchmark::State& st, Fn fn, const std::vector<std::array<T, kDof>>& s,
                                               const std::vector<std::array<T, kDof>>& c,
                                               const std::vector<std::array<T, kDof>>& qd,
                                               const std::vector<std::array<T, kDof>>& qdd) {
  std::array<T, kDof> tau{};
  timed(st, [&](std::size_t k) {
    fn(s[k].data(), c[k].data(), qd[k].data(), qdd[k].data(), tau.data());
    benchmark::DoNotOptimize(tau);
  });
}
void bm_native_sc(benchmark::State& st, const Bench& b) {
  const States& s = b.states;
  bm_single_sc<double>(st, puma600_native_builtin_improved_newton_euler_tau_sc, s.s, s.c, s.qd, s.qdd);
}
void bm_native_sc_f(benchmark::State& st, const Bench& b) {
  const States& s = b.states;
  bm_single_sc<float>(st, puma600_native_builtin_improved_newton_euler_tau_sc_f, s.sf, s.cf, s.qdf, s.qddf);
}

// One call over kBatch consecutive states, the block moving through the kStates states.
template <class T, class Fn> void batch_loop(benchmark::State& st, Fn fn, const std::vector<T>& q, const std::vector<T>& qd,
                                             const std::vector<T>& qdd) {
  std::vector<T> tau(kBatch * kDof);
  std::size_t k = 0;
  const std::uint64_t before = allocations();
  for (auto _ : st) {
    const std::size_t at = k * kDof;
    fn(kBatch, q.data() + at, qd.data() + at, qdd.data() + at, tau.data());
    benchmark::DoNotOptimize(tau.data());
    benchmark::ClobberMemory();
    k = (k + kBatch) & (kStates - 1);
  }
  report_allocations(st, before);
  st.counters["states/call"] = static_cast<double>(kBatch);  // the collector reports ns per state
}

template <BatchFn Fn> void bm_batch(benchmark::State& st, const Bench& b) {
  const Rows& r = rows(b);
  batch_loop<double>(st, Fn, r.q, r.qd, r.qdd);
}
template <BatchFFn Fn> void bm_batch_f(benchmark::State& st, const Bench& b) {
  const Rows& r = rows(b);
  batch_loop<float>(st, Fn, r.qf, r.qdf, r.qddf);
}

// The distance in ulp between two finite values of the same sign class (the order of the bit
// patterns as integers).
template <class T, class I> std::int64_t ulps(T a, T b) {
  I ia, ib;
  std::memcpy(&ia, &a, sizeof a), std::memcpy(&ib, &b, sizeof b);
  if (ia < 0) ia = std::numeric_limits<I>::min() - ia;
  if (ib < 0) ib = std::numeric_limits<I>::min() - ib;
  const std::int64_t d = static_cast<std::int64_t>(ia) - static_cast<std::int64_t>(ib);
  return d < 0 ? -d : d;
}

template <class T, class I, class Single, class Batch>
std::int64_t max_ulps(Single single, Batch batch, const std::vector<T>& q, const std::vector<T>& qd, const std::vector<T>& qdd) {
  std::vector<T> out(q.size()), one(kDof);
  batch(kStates, q.data(), qd.data(), qdd.data(), out.data());
  std::int64_t worst = 0;
  for (std::size_t k = 0; k < kStates; ++k) {
    single(q.data() + k * kDof, qd.data() + k * kDof, qdd.data() + k * kDof, one.data());
    for (std::size_t i = 0; i < static_cast<std::size_t>(kDof); ++i) {
      const T a = one[i], c = out[k * kDof + i];
      worst = std::max(worst, std::isfinite(a) && std::isfinite(c) ? ulps<T, I>(a, c) : INT64_MAX);
    }
  }
  return worst;
}

struct Row {
  const char* name;
  Kind kind;
  const char* function;
  BenchFn fn;
};

#define DYNGEN_ROWS(prefix, arm)                                                                                       \
  {prefix "/improved_newton_euler", Kind::generated, #arm "_improved_newton_euler_tau",                              \
   bm_single<arm##_improved_newton_euler_tau>},                                                                        \
  {prefix "_batch/improved_newton_euler", Kind::generated, #arm "_improved_newton_euler_tau",                        \
   bm_batch<arm##_improved_newton_euler_tau_batch>},                                                                   \
  {prefix "_float/improved_newton_euler", Kind::generated_float, #arm "_improved_newton_euler_tau_f",                \
   bm_single_f<arm##_improved_newton_euler_tau_f>},                                                                    \
  {prefix "_float_batch/improved_newton_euler", Kind::generated_float, #arm "_improved_newton_euler_tau_f",          \
   bm_batch_f<arm##_improved_newton_euler_tau_batch_f>},

// The -O2 single calls are trig.cpp's trig_libm/ and trig_builtin/ rows; here their batches, and
// the -O3 -march=native copies single and batch, and their single calls with sin and cos given.
const Row kRows[] = {
    {"trig_libm_batch/improved_newton_euler", Kind::generated, "puma600_libm_improved_newton_euler_tau",
     bm_batch<puma600_libm_improved_newton_euler_tau_batch>},
    {"trig_builtin_batch/improved_newton_euler", Kind::generated, "puma600_builtin_improved_newton_euler_tau",
     bm_batch<puma600_builtin_improved_newton_euler_tau_batch>},
    {"trig_libm_float_batch/improved_newton_euler", Kind::generated_float, "puma600_libm_improved_newton_euler_tau_f",
     bm_batch_f<puma600_libm_improved_newton_euler_tau_batch_f>},
    {"trig_builtin_float_batch/improved_newton_euler", Kind::generated_float, "puma600_builtin_improved_newton_euler_tau_f",
     bm_batch_f<puma600_builtin_improved_newton_euler_tau_batch_f>},
    DYNGEN_ROWS("native_libm", puma600_native_libm) DYNGEN_ROWS("native_builtin", puma600_native_builtin)
    {"native_sc/improved_newton_euler", Kind::generated_sc, "puma600_native_builtin_improved_newton_euler_tau_sc",
     bm_native_sc},
    {"native_sc_float/improved_newton_euler", Kind::generated_sc, "puma600_native_builtin_improved_newton_euler_tau_sc_f",
     bm_native_sc_f}};
#undef DYNGEN_ROWS

}  // namespace

void add_batch(const Add& add) {
  for (const Row& r : kRows) add(r.name, r.kind, "", r.function, r.fn);
}

int batch_disagreements(const Bench& b) {
  const Rows& r = rows(b);
  struct Pair {
    const char* what;
    std::int64_t ulp;
  };
  const Pair pairs[] = {
      {"-O2 libm double", max_ulps<double, std::int64_t>(puma600_libm_improved_newton_euler_tau,
                                                          puma600_libm_improved_newton_euler_tau_batch, r.q, r.qd, r.qdd)},
      {"-O2 builtin double", max_ulps<double, std::int64_t>(puma600_builtin_improved_newton_euler_tau,
                                                             puma600_builtin_improved_newton_euler_tau_batch, r.q, r.qd, r.qdd)},
      {"-O2 libm float", max_ulps<float, std::int32_t>(puma600_libm_improved_newton_euler_tau_f,
                                                        puma600_libm_improved_newton_euler_tau_batch_f, r.qf, r.qdf, r.qddf)},
      {"-O2 builtin float", max_ulps<float, std::int32_t>(puma600_builtin_improved_newton_euler_tau_f,
                                                           puma600_builtin_improved_newton_euler_tau_batch_f, r.qf, r.qdf, r.qddf)},
      {"-O3 -march=native libm double",
       max_ulps<double, std::int64_t>(puma600_native_libm_improved_newton_euler_tau,
                                      puma600_native_libm_improved_newton_euler_tau_batch, r.q, r.qd, r.qdd)},
      {"-O3 -march=native builtin double",
       max_ulps<double, std::int64_t>(puma600_native_builtin_improved_newton_euler_tau,
                                      puma600_native_builtin_improved_newton_euler_tau_batch, r.q, r.qd, r.qdd)},
      {"-O3 -march=native libm float",
       max_ulps<float, std::int32_t>(puma600_native_libm_improved_newton_euler_tau_f,
                                     puma600_native_libm_improved_newton_euler_tau_batch_f, r.qf, r.qdf, r.qddf)},
      {"-O3 -march=native builtin float",
       max_ulps<float, std::int32_t>(puma600_native_builtin_improved_newton_euler_tau_f,
                                     puma600_native_builtin_improved_newton_euler_tau_batch_f, r.qf, r.qdf, r.qddf)},
  };
  int bad = 0;
  for (const Pair& p : pairs) {
    std::printf("dyngen-bench: batch against single call, %s: at most %lld ulp over %zu states\n", p.what,
                static_cast<long long>(p.ulp), kStates);
    // Bit for bit at -O2 (no FMA on baseline x86-64); -march=native may contract differently.
    if (p.ulp != 0 && std::strncmp(p.what, "-O2", 3) == 0) ++bad;
  }
  // The native single calls and _sc rows (the _sc with libm's sin and cos given) against the
  // interpreted torques, relative to max(1, |tau|): 1e-9 in double, 1e-3 in float, as trig.cpp;
  // and each _sc against its single call, whose sines and cosines are within 2 ulp of libm's:
  // 1e-12 in double, 1e-4 in float.
  const States& s = b.states;
  auto differs = [](const auto& ref, const auto& got, double rel) { return !(torque_error(ref, got) <= rel); };
  int bad_sc = 0;
  for (std::size_t k = 0; k < kStates; ++k) {
    const Vec v = dyngen::improved_newton_euler(b.model, s.vq[k], s.vqd[k], s.vqdd[k]);
    D6 ref, one, sc;
    for (int i = 0; i < kDof; ++i) ref[i] = v[i];
    puma600_native_builtin_improved_newton_euler_tau(s.q[k].data(), s.qd[k].data(), s.qdd[k].data(), one.data());
    puma600_native_builtin_improved_newton_euler_tau_sc(s.s[k].data(), s.c[k].data(), s.qd[k].data(), s.qdd[k].data(), sc.data());
    F6 onef, scf;
    puma600_native_builtin_improved_newton_euler_tau_f(s.qf[k].data(), s.qdf[k].data(), s.qddf[k].data(), onef.data());
    puma600_native_builtin_improved_newton_euler_tau_sc_f(s.sf[k].data(), s.cf[k].data(), s.qdf[k].data(), s.qddf[k].data(),
                                                          scf.data());
    const bool wrong = differs(ref, one, 1e-9) || differs(ref, sc, 1e-9) || differs(ref, onef, 1e-3) ||
                       differs(ref, scf, 1e-3) || differs(one, sc, 1e-12) || differs(onef, scf, 1e-4);
    if (wrong && bad_sc++ < 5)
      std::fprintf(stderr, "dyngen-bench: the native improved N-E (single, _sc, double or float) is off at state %zu\n", k);
  }
  return bad + bad_sc;
}

std::string batch_summary(const Report& report) {
  std::string s = "\nBatches of " + std::to_string(kBatch) + " states (ns per state), against the single call of the same run:\n\n"
                  "| code | single ns | batch ns/state | single / batch |\n|---|--:|--:|--:|\n";
  const std::pair<const char*, const char*> pairs[] = {
      {"trig_libm", "-O2, libm, double"},
      {"trig_builtin", "-O2, builtin, double"},
      {"trig_libm_float", "-O2, libm, float"},
      {"trig_builtin_float", "-O2, builtin, float"},
      {"native_libm", "-O3 -march=native, libm, double"},
      {"native_builtin", "-O3 -march=native, builtin, double"},
      {"native_libm_float", "-O3 -march=native, libm, float"},
      {"native_builtin_float", "-O3 -march=native, builtin, float"},
  };
  for (const auto& [prefix, what] : pairs) {
    const auto single = median_of(report, std::string(prefix) + "/improved_newton_euler");
    const auto batch = median_of(report, std::string(prefix) + "_batch/improved_newton_euler");
    if (!single || !batch || *batch <= 0) continue;
    char line[200];
    std::snprintf(line, sizeof line, "| %s | %.1f | %.1f | %.2f |\n", what, *single, *batch, *single / *batch);
    s += line;
  }
  return s;
}

}  // namespace dyngen_bench
