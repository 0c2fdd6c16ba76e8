// A serial arm, as read from a robot file and as the formulations see it.
//
// Every formulation works on one representation, the paper's (standard DH, Paul 1981):
// link i's transform is a motion of joint i about the local z axis followed by a constant
// transform,  {i-1}A_i(q_i) = M_i(q_i) * C_i,  with M_i = Rot(z, q_i) or Trans(z, q_i).
// The paper's Q_i then applies unchanged (dA/dq = Q A), and frame i sits at the distal end
// of link i, so p*_i (origin i-1 to origin i, seen from frame i) is constant for revolute
// joints. Modified DH (Craig 1986) maps onto it by a constant base transform and by moving
// each link's inertial data from Craig's frame into the distal frame (build_model). A URDF
// chain (urdf_file.hpp) is given directly as the C_i and a base rotation, its inertial data
// already moved into frame i (Convention::transforms).
#pragma once
#include <array>
#include <string>
#include <vector>

#include "dyngen/math.hpp"

namespace dyngen {

enum class JointType { revolute, prismatic };
enum class Convention {
  standard,   // Paul's DH rows, as in the paper
  modified,   // Craig's DH rows
  transforms  // no DH rows: each link's C_i given directly (URDF); not a robot-file value
};

/// One row of the robot file, exactly as written (angles in degrees, SI units).
struct LinkDescription {
  JointType joint = JointType::revolute;
  double alpha_deg = 0, a = 0, d = 0, theta_deg = 0;
  double mass = 0;
  std::array<double, 3> com{};
  std::array<double, 6> inertia{};  // Ixx Iyy Izz Ixy Ixz Iyz about the COM, link-frame axes
  double viscous = 0;
  double armature = 0;                  // reflected rotor inertia: tau += armature qdd
  std::array<double, 2> coulomb{};      // [positive, negative]: tau += positive if qd > 0, negative if qd < 0
  // Convention::transforms only: C_i = (R_C row-major, p_C), and com and inertia in frame i.
  std::array<double, 9> R_C{1, 0, 0, 0, 1, 0, 0, 0, 1};
  std::array<double, 3> p_C{};
  std::string joint_name;  // the URDF joint, for messages; empty for robot files
};

/// A robot file, validated.
struct RobotDescription {
  std::string name;
  Convention convention = Convention::standard;
  std::array<double, 3> gravity{0, 0, -9.80665};
  std::array<double, 9> base_rotation{1, 0, 0, 0, 1, 0, 0, 0, 1};  // transforms only: frame 0 in the base frame
  std::vector<LinkDescription> links;
  std::string source;  // path it was read from, for messages and provenance
  std::string urdf_base, urdf_tip;  // URDF: the links the chain runs between; empty for robot files
  int dof() const { return static_cast<int>(links.size()); }
};

/// Link i as the formulations see it: {i-1}A_i = M_i(q_i) * C_i, C_i = (R_C, p_C).
template <class S> struct Link {
  JointType joint = JointType::revolute;
  Mat3<S> R_C = Mat3<S>::Identity();  // rotation of C_i
  Vec3<S> p_C = Vec3<S>::Zero();      // translation of C_i, in the frame after the motion
  // The inertial parameters, linear in the torques (the "barycentric" ten, Khalil & Kleinfinger
  // 1987): with them a link may have no mass and still a first moment, as grouped parameters do
  // (grouped_parameters.hpp).
  S mass = S(0);                                 // m_i
  Vec3<S> first_moment = Vec3<S>::Zero();        // m_i r-bar_i, r-bar_i the centre of mass in frame i
  Mat3<S> I_o = Mat3<S>::Zero();                 // inertia about origin i, frame-i axes
  S viscous = S(0);                              // b_i
  S armature = S(0);                             // reflected rotor inertia (enters D(q) on the diagonal)
  S coulomb_positive = S(0), coulomb_negative = S(0);  // Coulomb friction torque for qd > 0, qd < 0

  bool revolute() const { return joint == JointType::revolute; }

  /// The joint's friction, beside the rigid-body torque: b_i qd + Coulomb (zero at qd = 0).
  S friction(const S& qd) const {
    S t = viscous * qd;
    if (coulomb_positive != S(0) || coulomb_negative != S(0))
      t += CoulombFriction<S>::of(qd, coulomb_positive, coulomb_negative);
    return t;
  }

  /// {i-1}R_i: the rotation of link i's transform.
  Mat3<S> rotation(const SinCos<S>& q) const {
    return revolute() ? Mat3<S>(rot_z(q.s, q.c) * R_C) : R_C;
  }
  /// {i-1}p_i: origin of frame i in frame i-1.
  Vec3<S> translation(const S& q, const SinCos<S>& sc) const {
    if (revolute()) return rot_z(sc.s, sc.c) * p_C;
    return p_C + Vec3<S>(S(0), S(0), q);
  }
  /// p*_i: origin i-1 to origin i, in frame i (paper section V, with d_i = q_i if prismatic).
  Vec3<S> p_star(const S& q) const {
    if (revolute()) return R_C.transpose() * p_C;
    return R_C.transpose() * (p_C + Vec3<S>(S(0), S(0), q));
  }
  /// (m_i r-bar_i, m_i): the first moment as a homogeneous 4-vector, the last column of J_i.
  Vec4<S> homogeneous_first_moment() const {
    Vec4<S> h;
    h << first_moment, mass;
    return h;
  }
  /// {i-1}A_i as a homogeneous transform.
  Mat4<S> transform(const S& q, const SinCos<S>& sc) const {
    return homogeneous(rotation(sc), translation(q, sc));
  }
  /// J_i = integral of r r^T dm over link i, r homogeneous in frame i (paper II-2).
  Mat4<S> pseudo_inertia() const {
    const Mat3<S> second_moment = S(0.5) * I_o.trace() * Mat3<S>::Identity() - I_o;
    Mat4<S> J;
    J.template topLeftCorner<3, 3>() = second_moment;
    J.template topRightCorner<3, 1>() = first_moment;
    J.template bottomLeftCorner<1, 3>() = first_moment.transpose();
    J(3, 3) = mass;
    return J;
  }
};

/// The arm as the formulations see it, with scalars of type S.
template <class S> struct Model {
  std::string name;
  int n = 0;
  std::array<Link<S>, kMaxDof> links{};
  Vec3<S> gravity = Vec3<S>::Zero();  // in frame 0, the frame joint 1 moves in
  const Link<S>& link(int i) const { return links[static_cast<std::size_t>(i - 1)]; }  // 1-based, as the paper
};

namespace detail {
template <class S> struct Frame {
  Mat3<S> R = Mat3<S>::Identity();
  Vec3<S> p = Vec3<S>::Zero();
  Frame operator*(const Frame& o) const { return {R * o.R, R * o.p + p}; }
};
template <class S> Frame<S> rot_z_deg(double deg) {
  return {rot_z(constant<S>(sin_deg(deg)), constant<S>(cos_deg(deg))), Vec3<S>::Zero()};
}
template <class S> Frame<S> rot_x_deg(double deg) {
  return {rot_x(constant<S>(sin_deg(deg)), constant<S>(cos_deg(deg))), Vec3<S>::Zero()};
}
template <class S> Frame<S> trans(double x, double y, double z) {
  return {Mat3<S>::Identity(), Vec3<S>(constant<S>(x), constant<S>(y), constant<S>(z))};
}
}  // namespace detail

/// The formulations' model of a robot file. Every number goes through constant<S>() once, and
/// the conversion is done in S, so that a symbolic S keeps it exact.
template <class S> Model<S> build_model(const RobotDescription& robot) {
  using detail::Frame;
  using detail::rot_x_deg;
  using detail::rot_z_deg;
  using detail::trans;
  Model<S> m;
  m.name = robot.name;
  m.n = robot.dof();
  Vec3<S> g(constant<S>(robot.gravity[0]), constant<S>(robot.gravity[1]), constant<S>(robot.gravity[2]));
  Mat3<S> R_base = Mat3<S>::Identity();
  for (int i = 0; i < m.n; ++i) {
    const LinkDescription& row = robot.links[static_cast<std::size_t>(i)];
    Link<S>& L = m.links[static_cast<std::size_t>(i)];
    L.joint = row.joint;
    // The joint's constant offset commutes with its motion: Rot(z, q + theta) Trans(z, d).
    const Frame<S> offset = rot_z_deg<S>(row.theta_deg) * trans<S>(0, 0, row.d);
    Frame<S> C;           // C_i
    Frame<S> file_frame;  // the frame the file's com and inertia are given in, seen from frame i
    if (robot.convention == Convention::transforms) {
      C.R << constant<S>(row.R_C[0]), constant<S>(row.R_C[1]), constant<S>(row.R_C[2]),  //
          constant<S>(row.R_C[3]), constant<S>(row.R_C[4]), constant<S>(row.R_C[5]),     //
          constant<S>(row.R_C[6]), constant<S>(row.R_C[7]), constant<S>(row.R_C[8]);
      C.p = Vec3<S>(constant<S>(row.p_C[0]), constant<S>(row.p_C[1]), constant<S>(row.p_C[2]));
      if (i == 0) {
        const auto& b = robot.base_rotation;
        R_base << constant<S>(b[0]), constant<S>(b[1]), constant<S>(b[2]), constant<S>(b[3]), constant<S>(b[4]),
            constant<S>(b[5]), constant<S>(b[6]), constant<S>(b[7]), constant<S>(b[8]);
      }
    } else if (robot.convention == Convention::standard) {
      C = offset * trans<S>(row.a, 0, 0) * rot_x_deg<S>(row.alpha_deg);  // Paul: Rz Tz Tx Rx
    } else {
      // Craig: {i-1}T_i = Rx(alpha_{i-1}) Tx(a_{i-1}) Rz(theta_i) Tz(d_i). Row 1's twist and length
      // become the base transform; row i+1's become part of C_i.
      if (i == 0) R_base = rot_x_deg<S>(row.alpha_deg).R;
      Frame<S> next;
      if (i + 1 < m.n) {
        const LinkDescription& nr = robot.links[static_cast<std::size_t>(i + 1)];
        next = rot_x_deg<S>(nr.alpha_deg) * trans<S>(nr.a, 0, 0);
      }
      C = offset * next;
      file_frame = {next.R.transpose(), -(next.R.transpose() * next.p)};  // next^-1
    }
    L.R_C = C.R;
    L.p_C = C.p;
    L.mass = constant<S>(row.mass);
    const Vec3<S> com(constant<S>(row.com[0]), constant<S>(row.com[1]), constant<S>(row.com[2]));
    const auto& t = row.inertia;
    Mat3<S> I;
    I << constant<S>(t[0]), constant<S>(t[3]), constant<S>(t[4]),  //
        constant<S>(t[3]), constant<S>(t[1]), constant<S>(t[5]),   //
        constant<S>(t[4]), constant<S>(t[5]), constant<S>(t[2]);
    const Vec3<S> r_bar = file_frame.R * com + file_frame.p;  // in frame i
    L.first_moment = L.mass * r_bar;
    L.I_o = file_frame.R * I * file_frame.R.transpose()
          + L.mass * (r_bar.dot(r_bar) * Mat3<S>::Identity() - r_bar * r_bar.transpose());  // parallel axes
    L.viscous = constant<S>(row.viscous);
    L.armature = constant<S>(row.armature);
    L.coulomb_positive = constant<S>(row.coulomb[0]);
    L.coulomb_negative = constant<S>(row.coulomb[1]);
  }
  m.gravity = R_base.transpose() * g;  // the base translation does not matter to a fixed base
  return m;
}

}  // namespace dyngen
