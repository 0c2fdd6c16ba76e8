// The dynamic parameters of an arm as one vector pi, in which the torques are linear:
//   tau(q, qd, qdd) = Y(q, qd, qdd) pi      (Khalil & Kleinfinger 1987; Atkeson, An & Hollerbach 1986).
// Per link j, kParametersPerLink entries in this order (the order of the generated code's pi[]
// and of the regressor's columns):
//   m, mx, my, mz, Ixx, Ixy, Ixz, Iyy, Iyz, Izz, fv, fc+, fc-, Ia
// m the mass; (mx, my, mz) = m r-bar the first moment; I the inertia about origin j, frame-j
// axes (robot.hpp's barycentric ten); fv viscous friction; fc+ and fc- the Coulomb torques for
// qd > 0 and qd < 0; Ia the reflected rotor inertia (armature).
#pragma once
#include <string>
#include <vector>

#include "dyngen/robot.hpp"

namespace dyngen {

inline constexpr int kParametersPerLink = 14;
inline constexpr int kMaxParameters = kParametersPerLink * kMaxDof;

template <class S>
using ParameterVector = Eigen::Matrix<S, Eigen::Dynamic, 1, Eigen::ColMajor, kMaxParameters, 1>;

/// "m3", "Ixy3", "fc+3", ...: the name of entry k (0-based) of pi.
inline std::string parameter_name(int k) {
  static const char* const names[kParametersPerLink] = {"m",   "mx",  "my",  "mz", "Ixx", "Ixy", "Ixz",
                                                        "Iyy", "Iyz", "Izz", "fv", "fc+", "fc-", "Ia"};
  return names[k % kParametersPerLink] + std::to_string(k / kParametersPerLink + 1);
}

/// pi of a model.
template <class S> ParameterVector<S> parameter_vector(const Model<S>& arm) {
  ParameterVector<S> pi(kParametersPerLink * arm.n);
  for (int j = 1; j <= arm.n; ++j) {
    const Link<S>& L = arm.link(j);
    const Mat3<S>& I = L.I_o;
    const int k = kParametersPerLink * (j - 1);
    pi.template segment<kParametersPerLink>(k) << L.mass, L.first_moment(0), L.first_moment(1), L.first_moment(2),
        I(0, 0), I(0, 1), I(0, 2), I(1, 1), I(1, 2), I(2, 2), L.viscous, L.coulomb_positive, L.coulomb_negative,
        L.armature;
  }
  return pi;
}

/// The model with its kinematics and the dynamic parameters pi.
template <class S> Model<S> with_parameters(Model<S> arm, const ParameterVector<S>& pi) {
  for (int j = 1; j <= arm.n; ++j) {
    Link<S>& L = arm.links[static_cast<std::size_t>(j - 1)];
    const auto p = pi.template segment<kParametersPerLink>(kParametersPerLink * (j - 1));
    L.mass = p(0);
    L.first_moment = Vec3<S>(p(1), p(2), p(3));
    L.I_o << p(4), p(5), p(6),  //
        p(5), p(7), p(8),       //
        p(6), p(8), p(9);
    L.viscous = p(10);
    L.coulomb_positive = p(11);
    L.coulomb_negative = p(12);
    L.armature = p(13);
  }
  return arm;
}

}  // namespace dyngen
