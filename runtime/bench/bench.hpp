// What the benchmarks of dyngen-bench share: the states, the contenders' state (the interpreted
// model, KDL's solvers) and the timed loop. bench_main.cpp holds the formulations' benchmarks,
// family.cpp those of the dynamics family.
#pragma once
#include <benchmark/benchmark.h>
#include <kdl/chaindynparam.hpp>
#include <kdl/chainfdsolver_recursive_newton_euler.hpp>
#include <kdl/chainidsolver_recursive_newton_euler.hpp>
#include <kdl/jntarray.hpp>
#include <kdl/jntspaceinertiamatrix.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <string>
#include <utility>
#include <vector>

#include "alloc_count.hpp"
#include "dyngen/robot.hpp"
#include "kdl_chain.hpp"
#include "puma600_dynamics.h"
#include "summary.hpp"

namespace dyngen_bench {

constexpr std::size_t kStates = 1024;  // a power of two: the state index wraps with a mask
constexpr int kDof = PUMA600_DOF;
using D6 = std::array<double, kDof>;
using F6 = std::array<float, kDof>;
using Vec = dyngen::JointVector<double>;

/// How far got[0..n) is from ref[0..n): the largest |ref - got| relative to max(1, max |ref|)
/// (near-zero outputs held to an absolute 1), and NaN or infinite if any value is (std::max would
/// drop a NaN): the measure by which every contender is held to its reference before timing.
template <class Ref, class Got> double relative_error(const Ref* ref, const Got* got, std::size_t n) {
  double scale = 1, err = 0;
  for (std::size_t i = 0; i < n; ++i) {
    scale = std::max(scale, std::abs(static_cast<double>(ref[i])));
    const double e = std::abs(static_cast<double>(ref[i]) - static_cast<double>(got[i]));
    err = std::isfinite(e) ? std::max(err, e) : e;
  }
  return err / scale;
}
/// relative_error of the torques of one state.
template <class Ref, class Got> double torque_error(const Ref& ref, const Got& got) {
  return relative_error(ref.data(), got.data(), static_cast<std::size_t>(kDof));
}

/// The states, in the form each contender takes them, all filled before any timing.
struct States {
  std::vector<D6> q, qd, qdd, s, c;    // s, c: sin and cos of q, for the _tau_sc entry points
  std::vector<F6> qf, qdf, qddf;       // float twins
  std::vector<F6> sf, cf;              // sin and cos of qf in float, for the _tau_sc_f entry points
  std::vector<Vec> vq, vqd, vqdd;      // interpreted
  std::vector<KDL::JntArray> kq, kqd, kqdd;  // KDL
};

/// KDL as a user would hold it: the chain and solvers built once, outputs and external wrenches
/// allocated once.
struct Kdl {
  explicit Kdl(const dyngen::RobotDescription& r)
      : chain(dyngen_test::kdl_chain(r)),
        solver(chain, gravity(r)),
        dynparam(chain, gravity(r)),
        fd(chain, gravity(r)),
        f_ext(chain.getNrOfSegments(), KDL::Wrench::Zero()),
        tau(chain.getNrOfJoints()),
        out(chain.getNrOfJoints()),
        M(chain.getNrOfJoints()) {}
  static KDL::Vector gravity(const dyngen::RobotDescription& r) { return KDL::Vector(r.gravity[0], r.gravity[1], r.gravity[2]); }
  KDL::Chain chain;
  KDL::ChainIdSolver_RNE solver;  // these hold a reference to chain: Kdl is not copied
  KDL::ChainDynParam dynparam;    // JntToMass, JntToCoriolis, JntToGravity
  KDL::ChainFdSolver_RNE fd;      // forward dynamics
  KDL::Wrenches f_ext;
  KDL::JntArray tau, out;
  KDL::JntSpaceInertiaMatrix M;
};

struct Bench {
  States states;
  dyngen::Model<double> model;
  Kdl* kdl = nullptr;
  std::array<double, PUMA600_PARAMETERS> pi{};  // the robot file's parameters, for the _p functions
};

inline std::size_t next(std::size_t k) { return (k + 1) & (kStates - 1); }

/// Heap allocations per call in the loop just timed, as a column of the console and the summary.
inline void report_allocations(benchmark::State& st, std::uint64_t before) {
  st.counters["allocs/call"] =
      benchmark::Counter(static_cast<double>(allocations() - before), benchmark::Counter::kAvgIterations);
}

/// The timed loop: `call(k)` with state k, its result kept live. Inputs come from memory that
/// DoNotOptimize/ClobberMemory make opaque, so nothing can be folded or hoisted.
template <class Call> void timed(benchmark::State& st, Call&& call) {
  std::size_t k = 0;
  const std::uint64_t before = allocations();
  for (auto _ : st) {
    call(k);
    benchmark::ClobberMemory();
    k = next(k);
  }
  report_allocations(st, before);
}

using BenchFn = void (*)(benchmark::State&, const Bench&);
/// Registers a benchmark and its row of the summary: name, kind, formulation, generated function.
using Add = std::function<void(const std::string&, Kind, std::string, std::string, BenchFn)>;

// family.cpp: the dynamics family (puma600_dynamics.h) and the paper's Lagrange-Euler terms.
void add_family_generated(const Add& add);    // generated/...
void add_family_interpreted(const Add& add);  // interpreted/... (the templates on double)
void add_family_kdl(const Add& add);          // kdl/ChainDynParam_..., kdl/ChainFdSolver_RNE
/// Generated against interpreted at every state (and KDL, which only warns); the failures.
int family_disagreements(const Bench& b);
// family_native.cpp: the family built -O3 -march=native (issue #11's goals are stated there).
void add_family_native(const Add& add);  // native_builtin/<function>
/// Against the -O2 build at every state; the failures.
int family_native_disagreements(const Bench& b);

// trig.cpp (issue #14): the improved N-E generated with --trig libm and --trig builtin.
void add_trig(const Add& add);         // trig_libm/..., trig_builtin/..., and their float twins
void add_trig_kernel(const Add& add);  // trig/builtin_sincos_6, the kernel alone
/// Both against the interpreted improved N-E at every state; the failures.
int trig_disagreements(const Bench& b);

// batch.cpp (issue #14 item 2): the _batch twins of the improved N-E, -O2 and -O3 -march=native.
void add_batch(const Add& add);  // trig_*_batch/..., native_*/..., native_*_batch/...
/// Prints each batch's largest difference in ulp from the single call; the -O2 ones not 0.
int batch_disagreements(const Bench& b);
/// Single / batch per state, from the medians of one run.
std::string batch_summary(const Report& report);

// anchor.cpp (issue #14): Pinocchio + CppADCodeGen's code for the same arm, -O2 and -O3
// -march=native, when runtime/bench/CMakeLists.txt found it (DYNGEN_ANCHOR_DIR); else nothing.
void add_anchor(const Add& add);  // anchor/<function>, anchor_native/<function>
/// Each anchor row's name and the dyngen row that computes the same with the same flags.
std::vector<std::pair<std::string, std::string>> anchor_counterparts();
/// Each anchor function against dyngen's at every state; the failures.
int anchor_disagreements(const Bench& b);

}  // namespace dyngen_bench
