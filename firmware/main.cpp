// The PUMA-600 torque functions on a few fixed states, one line per function and state:
//   <function> <state> <value> <value> ...
// Built twice from this one file, so the states cannot diverge:
//   - for the Cortex-M4F (DYNGEN_FIRMWARE defined): the float twins, puma600_*_f, printed
//     with %.9g (enough to round-trip a float), out through semihosting;
//   - for the host: the double functions, printed with %.17g; this is the reference.
// compare.cpp then checks one against the other.
#include <cstdint>
#include <cstdio>

#include "puma600_dynamics.h"

#ifdef DYNGEN_FIRMWARE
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

struct State {
  Real q[kDof], qd[kDof], qdd[kDof];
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
  }
  return s;
}

// newlib's printf takes float only as double: the varargs promotion does that, explicitly here.
void print(const char *name, int state, const Real *v, int n) {
  std::printf("%s %d", name, state);
  for (int i = 0; i < n; ++i) std::printf(kFormat, static_cast<double>(v[i]));
  std::printf("\n");
}

}  // namespace

int main() {
  std::printf("# dyngen puma600 %s\n", sizeof(Real) == 4 ? "float, Cortex-M4F" : "double, host");
  int lines = 0;
  for (int k = 0; k < kStates; ++k) {
    const State s = make_state(k);
    Real x[3 * kDof];  // the state itself, so that a reader of the output sees what was evaluated
    for (int j = 0; j < kDof; ++j) {
      x[j] = s.q[j];
      x[kDof + j] = s.qd[j];
      x[2 * kDof + j] = s.qdd[j];
    }
    print("state", k, x, 3 * kDof);
    Real tau[kDof], D[kDof * kDof], h[kDof], g[kDof];
    DYNGEN_FN(puma600_lagrange_euler_tau)(s.q, s.qd, s.qdd, tau);
    print("lagrange_euler", k, tau, kDof);
    DYNGEN_FN(puma600_recursive_lagrange_tau)(s.q, s.qd, s.qdd, tau);
    print("recursive_lagrange", k, tau, kDof);
    DYNGEN_FN(puma600_recursive_lagrange_3x3_tau)(s.q, s.qd, s.qdd, tau);
    print("recursive_lagrange_3x3", k, tau, kDof);
    DYNGEN_FN(puma600_newton_euler_tau)(s.q, s.qd, s.qdd, tau);
    print("newton_euler", k, tau, kDof);
    DYNGEN_FN(puma600_improved_newton_euler_tau)(s.q, s.qd, s.qdd, tau);
    print("improved_newton_euler", k, tau, kDof);
    DYNGEN_FN(puma600_lagrange_euler_inertia_matrix)(s.q, D);
    print("lagrange_euler_inertia_matrix", k, D, kDof * kDof);
    DYNGEN_FN(puma600_lagrange_euler_coriolis_centrifugal)(s.q, s.qd, h);
    print("lagrange_euler_coriolis_centrifugal", k, h, kDof);
    DYNGEN_FN(puma600_lagrange_euler_gravity)(s.q, g);
    print("lagrange_euler_gravity", k, g, kDof);
    // The dynamics family (issue #11); the states' qdd serve as tau for the forward dynamics.
    Real M[kDof * kDof], M2[kDof * kDof], M3[kDof * kDof];
    DYNGEN_FN(puma600_inertia_matrix)(s.q, D);
    print("inertia_matrix", k, D, kDof * kDof);
    DYNGEN_FN(puma600_inverse_inertia_matrix)(s.q, M);
    print("inverse_inertia_matrix", k, M, kDof * kDof);
    DYNGEN_FN(puma600_coriolis_centrifugal)(s.q, s.qd, h);
    print("coriolis_centrifugal", k, h, kDof);
    DYNGEN_FN(puma600_gravity)(s.q, g);
    print("gravity", k, g, kDof);
    DYNGEN_FN(puma600_coriolis_matrix)(s.q, s.qd, M);
    print("coriolis_matrix", k, M, kDof * kDof);
    Real status[1];
    status[0] = static_cast<Real>(DYNGEN_FN(puma600_forward_dynamics)(s.q, s.qd, s.qdd, tau));
    print("forward_dynamics", k, tau, kDof);
    print("forward_dynamics_status", k, status, 1);
    DYNGEN_FN(puma600_inverse_dynamics_derivatives)(s.q, s.qd, s.qdd, M, M2);
    print("dtau_dq", k, M, kDof * kDof);
    print("dtau_dqd", k, M2, kDof * kDof);
    status[0] = static_cast<Real>(DYNGEN_FN(puma600_forward_dynamics_derivatives)(s.q, s.qd, s.qdd, M, M2, M3));
    print("dqdd_dq", k, M, kDof * kDof);
    print("dqdd_dqd", k, M2, kDof * kDof);
    print("dqdd_dtau", k, M3, kDof * kDof);
    print("forward_dynamics_derivatives_status", k, status, 1);
    lines += 22;
  }
  // The last line says the run was complete; compare.cpp requires it.
  std::printf("end %d\n", lines);
  return 0;
}
