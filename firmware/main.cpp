// Every float function of the PUMA-600 on a few fixed states, one line per output and state:
//   <row> <state> <value> <value> ...
// where <row> is the function's name without the arm's prefix and the scalar's suffix, then
// ".<output>" for a function with more than one output. Built twice from this one file, so that
// the states cannot diverge:
//   - for the Cortex-M4F (DYNGEN_FIRMWARE defined): the float twins, puma600_*_f, printed with
//     %.9g (enough to round-trip a float), out through semihosting; with DYNGEN_BUILTIN also the
//     functions generated with --trig builtin (arm renamed puma600_builtin, rows "builtin:<row>"),
//     and then, on comment lines, the instructions per call of every float function
//     (instructions.hpp);
//   - for the host: the double functions, printed with %.17g; this is the reference.
// compare.cpp then checks one against the other ("builtin:<row>" against the host's <row>).
#include <cmath>
#include <cstdint>
#include <cstdio>

#include "puma600_dynamics.h"
#include "puma600_dynamics_p.h"

#ifdef DYNGEN_FIRMWARE
#include "instructions.hpp"
#ifdef DYNGEN_BUILTIN
#include "puma600_builtin_dynamics.h"
#endif
using Real = float;
#define DYNGEN_FN(name) name##_f
static const char *const kFormat = " %.9g";
#else
using Real = double;
#define DYNGEN_FN(name) name
static const char *const kFormat = " %.17g";
#endif

namespace {

constexpr int kDof = PUMA600_DOF;
constexpr int kStates = 8;
constexpr int kParameters = PUMA600_PARAMETERS;
constexpr int kBaseParameters = PUMA600_BASE_PARAMETERS;
constexpr int kMat = kDof * kDof;

struct State {
  Real q[kDof], qd[kDof], qdd[kDof];
  Real s[kDof], c[kDof];  // sin q, cos q for the _sc variants: sinf/cosf on the target, sin/cos on the host
};

// A 32-bit LCG (Numerical Recipes constants): integer arithmetic, so identical on every target.
std::uint32_t next(std::uint32_t &x) {
  x = x * 1664525u + 1013904223u;
  return x >> 8;
}

// An integer in [-m, m] over a power of two: exact in float and in double, so the firmware
// and the host evaluate exactly the same state (no rounding of the inputs).
Real draw(std::uint32_t &x, std::uint32_t m, Real scale) {
  const int n = static_cast<int>(next(x) % (2 * m + 1)) - static_cast<int>(m);
  return static_cast<Real>(n) * scale;
}

// State 0 is the zero pose at rest (pure gravity, several torques exactly zero); state 1 is at
// rest elsewhere (h = 0); the others have q in [-pi, pi], qd in [-2, 2], qdd in [-5, 5].
State make_state(int k) {
  State s{};
  std::uint32_t x = 600u + static_cast<std::uint32_t>(k);
  for (int j = 0; j < kDof; ++j) {
    s.q[j] = k == 0 ? Real(0) : draw(x, 804, Real(1) / 256);   // |q| <= 804/256 = 3.14
    s.qd[j] = k <= 1 ? Real(0) : draw(x, 512, Real(1) / 256);  // |qd| <= 2
    s.qdd[j] = k <= 1 ? Real(0) : draw(x, 320, Real(1) / 64);  // |qdd| <= 5
    s.s[j] = std::sin(s.q[j]);
    s.c[j] = std::cos(s.q[j]);
  }
  return s;
}

// newlib's printf takes float only as double: the varargs promotion does that, explicitly here.
int lines = 0;
void print(const char *name, int state, const Real *v, int n) {
  std::printf("%s %d", name, state);
  for (int i = 0; i < n; ++i) std::printf(kFormat, static_cast<double>(v[i]));
  std::printf("\n");
  ++lines;
}
void print_status(const char *name, int state, int status) {
  const Real v = static_cast<Real>(status);
  print(name, state, &v, 1);
}

// The robot file's pi, and a perturbed copy in which every entry differs from every other and
// none is zero (the file's products of inertia are), so that a float twin reading pi[k] for
// pi[k'] differs from the double function. Scaling by at most 20 % and adding ~1e-6 keeps
// every link's inertia positive definite (the forward dynamics must still solve).
void make_parameters(Real pi[kParameters], Real perturbed[kParameters]) {
  DYNGEN_FN(puma600_parameters)(pi);
  for (int k = 0; k < kParameters; ++k)
    perturbed[k] = pi[k] * (Real(1) + static_cast<Real>(k % 13 + 1) / 64) + static_cast<Real>(k % 5 + 1) / 1048576;
}

#ifdef DYNGEN_FIRMWARE
// Instructions per call of each float function, averaged over the states 2-7 (the general
// ones: state 0's q = 0 takes sinf's shortcut) 16 times each; the loop with nothing() in place
// of the function is subtracted. Printed as comment lines, which compare.cpp skips:
//   # instructions <symbol> <per call>
using dyngen_firmware::nothing;
constexpr int kRepeats = 16;
constexpr int kFirstCounted = 2;
int instructions_per_tick = 0;
template <class Call, class Empty>
void count(const char *symbol, const State *states, Call call, Empty empty) {
  const auto loop = [states](auto f) {
    for (int r = 0; r < kRepeats; ++r)
      for (int k = kFirstCounted; k < kStates; ++k) {
        f(states[k]);
        __asm__ volatile("" ::: "memory");
      }
  };
  const std::uint32_t with = dyngen_firmware::ticks([&] { loop(call); });
  const std::uint32_t without = dyngen_firmware::ticks([&] { loop(empty); });
  const int calls = kRepeats * (kStates - kFirstCounted);
  const double per_call = (static_cast<double>(with) - static_cast<double>(without)) * instructions_per_tick / calls;
  std::printf("# instructions %s %.0f\n", symbol, per_call);
}
// COUNT(symbol, arguments...): the arguments may use the state `s` and the arrays of main.
#define COUNT(fn, ...) \
  count(#fn, states, [&]([[maybe_unused]] const State &s) { fn(__VA_ARGS__); }, \
        [&]([[maybe_unused]] const State &s) { nothing(__VA_ARGS__); })
#endif

}  // namespace

int main() {
  std::printf("# dyngen puma600 %s\n", sizeof(Real) == 4 ? "float, Cortex-M4F" : "double, host");
  State states[kStates];
  Real pi[kParameters], pi_perturbed[kParameters], pi_base[kBaseParameters];
  make_parameters(pi, pi_perturbed);
  print("parameters", 0, pi, kParameters);
  print("parameters.perturbed", 0, pi_perturbed, kParameters);
  DYNGEN_FN(puma600_base_parameters)(pi, pi_base);
  print("base_parameters", 0, pi_base, kBaseParameters);
  DYNGEN_FN(puma600_base_parameters)(pi_perturbed, pi_base);
  print("base_parameters", 1, pi_base, kBaseParameters);

  Real tau[kDof], D[kMat], M[kMat], M2[kMat], M3[kMat];
  static Real Y[kDof * kParameters], YB[kDof * kBaseParameters];
  for (int k = 0; k < kStates; ++k) {
    const State s = states[k] = make_state(k);
    Real x[3 * kDof];  // the state itself, so that a reader of the output sees what was evaluated
    for (int j = 0; j < kDof; ++j) {
      x[j] = s.q[j];
      x[kDof + j] = s.qd[j];
      x[2 * kDof + j] = s.qdd[j];
    }
    print("state", k, x, 3 * kDof);
    // Each formulation's tau, from q and from (sin q, cos q).
#define TAU(f)                                                   \
  DYNGEN_FN(puma600_##f##_tau)(s.q, s.qd, s.qdd, tau);           \
  print(#f "_tau", k, tau, kDof);                                \
  DYNGEN_FN(puma600_##f##_tau_sc)(s.s, s.c, s.qd, s.qdd, tau);   \
  print(#f "_tau_sc", k, tau, kDof);
    TAU(lagrange_euler)
    TAU(recursive_lagrange)
    TAU(recursive_lagrange_3x3)
    TAU(newton_euler)
    TAU(improved_newton_euler)
#undef TAU
    DYNGEN_FN(puma600_lagrange_euler_inertia_matrix)(s.q, D);
    print("lagrange_euler_inertia_matrix", k, D, kMat);
    DYNGEN_FN(puma600_lagrange_euler_coriolis_centrifugal)(s.q, s.qd, tau);
    print("lagrange_euler_coriolis_centrifugal", k, tau, kDof);
    DYNGEN_FN(puma600_lagrange_euler_coriolis_matrix)(s.q, s.qd, M);
    print("lagrange_euler_coriolis_matrix", k, M, kMat);
    DYNGEN_FN(puma600_lagrange_euler_gravity)(s.q, tau);
    print("lagrange_euler_gravity", k, tau, kDof);
    // The regressor: Y pi and Y_B pi_B are tau, which the host tests check; here each entry.
    DYNGEN_FN(puma600_regressor)(s.q, s.qd, s.qdd, Y);
    print("regressor", k, Y, kDof * kParameters);
    DYNGEN_FN(puma600_base_regressor)(s.q, s.qd, s.qdd, YB);
    print("base_regressor", k, YB, kDof * kBaseParameters);
    // The runtime-parameter functions, with the file's pi and with the perturbed one; the
    // states' qdd serve as tau for the forward dynamics.
    DYNGEN_FN(puma600_improved_newton_euler_tau_p)(pi, s.q, s.qd, s.qdd, tau);
    print("improved_newton_euler_tau_p", k, tau, kDof);
    DYNGEN_FN(puma600_improved_newton_euler_tau_p)(pi_perturbed, s.q, s.qd, s.qdd, tau);
    print("improved_newton_euler_tau_p.perturbed", k, tau, kDof);
    DYNGEN_FN(puma600_improved_newton_euler_tau_p_sc)(pi_perturbed, s.s, s.c, s.qd, s.qdd, tau);
    print("improved_newton_euler_tau_p_sc.perturbed", k, tau, kDof);
    print_status("forward_dynamics_p.status", k, DYNGEN_FN(puma600_forward_dynamics_p)(pi, s.q, s.qd, s.qdd, tau));
    print("forward_dynamics_p", k, tau, kDof);
    print_status("forward_dynamics_p.status.perturbed", k,
                 DYNGEN_FN(puma600_forward_dynamics_p)(pi_perturbed, s.q, s.qd, s.qdd, tau));
    print("forward_dynamics_p.perturbed", k, tau, kDof);
    // The dynamics family (issue #11), under the prefix p ("" here, "builtin:" for the
    // --trig builtin build).
#define FAMILY(arm, p)                                                                           \
  DYNGEN_FN(arm##_inertia_matrix)(s.q, D);                                                       \
  print(p "inertia_matrix", k, D, kMat);                                                         \
  DYNGEN_FN(arm##_inverse_inertia_matrix)(s.q, M);                                               \
  print(p "inverse_inertia_matrix", k, M, kMat);                                                 \
  DYNGEN_FN(arm##_coriolis_centrifugal)(s.q, s.qd, tau);                                         \
  print(p "coriolis_centrifugal", k, tau, kDof);                                                 \
  DYNGEN_FN(arm##_gravity)(s.q, tau);                                                            \
  print(p "gravity", k, tau, kDof);                                                              \
  DYNGEN_FN(arm##_coriolis_matrix)(s.q, s.qd, M);                                                \
  print(p "coriolis_matrix", k, M, kMat);                                                        \
  print_status(p "forward_dynamics.status", k, DYNGEN_FN(arm##_forward_dynamics)(s.q, s.qd, s.qdd, tau)); \
  print(p "forward_dynamics", k, tau, kDof);                                                     \
  DYNGEN_FN(arm##_inverse_dynamics_derivatives)(s.q, s.qd, s.qdd, M, M2);                        \
  print(p "inverse_dynamics_derivatives.dtau_dq", k, M, kMat);                                   \
  print(p "inverse_dynamics_derivatives.dtau_dqd", k, M2, kMat);                                 \
  print_status(p "forward_dynamics_derivatives.status", k,                                       \
               DYNGEN_FN(arm##_forward_dynamics_derivatives)(s.q, s.qd, s.qdd, M, M2, M3));      \
  print(p "forward_dynamics_derivatives.dqdd_dq", k, M, kMat);                                   \
  print(p "forward_dynamics_derivatives.dqdd_dqd", k, M2, kMat);                                 \
  print(p "forward_dynamics_derivatives.dqdd_dtau", k, M3, kMat);
    FAMILY(puma600, "")
#ifdef DYNGEN_BUILTIN
    puma600_builtin_improved_newton_euler_tau_f(s.q, s.qd, s.qdd, tau);
    print("builtin:improved_newton_euler_tau", k, tau, kDof);
    FAMILY(puma600_builtin, "builtin:")
#endif
#undef FAMILY
  }
#ifdef DYNGEN_FIRMWARE
  // Instructions per call (instructions.hpp): the counter's rate first, on a loop of a known
  // length, then every float function above.
  dyngen_firmware::start_systick();
  const std::uint32_t calibration = dyngen_firmware::calibration_ticks();
  instructions_per_tick =
      static_cast<int>((2.0 * dyngen_firmware::kCalibrationIterations + calibration / 2) / calibration);
  std::printf("# calibration %lu instructions in %lu ticks: %d per tick\n",
              static_cast<unsigned long>(2 * dyngen_firmware::kCalibrationIterations),
              static_cast<unsigned long>(calibration), instructions_per_tick);
  COUNT(puma600_lagrange_euler_tau_f, s.q, s.qd, s.qdd, tau);
  COUNT(puma600_lagrange_euler_tau_sc_f, s.s, s.c, s.qd, s.qdd, tau);
  COUNT(puma600_recursive_lagrange_tau_f, s.q, s.qd, s.qdd, tau);
  COUNT(puma600_recursive_lagrange_tau_sc_f, s.s, s.c, s.qd, s.qdd, tau);
  COUNT(puma600_recursive_lagrange_3x3_tau_f, s.q, s.qd, s.qdd, tau);
  COUNT(puma600_recursive_lagrange_3x3_tau_sc_f, s.s, s.c, s.qd, s.qdd, tau);
  COUNT(puma600_newton_euler_tau_f, s.q, s.qd, s.qdd, tau);
  COUNT(puma600_newton_euler_tau_sc_f, s.s, s.c, s.qd, s.qdd, tau);
  COUNT(puma600_improved_newton_euler_tau_f, s.q, s.qd, s.qdd, tau);
  COUNT(puma600_improved_newton_euler_tau_sc_f, s.s, s.c, s.qd, s.qdd, tau);
  COUNT(puma600_lagrange_euler_inertia_matrix_f, s.q, D);
  COUNT(puma600_lagrange_euler_coriolis_centrifugal_f, s.q, s.qd, tau);
  COUNT(puma600_lagrange_euler_coriolis_matrix_f, s.q, s.qd, M);
  COUNT(puma600_lagrange_euler_gravity_f, s.q, tau);
  COUNT(puma600_regressor_f, s.q, s.qd, s.qdd, Y);
  COUNT(puma600_base_regressor_f, s.q, s.qd, s.qdd, YB);
  COUNT(puma600_base_parameters_f, pi, pi_base);
  COUNT(puma600_improved_newton_euler_tau_p_f, pi, s.q, s.qd, s.qdd, tau);
  COUNT(puma600_improved_newton_euler_tau_p_sc_f, pi, s.s, s.c, s.qd, s.qdd, tau);
  COUNT(puma600_forward_dynamics_p_f, pi, s.q, s.qd, s.qdd, tau);
#define FAMILY(arm)                                                  \
  COUNT(arm##_inertia_matrix_f, s.q, D);                             \
  COUNT(arm##_inverse_inertia_matrix_f, s.q, M);                     \
  COUNT(arm##_coriolis_centrifugal_f, s.q, s.qd, tau);               \
  COUNT(arm##_gravity_f, s.q, tau);                                  \
  COUNT(arm##_coriolis_matrix_f, s.q, s.qd, M);                      \
  COUNT(arm##_forward_dynamics_f, s.q, s.qd, s.qdd, tau);            \
  COUNT(arm##_inverse_dynamics_derivatives_f, s.q, s.qd, s.qdd, M, M2); \
  COUNT(arm##_forward_dynamics_derivatives_f, s.q, s.qd, s.qdd, M, M2, M3);
  FAMILY(puma600)
#ifdef DYNGEN_BUILTIN
  COUNT(puma600_builtin_improved_newton_euler_tau_f, s.q, s.qd, s.qdd, tau);
  FAMILY(puma600_builtin)
#endif
#undef FAMILY
#endif
  // The last line says the run was complete; compare.cpp requires it.
  std::printf("end %d\n", lines);
  return 0;
}
