// dyngen-bench: the timed loops of the dynamics family's generated functions, on the function
// pointer, and the check before timing, so that the -O2 code (family.cpp) and its -O3
// -march=native copy (family_native.cpp) are timed and checked alike.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>

#include "bench.hpp"

namespace dyngen_bench {

constexpr std::size_t kMat = kDof * kDof;
using M6 = std::array<double, kMat>;  // row-major, as the generated functions write them

using QFn = void (*)(const double*, double*);                   // D, D^-1, g
using QQdFn = void (*)(const double*, const double*, double*);  // h, C
using FdFn = int (*)(const double*, const double*, const double*, double*);
using IdDerivativesFn = void (*)(const double*, const double*, const double*, double*, double*);
using FdDerivativesFn = int (*)(const double*, const double*, const double*, double*, double*, double*);

template <QFn Fn, std::size_t N> void bm_q(benchmark::State& st, const Bench& b) {
  std::array<double, N> out{};
  timed(st, [&](std::size_t k) {
    Fn(b.states.q[k].data(), out.data());
    benchmark::DoNotOptimize(out);
  });
}

template <QQdFn Fn, std::size_t N> void bm_q_qd(benchmark::State& st, const Bench& b) {
  std::array<double, N> out{};
  timed(st, [&](std::size_t k) {
    Fn(b.states.q[k].data(), b.states.qd[k].data(), out.data());
    benchmark::DoNotOptimize(out);
  });
}

// The states' qdd serve as tau of the forward dynamics.
template <FdFn Fn> void bm_forward_dynamics(benchmark::State& st, const Bench& b) {
  D6 qdd{};
  timed(st, [&](std::size_t k) {
    int rc = Fn(b.states.q[k].data(), b.states.qd[k].data(), b.states.qdd[k].data(), qdd.data());
    benchmark::DoNotOptimize(rc);
    benchmark::DoNotOptimize(qdd);
  });
}

template <IdDerivativesFn Fn> void bm_inverse_dynamics_derivatives(benchmark::State& st, const Bench& b) {
  M6 dq{}, dqd{};
  timed(st, [&](std::size_t k) {
    Fn(b.states.q[k].data(), b.states.qd[k].data(), b.states.qdd[k].data(), dq.data(), dqd.data());
    benchmark::DoNotOptimize(dq);
    benchmark::DoNotOptimize(dqd);
  });
}

template <FdDerivativesFn Fn> void bm_forward_dynamics_derivatives(benchmark::State& st, const Bench& b) {
  M6 dq{}, dqd{}, dtau{};
  timed(st, [&](std::size_t k) {
    int rc = Fn(b.states.q[k].data(), b.states.qd[k].data(), b.states.qdd[k].data(), dq.data(), dqd.data(), dtau.data());
    benchmark::DoNotOptimize(rc);
    benchmark::DoNotOptimize(dq);
    benchmark::DoNotOptimize(dqd);
    benchmark::DoNotOptimize(dtau);
  });
}

/// relative_error(ref, got, n) <= rel (bench.hpp), else a message (the first few) and a failure.
struct Checker {
  int bad = 0;
  bool operator()(const char* what, std::size_t k, const double* ref, const double* got, std::size_t n, double rel,
                  bool warn_only = false) {
    const double err = relative_error(ref, got, n);
    if (err <= rel) return true;
    if (!warn_only) ++bad;
    if (messages++ < 8)
      std::fprintf(stderr, "dyngen-bench: %s%s differs at state %zu by %g (relative)\n", warn_only ? "warning: " : "", what,
                   k, err);
    return false;
  }
  int messages = 0;
};

}  // namespace dyngen_bench
