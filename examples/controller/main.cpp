// A user's controller loop: computed-torque control of the PUMA-600 along a trajectory, 1000 ticks
// at 1 kHz, with the torque functions dyngen generated at build time. The controller runs in
// float, as on a motor controller; the simulated arm in double. Prints the tracking error and
// exits non-zero if the torques are not finite or the arm does not follow.
#include <cmath>
#include <cstdio>

#include "puma600_dynamics.h"

namespace {

constexpr int n = PUMA600_DOF;
constexpr double dt = 1e-3;
constexpr int ticks = 1000;
constexpr float kp = 100, kd = 20;  // critically damped error dynamics, 10 rad/s

// The desired motion: every joint swings 0.3 rad about zero, each at its own frequency.
void desired(double t, double q[n], double qd[n], double qdd[n]) {
  for (int i = 0; i < n; ++i) {
    const double w = 1.0 + 0.5 * i, phase = 0.4 * i;
    q[i] = 0.3 * std::sin(w * t + phase);
    qd[i] = 0.3 * w * std::cos(w * t + phase);
    qdd[i] = -0.3 * w * w * std::sin(w * t + phase);
  }
}

// The simulated arm: D(q) qdd = tau - (h + g + b qd), with the generated D (composite rigid body) and the bias
// h + g + b qd as the improved N-E torque at qdd = 0; solved by Cholesky (D is positive definite).
bool forward_dynamics(const double q[n], const double qd[n], const double tau[n], double qdd[n]) {
  double D[n * n], bias[n], L[n * n] = {}, y[n];
  const double zero[n] = {};
  puma600_inertia_matrix(q, D);
  puma600_improved_newton_euler_tau(q, qd, zero, bias);
  for (int j = 0; j < n; ++j)
    for (int i = j; i < n; ++i) {
      double s = D[i * n + j];
      for (int k = 0; k < j; ++k) s -= L[i * n + k] * L[j * n + k];
      if (i == j && !(s > 0)) return false;
      L[i * n + j] = i == j ? std::sqrt(s) : s / L[j * n + j];
    }
  for (int i = 0; i < n; ++i) {
    double s = tau[i] - bias[i];
    for (int k = 0; k < i; ++k) s -= L[i * n + k] * y[k];
    y[i] = s / L[i * n + i];
  }
  for (int i = n - 1; i >= 0; --i) {
    double s = y[i];
    for (int k = i + 1; k < n; ++k) s -= L[k * n + i] * qdd[k];
    qdd[i] = s / L[i * n + i];
  }
  return true;
}

double max_error(const double a[n], const double b[n]) {
  double m = 0;
  for (int i = 0; i < n; ++i) m = std::fmax(m, std::fabs(a[i] - b[i]));
  return m;
}

}  // namespace

int main() {
  double q[n], qd[n], q_d[n], qd_d[n], qdd_d[n], qdd[n], tau[n];
  desired(0, q_d, qd_d, qdd_d);
  for (int i = 0; i < n; ++i) {
    q[i] = q_d[i] + 0.05;  // start 0.05 rad off the path, at rest
    qd[i] = 0;
  }
  const double start_error = max_error(q, q_d);
  double max_tau = 0;
  for (int k = 0; k < ticks; ++k) {
    desired(k * dt, q_d, qd_d, qdd_d);
    // Computed torque: tau = D(q) (qdd_d + Kp e + Kd ed) + h(q, qd) + g(q) + b qd is the inverse
    // dynamics at qdd_ref = qdd_d + Kp e + Kd ed, so one call of the generated improved N-E
    // (its float twin, _f) computes it, without forming D, h and g.
    float qf[n], qdf[n], qdd_ref[n], tauf[n];
    for (int i = 0; i < n; ++i) {
      qf[i] = static_cast<float>(q[i]);
      qdf[i] = static_cast<float>(qd[i]);
      const float e = static_cast<float>(q_d[i] - q[i]), ed = static_cast<float>(qd_d[i] - qd[i]);
      qdd_ref[i] = static_cast<float>(qdd_d[i]) + kp * e + kd * ed;
    }
    puma600_improved_newton_euler_tau_f(qf, qdf, qdd_ref, tauf);
    for (int i = 0; i < n; ++i) {
      if (!std::isfinite(tauf[i])) {
        std::fprintf(stderr, "tick %d: tau[%d] = %g is not finite\n", k, i, static_cast<double>(tauf[i]));
        return 1;
      }
      tau[i] = tauf[i];
      max_tau = std::fmax(max_tau, std::fabs(tau[i]));
    }
    // The arm moves for one tick, its acceleration taken as constant over the tick.
    if (!forward_dynamics(q, qd, tau, qdd)) {
      std::fprintf(stderr, "tick %d: the inertia matrix is not positive definite\n", k);
      return 1;
    }
    for (int i = 0; i < n; ++i) {
      q[i] += qd[i] * dt + 0.5 * qdd[i] * dt * dt;
      qd[i] += qdd[i] * dt;
    }
  }
  desired(ticks * dt, q_d, qd_d, qdd_d);
  const double end_error = max_error(q, q_d);
  std::printf("puma600 computed-torque control, %d ticks of %g s: max |q_d - q| %.3g rad at the start, "
              "%.3g rad at the end; max |tau| %.1f N m\n",
              ticks, dt, start_error, end_error, max_tau);
  if (!(end_error < 1e-3)) {
    std::fprintf(stderr, "the arm did not follow the trajectory\n");
    return 1;
  }
  return 0;
}
