// The velocity and gravity terms of tau = D(q) qdd + h(q, qd) + g(q) + friction, each by the
// improved Newton-Euler (seed paper section V) with the other terms switched off: Walker & Orin
// (1982), method 1. h at qdd = 0 without gravity, g at rest: each costs less than tau itself,
// where Lagrange-Euler's h (II-4) is O(n^4) (lagrange_euler.hpp keeps it as the paper's).
#pragma once
#include "dyngen/improved_newton_euler.hpp"

namespace dyngen {

/// The same arm without friction and rotor inertia: the rigid bodies alone.
template <class S> Model<S> rigid_bodies(Model<S> arm) {
  for (Link<S>& L : arm.links) L.viscous = L.armature = L.coulomb_positive = L.coulomb_negative = S(0);
  return arm;
}

/// h(q, qd): Coriolis and centrifugal torques of the rigid bodies; no gravity, no friction.
template <class S>
JointVector<S> coriolis_centrifugal_newton_euler(const Model<S>& arm, const JointVector<S>& q, const JointVector<S>& qd) {
  Model<S> m = rigid_bodies(arm);
  m.gravity = Vec3<S>::Zero();
  return improved_newton_euler(m, q, qd, JointVector<S>(JointVector<S>::Zero(arm.n)));
}

/// g(q): the torques that hold the arm at rest against gravity.
template <class S> JointVector<S> gravity_newton_euler(const Model<S>& arm, const JointVector<S>& q) {
  const JointVector<S> zero = JointVector<S>::Zero(arm.n);
  return improved_newton_euler(rigid_bodies(arm), q, zero, zero);
}

// Compiled once for double, in the runtime library (runtime/src/family.cpp).
extern template JointVector<double> coriolis_centrifugal_newton_euler<double>(const Model<double>&,
                                                                              const JointVector<double>&,
                                                                              const JointVector<double>&);
extern template JointVector<double> gravity_newton_euler<double>(const Model<double>&,
                                                                 const JointVector<double>&);

}  // namespace dyngen
