// An Orocos KDL chain built from a RobotDescription (the robot file as written), never from
// dyngen's Model: the independent oracle of tests/test_oracle_kdl.cpp and the KDL row of
// dyngen-bench (URDF chains too, from their C_i: test_dynamics_family.cpp). Header-only, no GoogleTest.
//
// KDL conventions, checked against the headers and pinned down by the analytic tests in
// tests/test_oracle_kdl.cpp:
//   Frame::DH(a, alpha, d, theta)          = Rz(theta) Tz(d) Tx(a) Rx(alpha)   (Paul)
//   Frame::DH_Craig1989(a, alpha, d, theta) = Rx(alpha) Tx(a) Rz(theta) Tz(d)   (Craig)
//   Segment(joint, f_tip, I): pose(q) = joint.pose(q) * f_tip, the joint at the segment's root;
//   I is expressed in the tip frame, RigidBodyInertia(m, c, Ic) with c the COM from the tip
//   origin and Ic the rotational inertia about the COM (tip-frame axes);
//   RotationalInertia(Ixx, Iyy, Izz, Ixy, Ixz, Iyz) stores Ixy etc. as the tensor's entries.
//   ChainIdSolver_RNE(chain, g): g is the gravitational acceleration in the root frame.
// KDL has no friction and no rotor inertia in its RNE.
#pragma once
#include <kdl/chain.hpp>
#include <kdl/frames.hpp>
#include <kdl/rigidbodyinertia.hpp>
#include <kdl/rotationalinertia.hpp>
#include <kdl/segment.hpp>

#include <cstddef>
#include <numbers>

#include "dyngen/robot.hpp"

namespace dyngen_test {

/// How a modified-DH row becomes KDL segments (two independent constructions).
enum class CraigBuild {
  fixed_segments,      // fixed segment Rx(alpha)Tx(a), then joint segment Rz(theta)Tz(d): tip = Craig frame i
  transformed_inertia  // base segment Rx(alpha_1)Tx(a_1); segment i's tip also holds row i+1's Rx Tx,
                       // and link i's inertia is moved into that tip frame by KDL's Frame * RigidBodyInertia
};

namespace kdl_detail {
inline double radians(double deg) { return deg * std::numbers::pi / 180.0; }
}  // namespace kdl_detail

inline KDL::RigidBodyInertia kdl_inertia(const dyngen::LinkDescription& l) {
  const auto& t = l.inertia;
  return KDL::RigidBodyInertia(l.mass, KDL::Vector(l.com[0], l.com[1], l.com[2]),
                               KDL::RotationalInertia(t[0], t[1], t[2], t[3], t[4], t[5]));
}

inline KDL::Joint kdl_joint(const dyngen::LinkDescription& l) {
  return KDL::Joint(l.joint == dyngen::JointType::revolute ? KDL::Joint::RotZ : KDL::Joint::TransZ);
}

/// A KDL chain of a URDF description (Convention::transforms): a fixed segment for the base
/// rotation, then one segment per joint with f_tip = C_i and the inertia in frame i.
inline KDL::Chain kdl_transforms_chain(const dyngen::RobotDescription& r) {
  KDL::Chain c;
  const auto& b = r.base_rotation;
  c.addSegment(KDL::Segment(KDL::Joint(KDL::Joint::Fixed),
                            KDL::Frame(KDL::Rotation(b[0], b[1], b[2], b[3], b[4], b[5], b[6], b[7], b[8]))));
  for (const dyngen::LinkDescription& l : r.links) {
    const auto& R = l.R_C;
    const KDL::Frame C(KDL::Rotation(R[0], R[1], R[2], R[3], R[4], R[5], R[6], R[7], R[8]),
                       KDL::Vector(l.p_C[0], l.p_C[1], l.p_C[2]));
    c.addSegment(KDL::Segment(kdl_joint(l), C, kdl_inertia(l)));
  }
  return c;
}

inline KDL::Chain kdl_chain(const dyngen::RobotDescription& r, CraigBuild craig = CraigBuild::fixed_segments) {
  using kdl_detail::radians;
  if (r.convention == dyngen::Convention::transforms) return kdl_transforms_chain(r);
  KDL::Chain c;
  const int n = r.dof();
  auto row = [&](int i) -> const dyngen::LinkDescription& { return r.links[static_cast<std::size_t>(i)]; };
  if (r.convention == dyngen::Convention::standard) {
    // Rz(q) Rz(theta) Tz(d) ... = Rz(q + theta) Tz(d) ...: the revolute offset theta rides in f_tip;
    // Tz(q) Rz(theta) Tz(d) ... = Rz(theta) Tz(q + d) ...: so does the prismatic offset d.
    for (int i = 0; i < n; ++i)
      c.addSegment(KDL::Segment(kdl_joint(row(i)), KDL::Frame::DH(row(i).a, radians(row(i).alpha_deg), row(i).d,
                                                                  radians(row(i).theta_deg)),
                                kdl_inertia(row(i))));
    return c;
  }
  if (craig == CraigBuild::fixed_segments) {
    for (int i = 0; i < n; ++i) {
      c.addSegment(KDL::Segment(KDL::Joint(KDL::Joint::Fixed),
                                KDL::Frame::DH_Craig1989(row(i).a, radians(row(i).alpha_deg), 0.0, 0.0)));
      c.addSegment(KDL::Segment(kdl_joint(row(i)), KDL::Frame::DH_Craig1989(0.0, 0.0, row(i).d, radians(row(i).theta_deg)),
                                kdl_inertia(row(i))));
    }
    return c;
  }
  c.addSegment(
      KDL::Segment(KDL::Joint(KDL::Joint::Fixed), KDL::Frame::DH_Craig1989(row(0).a, radians(row(0).alpha_deg), 0.0, 0.0)));
  for (int i = 0; i < n; ++i) {
    const KDL::Frame next = i + 1 < n ? KDL::Frame::DH_Craig1989(row(i + 1).a, radians(row(i + 1).alpha_deg), 0.0, 0.0)
                                      : KDL::Frame::Identity();
    const KDL::Frame f_tip = KDL::Frame::DH_Craig1989(0.0, 0.0, row(i).d, radians(row(i).theta_deg)) * next;
    // T_tip_craig = next^-1: the Craig frame seen from the tip frame.
    c.addSegment(KDL::Segment(kdl_joint(row(i)), f_tip, next.Inverse() * kdl_inertia(row(i))));
  }
  return c;
}

}  // namespace dyngen_test
