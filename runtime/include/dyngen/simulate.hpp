// Simulation (issue #6): the forward dynamics integrated in time by the classical fourth-order
// Runge-Kutta method at a fixed step, for dyngen simulate and the energy test. Host tooling, not
// firmware: the trajectory is returned in a std::vector.
#pragma once
#include <functional>
#include <vector>

#include "dyngen/forward_dynamics.hpp"

namespace dyngen {

struct SimulationSample {
  double t = 0;
  JointVector<double> q, qd;
  double energy = 0;  // K + P (forward_dynamics.hpp)
};

/// tau as a function of time and state; constant torques are the usual case.
using TorqueLaw = std::function<JointVector<double>(double t, const JointVector<double>& q, const JointVector<double>& qd)>;

/// steps of dt from (q0, qd0); a sample every `every` steps, the first and the last included.
inline std::vector<SimulationSample> simulate(const Model<double>& arm, const JointVector<double>& q0,
                                              const JointVector<double>& qd0, const TorqueLaw& tau, double dt, long steps,
                                              long every = 1) {
  auto qdd_of = [&](double t, const JointVector<double>& q, const JointVector<double>& qd) {
    return forward_dynamics(arm, q, qd, tau(t, q, qd));
  };
  std::vector<SimulationSample> out;
  JointVector<double> q = q0, qd = qd0;
  auto record = [&](long k) { out.push_back({static_cast<double>(k) * dt, q, qd, mechanical_energy(arm, q, qd)}); };
  record(0);
  for (long k = 0; k < steps; ++k) {
    const double t = static_cast<double>(k) * dt;
    // y = (q, qd), y' = (qd, qdd): the four stages of RK4.
    const JointVector<double> a1 = qdd_of(t, q, qd);
    const JointVector<double> v2 = qd + 0.5 * dt * a1;
    const JointVector<double> a2 = qdd_of(t + 0.5 * dt, q + 0.5 * dt * qd, v2);
    const JointVector<double> v3 = qd + 0.5 * dt * a2;
    const JointVector<double> a3 = qdd_of(t + 0.5 * dt, q + 0.5 * dt * v2, v3);
    const JointVector<double> v4 = qd + dt * a3;
    const JointVector<double> a4 = qdd_of(t + dt, q + dt * v3, v4);
    q += dt / 6 * (qd + 2 * v2 + 2 * v3 + v4);
    qd += dt / 6 * (a1 + 2 * a2 + 2 * a3 + a4);
    if ((k + 1) % every == 0 || k + 1 == steps) record(k + 1);
  }
  return out;
}

}  // namespace dyngen
