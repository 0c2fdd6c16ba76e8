// dyngen-bench, issue #14: the PUMA-600 improved N-E generated with --trig libm and with
// --trig builtin (the copies puma600_libm and puma600_builtin of robots/puma600.toml, generated
// by this build's dyngen: runtime/bench/CMakeLists.txt), double and float, and the builtin sincos
// kernel alone beside trig/6_sin_6_cos. Before timing, both agree with the interpreted torques.
#include <algorithm>
#include <cmath>
#include <cstdio>

#include "bench.hpp"
#include "dyngen/formulations.hpp"
#include "dyngen/sincos.hpp"
#include "puma600_builtin_dynamics.h"
#include "puma600_libm_dynamics.h"

namespace dyngen_bench {
namespace {

using TauFn = void (*)(const double*, const double*, const double*, double*);
using TauFFn = void (*)(const float*, const float*, const float*, float*);

template <TauFn Fn> void bm_tau(benchmark::State& st, const Bench& b) {
  D6 tau{};
  const States& s = b.states;
  timed(st, [&](std::size_t k) {
    Fn(s.q[k].data(), s.qd[k].data(), s.qdd[k].data(), tau.data());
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

// The six angles of trig/6_sin_6_cos through the kernel, padded to 8 lanes as the generator pads.
void bm_builtin_sincos(benchmark::State& st, const Bench& b) {
  double s[8], c[8];
  timed(st, [&](std::size_t k) {
    const D6& q = b.states.q[k];
    const double angles[8] = {q[0], q[1], q[2], q[3], q[4], q[5], 0.0, 0.0};
    dyngen::dyngen_sincos(angles, s, c);
    benchmark::DoNotOptimize(s);
    benchmark::DoNotOptimize(c);
  });
}

}  // namespace

void add_trig(const Add& add) {
  const std::string f = "improved_newton_euler";
  add("trig_libm/" + f, Kind::generated, "", "puma600_libm_improved_newton_euler_tau",
      bm_tau<puma600_libm_improved_newton_euler_tau>);
  add("trig_builtin/" + f, Kind::generated, "", "puma600_builtin_improved_newton_euler_tau",
      bm_tau<puma600_builtin_improved_newton_euler_tau>);
  add("trig_libm_float/" + f, Kind::generated_float, "", "puma600_libm_improved_newton_euler_tau_f",
      bm_tau_f<puma600_libm_improved_newton_euler_tau_f>);
  add("trig_builtin_float/" + f, Kind::generated_float, "", "puma600_builtin_improved_newton_euler_tau_f",
      bm_tau_f<puma600_builtin_improved_newton_euler_tau_f>);
}

void add_trig_kernel(const Add& add) { add("trig/builtin_sincos_6", Kind::trig, "", "", bm_builtin_sincos); }

int trig_disagreements(const Bench& b) {
  const States& s = b.states;
  int bad = 0;
  // Relative to max(1, |tau|): 1e-9 in double, as the other contenders; 1e-3 in float, as agree().
  auto expect = [&](const char* what, std::size_t k, const D6& ref, const D6& got, double rel) {
    const double err = torque_error(ref, got);
    if (!(err <= rel) && bad++ < 5) std::fprintf(stderr, "dyngen-bench: %s differs at state %zu by %g (relative)\n", what, k, err);
  };
  for (std::size_t k = 0; k < kStates; ++k) {
    const Vec v = dyngen::improved_newton_euler(b.model, s.vq[k], s.vqd[k], s.vqdd[k]);
    D6 ref, got;
    for (int i = 0; i < kDof; ++i) ref[i] = v[i];
    puma600_libm_improved_newton_euler_tau(s.q[k].data(), s.qd[k].data(), s.qdd[k].data(), got.data());
    expect("--trig libm improved N-E", k, ref, got, 1e-9);
    puma600_builtin_improved_newton_euler_tau(s.q[k].data(), s.qd[k].data(), s.qdd[k].data(), got.data());
    expect("--trig builtin improved N-E", k, ref, got, 1e-9);
    for (auto fn : {puma600_libm_improved_newton_euler_tau_f, puma600_builtin_improved_newton_euler_tau_f}) {
      F6 tf;
      fn(s.qf[k].data(), s.qdf[k].data(), s.qddf[k].data(), tf.data());
      for (int i = 0; i < kDof; ++i) got[i] = tf[i];
      expect(fn == puma600_libm_improved_newton_euler_tau_f ? "--trig libm float" : "--trig builtin float", k, ref, got, 1e-3);
    }
  }
  return bad;
}

}  // namespace dyngen_bench
