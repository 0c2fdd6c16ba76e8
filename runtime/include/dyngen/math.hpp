// The few operations a formulation needs, on any scalar: double (the interpreted runtime),
// the generator's symbolic scalar, or the operation counter. Nothing here branches on the scalar.
#pragma once
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cmath>

namespace dyngen {

/// Largest number of joints an arm may have. Joint-space vectors have this as a fixed
/// capacity, so no formulation ever allocates.
inline constexpr int kMaxDof = 10;

template <class S> using Vec3 = Eigen::Matrix<S, 3, 1>;
template <class S> using Vec4 = Eigen::Matrix<S, 4, 1>;
template <class S> using Mat3 = Eigen::Matrix<S, 3, 3>;
template <class S> using Mat4 = Eigen::Matrix<S, 4, 4>;
template <class S> using JointVector = Eigen::Matrix<S, Eigen::Dynamic, 1, Eigen::ColMajor, kMaxDof, 1>;
template <class S>
using JointMatrix = Eigen::Matrix<S, Eigen::Dynamic, Eigen::Dynamic, Eigen::ColMajor, kMaxDof, kMaxDof>;

/// How a number from the robot file becomes a scalar. The generator specializes this to
/// build exact rationals, so that constants fold exactly and are rounded once, when emitted.
template <class S> struct ScalarTraits {
  static S constant(double v) { return S(v); }
};
template <class S> S constant(double v) { return ScalarTraits<S>::constant(v); }

/// Coulomb friction by the sign of the joint velocity. The generator's scalar specializes it to a
/// named input computed by a comparison in the emitted code (symbolic.hpp).
template <class S> struct CoulombFriction {
  static S of(const S& qd, const S& positive, const S& negative) {
    return qd > S(0) ? positive : (qd < S(0) ? negative : S(0));
  }
};

/// Marks where a pass starts its work on link i. Numbers ignore it; the generator's scalar
/// records it, so that generated code carries one banner per link, as its source does.
template <class S> struct LinkMarker {
  static void mark(int /*link*/, const char* /*pass*/) {}
};
template <class S> void begin_link(int link, const char* pass) { LinkMarker<S>::mark(link, pass); }

/// sin and cos of one joint variable, computed together.
template <class S> struct SinCos {
  S s, c;
};
template <class S> SinCos<S> sin_cos(const S& q) {
  using std::cos;
  using std::sin;
  return {sin(q), cos(q)};
}
template <> inline SinCos<double> sin_cos(const double& q) {
  SinCos<double> r;
  ::sincos(q, &r.s, &r.c);
  return r;
}

/// Exact sine and cosine of an angle in degrees: multiples of 90 deg give exactly 0 and +-1,
/// never 6.1e-17, so that a twist of 90 deg folds to a permutation in every formulation.
double sin_deg(double degrees);
double cos_deg(double degrees);

/// Rotation about z by the angle whose sine and cosine are given.
template <class S> Mat3<S> rot_z(const S& s, const S& c) {
  Mat3<S> R;
  R << c, -s, S(0), s, c, S(0), S(0), S(0), S(1);
  return R;
}
/// Rotation about x by the angle whose sine and cosine are given.
template <class S> Mat3<S> rot_x(const S& s, const S& c) {
  Mat3<S> R;
  R << S(1), S(0), S(0), S(0), c, -s, S(0), s, c;
  return R;
}

/// The skew-symmetric matrix of a: skew(a) b = a x b.
template <class S> Mat3<S> skew(const Vec3<S>& a) {
  Mat3<S> X;
  X << S(0), -a(2), a(1), a(2), S(0), -a(0), -a(1), a(0), S(0);
  return X;
}

/// Homogeneous 4x4 transform from a rotation and a translation.
template <class S> Mat4<S> homogeneous(const Mat3<S>& R, const Vec3<S>& p) {
  Mat4<S> A = Mat4<S>::Zero();
  A.template topLeftCorner<3, 3>() = R;
  A.template topRightCorner<3, 1>() = p;
  A(3, 3) = S(1);
  return A;
}

/// Homogeneous point (x, y, z, 1) or direction (x, y, z, 0).
template <class S> Vec4<S> homogeneous_point(const Vec3<S>& p) {
  return Vec4<S>(p(0), p(1), p(2), S(1));
}
template <class S> Vec4<S> homogeneous_direction(const Vec3<S>& v) {
  return Vec4<S>(v(0), v(1), v(2), S(0));
}

}  // namespace dyngen
