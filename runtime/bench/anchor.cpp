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

// Outputs: 6 (rnea, aba), 21 (crba, minv: the upper triangle, row by row), 108 (drnea, daba:
// three 6 x 6 row-major blocks).
template <AnchorFn Fn, std::size_t N> void bm_anchor(benchmark::State& st, const Bench& b) {
  const AnchorInputs& in = inputs(b);
  std::array<double, N> y{};
  double* out[1] = {y.data()};
  timed(st, [&](std::size_t k) {
    const double* x[1] = {in.x[k].data()};
    Fn(x, out, LangCAtomicFun{nullptr, nullptr, nullptr});
    benchmark::DoNotOptimize(y);
  });
}

struct AnchorRow {
  const char* what;         // the anchor's function, as its file is named
  const char* counterpart;  // dyngen's function that computes the same
  AnchorFn o2, native;
  BenchFn bm_o2, bm_native;
};

#define DYNGEN_ANCHOR_ROW(fn, counterpart, n)                                                            \
  {#fn, counterpart, dyngen_anchor_o2_##fn, dyngen_anchor_native_##fn, bm_anchor<dyngen_anchor_o2_##fn, n>, \
   bm_anchor<dyngen_anchor_native_##fn, n>}
const AnchorRow kAnchorRows[] = {
    DYNGEN_ANCHOR_ROW(rnea, "improved_newton_euler", kDof),
    DYNGEN_ANCHOR_ROW(crba, "inertia_matrix", 21),
    DYNGEN_ANCHOR_ROW(minv, "inverse_inertia_matrix", 21),
    DYNGEN_ANCHOR_ROW(aba, "forward_dynamics", kDof),
    DYNGEN_ANCHOR_ROW(drnea, "inverse_dynamics_derivatives", 3 * kMat),
    DYNGEN_ANCHOR_ROW(daba, "forward_dynamics_derivatives", 3 * kMat),
};

void call(AnchorFn fn, const std::array<double, 3 * kDof>& x, double* y) {
  const double* in[1] = {x.data()};
  double* out[1] = {y};
  fn(in, out, LangCAtomicFun{nullptr, nullptr, nullptr});
}

void upper_triangle(const double* full, double* upper) {
  int n = 0;
  for (int i = 0; i < kDof; ++i)
    for (int j = i; j < kDof; ++j) upper[n++] = full[i * kDof + j];
}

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
  // 1e-9 relative to the output's scale, as for the other contenders. The derivatives of the
  // anchor's RNEA end with dtau/da = D, of which Pinocchio fills the upper triangle only.
  const AnchorInputs& in = inputs(b);
  Checker expect;
  for (std::size_t k = 0; k < kStates; ++k) {
    const double *q = b.states.q[k].data(), *qd = b.states.qd[k].data(), *qdd = b.states.qdd[k].data();
    std::array<double, 3 * kMat> want{}, got{};
    std::array<double, 21> want_upper{};
    for (AnchorFn fn : {kAnchorRows[0].o2, kAnchorRows[0].native}) {
      puma600_improved_newton_euler_tau(q, qd, qdd, want.data());
      call(fn, in.x[k], got.data());
      expect("anchor rnea vs improved N-E tau", k, want.data(), got.data(), kDof, 1e-9);
    }
    for (AnchorFn fn : {kAnchorRows[1].o2, kAnchorRows[1].native}) {
      puma600_inertia_matrix(q, want.data());
      upper_triangle(want.data(), want_upper.data());
      call(fn, in.x[k], got.data());
      expect("anchor crba vs inertia_matrix", k, want_upper.data(), got.data(), 21, 1e-9);
    }
    for (AnchorFn fn : {kAnchorRows[2].o2, kAnchorRows[2].native}) {
      puma600_inverse_inertia_matrix(q, want.data());
      upper_triangle(want.data(), want_upper.data());
      call(fn, in.x[k], got.data());
      expect("anchor minv vs inverse_inertia_matrix", k, want_upper.data(), got.data(), 21, 1e-9);
    }
    for (AnchorFn fn : {kAnchorRows[3].o2, kAnchorRows[3].native}) {
      expect.bad += puma600_forward_dynamics(q, qd, qdd, want.data()) != 0;
      call(fn, in.x[k], got.data());
      expect("anchor aba vs forward_dynamics", k, want.data(), got.data(), kDof, 1e-9);
    }
    for (AnchorFn fn : {kAnchorRows[4].o2, kAnchorRows[4].native}) {
      puma600_inverse_dynamics_derivatives(q, qd, qdd, want.data(), want.data() + kMat);
      call(fn, in.x[k], got.data());
      expect("anchor drnea vs inverse_dynamics_derivatives", k, want.data(), got.data(), 2 * kMat, 1e-9);
      puma600_inertia_matrix(q, want.data());
      upper_triangle(want.data(), want_upper.data());
      std::array<double, 21> got_upper{};
      upper_triangle(got.data() + 2 * kMat, got_upper.data());
      expect("anchor drnea dtau/da vs inertia_matrix", k, want_upper.data(), got_upper.data(), 21, 1e-9);
    }
    for (AnchorFn fn : {kAnchorRows[5].o2, kAnchorRows[5].native}) {
      expect.bad += puma600_forward_dynamics_derivatives(q, qd, qdd, want.data(), want.data() + kMat, want.data() + 2 * kMat) != 0;
      call(fn, in.x[k], got.data());
      expect("anchor daba vs forward_dynamics_derivatives", k, want.data(), got.data(), 3 * kMat, 1e-9);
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
