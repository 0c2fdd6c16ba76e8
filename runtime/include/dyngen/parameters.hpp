// The dynamic parameters of an arm as one vector pi, in which the torques are linear:
//   tau(q, qd, qdd) = Y(q, qd, qdd) pi      (Khalil & Kleinfinger 1987; Atkeson, An & Hollerbach 1986).
// Per link j, kParametersPerLink entries in this order (the order of the generated code's pi[]
// and of the regressor's columns):
//   m, mx, my, mz, Ixx, Ixy, Iyy, Ixz, Iyz, Izz, fv, fc+, fc-, Ia
// The first ten are Pinocchio's order (Inertia::toDynamicParameters), so that a pi moves between
// the two without reordering. m the mass; (mx, my, mz) = m r-bar the first moment; I the inertia
// tensor about origin j in frame-j axes (robot.hpp's barycentric ten): Ixy is the tensor's
// element (x, y), -sum m x y, the sign of URDF's <inertia ixy> and of Pinocchio, not the product
// of inertia +sum m x y. fv viscous friction; fc+ and fc- the Coulomb torques for qd > 0 and
// qd < 0; Ia the reflected rotor inertia (armature).
#pragma once
#include <string>
#include <vector>

#include "dyngen/robot.hpp"

namespace dyngen {

inline constexpr int kParametersPerLink = 14;

/// The position of each parameter within a link's kParametersPerLink entries.
enum ParameterIndex : int { kMass, kMx, kMy, kMz, kIxx, kIxy, kIyy, kIxz, kIyz, kIzz, kViscous, kCoulombPositive,
                            kCoulombNegative, kArmature };

/// The order in which the base parameters' search (base_parameters.hpp, step 3, and
/// generator/exact_base_parameters.cpp, which must find the same base set) visits a link's
/// columns: second moments before first moments and the mass, as in Khalil's grouping rules.
inline constexpr int kBaseParameterPriority[kParametersPerLink] = {
    kIxx, kIxy, kIxz, kIyz, kIzz, kMx, kMy, kIyy, kMz, kMass, kArmature, kViscous, kCoulombPositive, kCoulombNegative};
inline constexpr int kMaxParameters = kParametersPerLink * kMaxDof;

template <class S>
using ParameterVector = Eigen::Matrix<S, Eigen::Dynamic, 1, Eigen::ColMajor, kMaxParameters, 1>;

/// "m3", "Ixy3", "fc+3", ...: the name of entry k (0-based) of pi.
inline std::string parameter_name(int k) {
  static const char* const names[kParametersPerLink] = {"m",   "mx",  "my",  "mz", "Ixx", "Ixy", "Iyy",
                                                        "Ixz", "Iyz", "Izz", "fv", "fc+", "fc-", "Ia"};
  return names[k % kParametersPerLink] + std::to_string(k / kParametersPerLink + 1);
}

/// pi of a model.
template <class S> ParameterVector<S> parameter_vector(const Model<S>& arm) {
  ParameterVector<S> pi(kParametersPerLink * arm.n);
  for (int j = 1; j <= arm.n; ++j) {
    const Link<S>& L = arm.link(j);
    const Mat3<S>& I = L.I_o;
    const int k = kParametersPerLink * (j - 1);
    pi(k + kMass) = L.mass;
    pi(k + kMx) = L.first_moment(0);
    pi(k + kMy) = L.first_moment(1);
    pi(k + kMz) = L.first_moment(2);
    pi(k + kIxx) = I(0, 0);
    pi(k + kIxy) = I(0, 1);
    pi(k + kIyy) = I(1, 1);
    pi(k + kIxz) = I(0, 2);
    pi(k + kIyz) = I(1, 2);
    pi(k + kIzz) = I(2, 2);
    pi(k + kViscous) = L.viscous;
    pi(k + kCoulombPositive) = L.coulomb_positive;
    pi(k + kCoulombNegative) = L.coulomb_negative;
    pi(k + kArmature) = L.armature;
  }
  return pi;
}

/// The model with its kinematics and the dynamic parameters pi.
template <class S> Model<S> with_parameters(Model<S> arm, const ParameterVector<S>& pi) {
  for (int j = 1; j <= arm.n; ++j) {
    Link<S>& L = arm.links[static_cast<std::size_t>(j - 1)];
    const auto p = pi.template segment<kParametersPerLink>(kParametersPerLink * (j - 1));
    L.mass = p(kMass);
    L.first_moment = Vec3<S>(p(kMx), p(kMy), p(kMz));
    L.I_o << p(kIxx), p(kIxy), p(kIxz),  //
        p(kIxy), p(kIyy), p(kIyz),       //
        p(kIxz), p(kIyz), p(kIzz);
    L.viscous = p(kViscous);
    L.coulomb_positive = p(kCoulombPositive);
    L.coulomb_negative = p(kCoulombNegative);
    L.armature = p(kArmature);
  }
  return arm;
}

}  // namespace dyngen
