// dyngen-bench, issue #14's anchor: the C that Pinocchio 3.7 + CppADCodeGen 2.5 generate for the
// same PUMA-600 (../shared/anchors/cppadcodegen-puma600: not ours, compiled from where it lies,
// never copied into the repository), timed in this process beside the dyngen function that
// computes the same quantity, built with the same flags: C -O2 (anchor/...) against the committed
// generated code at -O2, and C -O3 -march=native (anchor_native/...) against the native_builtin
// copy. runtime/bench/CMakeLists.txt compiles both builds under names of their own
// (dyngen_anchor_o2_rnea, ...) when DYNGEN_ANCHOR_DIR holds the files; without them this file
// registers nothing. Before timing, each anchor function is held to dyngen's at every state.
#if DYNGEN_HAVE_ANCHOR
#include <array>
#include <string>
#include <utility>
#include <vector>

#include "bench.hpp"
#include "family_timing.hpp"

// The anchor's entry points (their README): in[0] the input vector, out[0] the output; the third
// argument, for atomic functions, is unused by these six and passed zeroed.
extern "C" {
struct LangCAtomicFun {
  void* libModel;
  void* forward;
  void* reverse;
};
#define DYNGEN_ANCHOR_DECLARE(build, fn) \
  void dyngen_anchor_##build##_##fn(double const* const* in, double* const* out, struct LangCAtomicFun atomic);
#define DYNGEN_ANCHOR_DECLARE_ALL(build)                                                                  \
  DYNGEN_ANCHOR_DECLARE(build, rnea) DYNGEN_ANCHOR_DECLARE(build, crba) DYNGEN_ANCHOR_DECLARE(build, aba) \
  DYNGEN_ANCHOR_DECLARE(build, minv) DYNGEN_ANCHOR_DECLARE(build, drnea) DYNGEN_ANCHOR_DECLARE(build, daba)
DYNGEN_ANCHOR_DECLARE_ALL(o2)
DYNGEN_ANCHOR_DECLARE_ALL(native)
}

namespace dyngen_bench {
namespace {

using AnchorFn = void (*)(double const* const*, double* const*, LangCAtomicFun);

// The anchor's inputs, one vector per state: q (crba, minv), q, v, a (rnea, drnea), q, v, tau
// (aba, daba; the states' qdd serve as tau, as for dyngen's forward dynamics in family_timing.hpp).
struct AnchorInputs {
  std::vector<std::array<double, 3 * kDof>> x;
};
const AnchorInputs& inputs(const Bench& b) {
  static const AnchorInputs in = [&b] {
    AnchorInputs out;
    for (std::size_t k = 0; k < kStates; ++k) {
      std::array<double, 3 * kDof> x{};
      for (int i = 0; i < kDof; ++i) {
        const auto j = static_cast<std::size_t>(i);
        x[j] = b.states.q[k][j], x[j + kDof] = b.states.qd[k][j], x[j + 2 * kDof] = b.states.qdd[k][j];
      }
      out.x.push_back(x);
    }
    return out;
  }();
  return in;
}

void call(AnchorFn fn, const std::array<double, 3 * kDof>& x, double* y) {
  const double* in[1] = {x.data()};
  double* out[1] = {y};
  fn(in, out, LangCAtomicFun{nullptr, nullptr, nullptr});
}

template <AnchorFn Fn, std::size_t N> void bm_anchor(benchmark::State& st, const Bench& b) {
  const AnchorInputs& in = inputs(b);
  std::array<double, N> y{};
  timed(st, [&](std::size_t k) {
    call(Fn, in.x[k], y.data());
    benchmark::DoNotOptimize(y);
  });
}

// D's upper triangle, row by row, as crba and minv write it.
void upper_triangle(const double* full, double* upper) {
  int n = 0;
  for (int i = 0; i < kDof; ++i)
    for (int j = i; j < kDof; ++j) upper[n++] = full[i * kDof + j];
}

// dyngen's answer in the anchor's layout: 6 (rnea, aba), 21 (crba, minv: the upper triangle),
// 108 (drnea, daba: three 6 x 6 row-major blocks; drnea's last, dtau/da = D, holds only D's
// upper triangle, the rest 0, as Pinocchio writes it). Returns a status that must be 0.
using Reference = int (*)(const double* q, const double* qd, const double* qdd, double* out);
int rnea_reference(const double* q, const double* qd, const double* qdd, double* out) {
  puma600_improved_newton_euler_tau(q, qd, qdd, out);
  return 0;
}
int crba_reference(const double* q, const double*, const double*, double* out) {
  double D[kMat];
  puma600_inertia_matrix(q, D);
  upper_triangle(D, out);
  return 0;
}
int minv_reference(const double* q, const double*, const double*, double* out) {
  double Dinv[kMat];
  puma600_inverse_inertia_matrix(q, Dinv);
  upper_triangle(Dinv, out);
  return 0;
}
int aba_reference(const double* q, const double* qd, const double* tau, double* out) {
  return puma600_forward_dynamics(q, qd, tau, out);
}
int drnea_reference(const double* q, const double* qd, const double* qdd, double* out) {
  puma600_inverse_dynamics_derivatives(q, qd, qdd, out, out + kMat);
  double D[kMat];
  puma600_inertia_matrix(q, D);
  for (int i = 0; i < kDof; ++i)
    for (int j = 0; j < kDof; ++j) out[2 * kMat + i * kDof + j] = j >= i ? D[i * kDof + j] : 0.0;
  return 0;
}
int daba_reference(const double* q, const double* qd, const double* tau, double* out) {
  return puma600_forward_dynamics_derivatives(q, qd, tau, out, out + kMat, out + 2 * kMat);
}

struct AnchorRow {
  const char* what;         // the anchor's function, as its file is named
  const char* counterpart;  // dyngen's function that computes the same
  std::size_t outputs;
  Reference reference;
  AnchorFn o2, native;
  BenchFn bm_o2, bm_native;
};

#define DYNGEN_ANCHOR_ROW(fn, counterpart, n)                                                 \
  {#fn, counterpart, n, fn##_reference, dyngen_anchor_o2_##fn, dyngen_anchor_native_##fn, \
   bm_anchor<dyngen_anchor_o2_##fn, n>, bm_anchor<dyngen_anchor_native_##fn, n>}
const AnchorRow kAnchorRows[] = {
    DYNGEN_ANCHOR_ROW(rnea, "improved_newton_euler", kDof),
    DYNGEN_ANCHOR_ROW(crba, "inertia_matrix", 21),
    DYNGEN_ANCHOR_ROW(minv, "inverse_inertia_matrix", 21),
    DYNGEN_ANCHOR_ROW(aba, "forward_dynamics", kDof),
    DYNGEN_ANCHOR_ROW(drnea, "inverse_dynamics_derivatives", 3 * kMat),
    DYNGEN_ANCHOR_ROW(daba, "forward_dynamics_derivatives", 3 * kMat),
};

}  // namespace

void add_anchor(const Add& add) {
  for (const AnchorRow& r : kAnchorRows) {
    add(std::string("anchor/") + r.what, Kind::anchor, "", "", r.bm_o2);
    add(std::string("anchor_native/") + r.what, Kind::anchor, "", "", r.bm_native);
  }
}

std::vector<std::pair<std::string, std::string>> anchor_counterparts() {
  std::vector<std::pair<std::string, std::string>> out;
  for (const AnchorRow& r : kAnchorRows) {
    out.emplace_back(std::string("anchor/") + r.what, std::string("generated/") + r.counterpart);
    out.emplace_back(std::string("anchor_native/") + r.what, std::string("native_builtin/") + r.counterpart);
  }
  return out;
}

int anchor_disagreements(const Bench& b) {
  // Both builds against the committed -O2 code, which the other checks hold to the templates:
  // 1e-9 relative to the output's scale, as for the other contenders.
  const AnchorInputs& in = inputs(b);
  Checker expect;
  for (const AnchorRow& r : kAnchorRows) {
    const std::string what = std::string("anchor ") + r.what + " vs " + r.counterpart;
    for (std::size_t k = 0; k < kStates; ++k) {
      std::array<double, 3 * kMat> want{}, got{};
      expect.bad += r.reference(b.states.q[k].data(), b.states.qd[k].data(), b.states.qdd[k].data(), want.data()) != 0;
      for (AnchorFn fn : {r.o2, r.native}) {
        call(fn, in.x[k], got.data());
        expect(what.c_str(), k, want.data(), got.data(), r.outputs, 1e-9);
      }
    }
  }
  return expect.bad;
}

}  // namespace dyngen_bench

#else  // no anchor files: nothing to time or check

#include "bench.hpp"

namespace dyngen_bench {
void add_anchor(const Add&) {}
std::vector<std::pair<std::string, std::string>> anchor_counterparts() { return {}; }
int anchor_disagreements(const Bench&) { return 0; }
}  // namespace dyngen_bench

#endif
