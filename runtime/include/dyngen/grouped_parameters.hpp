// Grouped inertial parameters: the same torques from fewer nonzero parameters.
//
// Khalil & Kleinfinger (1987) and Gautier & Khalil (1990) group inertial parameters: a body that
// is symmetric about joint i's axis and has no inertia about it moves the same whether it is
// fixed to link i or to link i-1, so its share of link i's parameters can be handed down.
// Customized models (the published PUMA counts among them) compute with the grouped set, in
// which many parameters are exactly 0. Here, in frame i' (link i's frame before C_i, whose z is
// joint i's axis and whose origin lies on it), link i hands down
//   revolute joint:  (m, (0, 0, MZ), diag(YY, YY, 0)) — its mass, first moment along the axis
//                    and the YY part of its inertia (Khalil's general rule: M, MZ, YY -> 0,
//                    XXR = XX - YY);
//   prismatic joint: (0, 0, J) — its whole inertia, since the link does not turn relative to
//                    link i-1.
// Link 1 hands its share to the fixed base, where it does nothing; of the rest of a revolute
// link 1 only the inertia about the axis matters (and the first moment across it, if gravity is
// not along the axis), of a prismatic link 1 only the mass.
// The kinetic and potential energy, and so D(q), h, G(q) and tau, are unchanged exactly: a test
// compares every formulation on the grouped and the original parameters. Forces and moments
// between links are not, so the grouped model is for torques only. Computed in S, so that the
// generator's symbolic scalar keeps it exact.
#pragma once
#include <type_traits>

#include "dyngen/robot.hpp"

namespace dyngen {

namespace detail {
/// A body's ten parameters (mass, first moment, inertia about the origin).
template <class S> struct Inertial {
  S mass;
  Vec3<S> h;
  Mat3<S> I_o;
};

/// The same body seen from a frame in which its points are x' = R x + p.
template <class S> Inertial<S> moved(const Inertial<S>& b, const Mat3<S>& R, const Vec3<S>& p) {
  const Vec3<S> Rh = R * b.h;
  const Mat3<S> P = skew(p), H = skew(Rh);
  return {b.mass, Rh + b.mass * p, R * b.I_o * R.transpose() - H * P - P * H - b.mass * (P * P)};
}

/// Whether frame i' and back is an exact round trip. In floating point its rounding is harmless.
/// In the generator's exact arithmetic a rotation built from rounded cosines (a URDF's rpy, a
/// twist of 30 deg) is orthogonal only to 1e-17, and grouping through it would leave residues of
/// that size where it should leave zeros: such a link is not grouped.
template <class S> bool exactly_orthogonal(const Mat3<S>& R) {
  if constexpr (std::is_floating_point_v<S>) {
    return true;
  } else {
    const Mat3<S> E = R.transpose() * R;
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c)
        if (E(r, c) != S(r == c ? 1 : 0)) return false;
    return true;
  }
}
}  // namespace detail

/// arm with its inertial parameters grouped (see above); friction and rotor inertia are kept as they are.
template <class S> Model<S> group_inertial_parameters(Model<S> arm) {
  using detail::Inertial;
  using detail::exactly_orthogonal;
  using detail::moved;
  Inertial<S> handed_down{S(0), Vec3<S>::Zero(), Mat3<S>::Zero()};  // from link i+1, in frame i
  for (int i = arm.n; i >= 1; --i) {
    Link<S>& L = arm.links[static_cast<std::size_t>(i - 1)];
    Inertial<S> own{L.mass + handed_down.mass, L.first_moment + handed_down.h, L.I_o + handed_down.I_o};
    if (!exactly_orthogonal(L.R_C)) {  // keep link i as it is; what it was handed stays with it
      L.mass = own.mass;
      L.first_moment = own.h;
      L.I_o = own.I_o;
      handed_down = {S(0), Vec3<S>::Zero(), Mat3<S>::Zero()};
      continue;
    }
    Inertial<S> b = moved(own, L.R_C, L.p_C);  // in frame i'
    Inertial<S> share{S(0), Vec3<S>::Zero(), Mat3<S>::Zero()};
    if (L.revolute()) {
      share.mass = b.mass;
      share.h(2) = b.h(2);
      share.I_o(0, 0) = share.I_o(1, 1) = b.I_o(1, 1);
    } else {
      share.I_o = b.I_o;
    }
    b = {b.mass - share.mass, b.h - share.h, b.I_o - share.I_o};
    if (i == 1) {
      const bool gravity_along_axis = arm.gravity(0) == S(0) && arm.gravity(1) == S(0);
      if (L.revolute()) {
        const S I_zz = b.I_o(2, 2);
        b.I_o = Mat3<S>::Zero();
        b.I_o(2, 2) = I_zz;
        if (gravity_along_axis) b.h = Vec3<S>::Zero();
      } else {
        b.h = Vec3<S>::Zero();
      }
    }
    const Mat3<S> Rt = L.R_C.transpose();
    const Inertial<S> back = moved(b, Rt, Vec3<S>(-(Rt * L.p_C)));  // frame i' to frame i
    L.mass = back.mass;
    L.first_moment = back.h;
    L.I_o = back.I_o;
    handed_down = share;  // in frame i-1: the share is unchanged by joint i's motion
  }
  return arm;
}

}  // namespace dyngen
