// The URDF tests' oracle: an Orocos KDL tree built here from urdfdom's model, the way kdl_parser
// does it (one KDL segment per URDF joint, the inertial moved into the child link's frame), rooted
// at the chain's base link and solved with KDL's *tree* RNE. Side branches (a hand, fingers, the
// other arm) count as KDL computes them, with no lumping: nothing of dyngen's own conversion
// (runtime/src/urdf_file.cpp) is used to build it. Locked joints become fixed segments at their
// position; the tree's other joints stay at rest. Header-only, no GoogleTest.
#pragma once
#include <kdl/tree.hpp>
#include <kdl/treeidsolver_recursive_newton_euler.hpp>
#include <urdf_parser/urdf_parser.h>

#include <map>
#include <stdexcept>
#include <string>
#include <vector>

#include "dyngen/robot.hpp"

namespace dyngen_test {

using dyngen::JointVector;
using Locks = std::vector<std::pair<std::string, double>>;

inline KDL::Frame to_kdl(const urdf::Pose& p) {
  return {KDL::Rotation::Quaternion(p.rotation.x, p.rotation.y, p.rotation.z, p.rotation.w),
          KDL::Vector(p.position.x, p.position.y, p.position.z)};
}

inline KDL::RigidBodyInertia to_kdl(const urdf::InertialSharedPtr& i) {
  if (!i) return KDL::RigidBodyInertia::Zero();
  const KDL::Frame origin = to_kdl(i->origin);
  const KDL::RotationalInertia about_com(i->ixx, i->iyy, i->izz, i->ixy, i->ixz, i->iyz);
  // KDL wants link-frame axes; URDF gives the inertial frame's: rotate with a massless body.
  const KDL::RotationalInertia rotated = (origin.M * KDL::RigidBodyInertia(0, KDL::Vector::Zero(), about_com))
                                             .getRotationalInertia();
  return KDL::RigidBodyInertia(i->mass, origin.p, rotated);
}

// A locked joint becomes a fixed segment whose tip frame includes the locked motion.
inline void add_children(KDL::Tree& tree, const urdf::Link& link, const std::map<std::string, double>& locks) {
  for (const urdf::LinkSharedPtr& child : link.child_links) {
    const urdf::Joint& j = *child->parent_joint;
    const KDL::Frame origin = to_kdl(j.parent_to_joint_origin_transform);
    const KDL::Vector axis = origin.M * KDL::Vector(j.axis.x, j.axis.y, j.axis.z);
    KDL::Joint joint(j.name, KDL::Joint::None);
    KDL::Frame tip = origin;
    const bool revolute = j.type == urdf::Joint::REVOLUTE || j.type == urdf::Joint::CONTINUOUS;
    const bool prismatic = j.type == urdf::Joint::PRISMATIC;
    if (const auto lock = locks.find(j.name); lock != locks.end()) {
      KDL::Vector a(j.axis.x, j.axis.y, j.axis.z);
      a.Normalize();
      tip = origin * (revolute ? KDL::Frame(KDL::Rotation::Rot2(a, lock->second)) : KDL::Frame(lock->second * a));
    } else if (revolute) {
      joint = KDL::Joint(j.name, origin.p, axis, KDL::Joint::RotAxis);
    } else if (prismatic) {
      joint = KDL::Joint(j.name, origin.p, axis, KDL::Joint::TransAxis);
    }
    tree.addSegment(KDL::Segment(child->name, joint, tip, to_kdl(child->inertial)), link.name);
    add_children(tree, *child, locks);
  }
}

struct Oracle {
  KDL::Tree tree;
  std::vector<std::string> joint_names;  // in dyngen's order
  std::vector<double> damping, friction;  // URDF <dynamics>: viscous, symmetric Coulomb
  std::map<std::string, unsigned> q_nr;

  KDL::Vector gravity;

  /// The tree below `base` (empty: the root); `with_friction` adds URDF's damping and friction
  /// (the torques of dyngen's --friction all), else the rigid-body torques (--friction none).
  Oracle(const std::string& file, const Locks& locks, const dyngen::RobotDescription& robot, bool with_friction = true,
         const std::string& base = "")
      : gravity(robot.gravity[0], robot.gravity[1], robot.gravity[2]) {
    const urdf::ModelInterfaceSharedPtr model = urdf::parseURDFFile(file);
    if (!model) throw std::runtime_error("urdfdom cannot read " + file);
    const urdf::LinkConstSharedPtr root = base.empty() ? model->getRoot() : model->getLink(base);
    if (!root) throw std::runtime_error(file + ": no link " + base);
    tree = KDL::Tree(root->name);
    add_children(tree, *root, {locks.begin(), locks.end()});
    for (const auto& [name, element] : tree.getSegments()) {
      const KDL::Joint& j = element.segment.getJoint();
      if (j.getType() != KDL::Joint::None) q_nr[j.getName()] = element.q_nr;
    }
    for (const dyngen::LinkDescription& L : robot.links) {
      joint_names.push_back(L.joint_name);
      const urdf::JointConstSharedPtr j = model->getJoint(L.joint_name);
      damping.push_back(with_friction && j && j->dynamics ? j->dynamics->damping : 0.0);
      friction.push_back(with_friction && j && j->dynamics ? j->dynamics->friction : 0.0);
    }
  }

  JointVector<double> tau(const JointVector<double>& q, const JointVector<double>& qd, const JointVector<double>& qdd) {
    const unsigned n = tree.getNrOfJoints();
    KDL::JntArray kq(n), kqd(n), kqdd(n), torque(n);
    for (std::size_t i = 0; i < joint_names.size(); ++i) {
      const unsigned k = q_nr.at(joint_names[i]);
      kq(k) = q[static_cast<int>(i)];
      kqd(k) = qd[static_cast<int>(i)];
      kqdd(k) = qdd[static_cast<int>(i)];
    }
    KDL::TreeIdSolver_RNE solver(tree, gravity);  // both in the root frame, the base here
    KDL::WrenchMap no_external;
    if (solver.CartToJnt(kq, kqd, kqdd, no_external, torque) < 0) throw std::runtime_error("KDL tree RNE failed");
    JointVector<double> out(static_cast<int>(joint_names.size()));
    for (std::size_t i = 0; i < joint_names.size(); ++i)
    {
      const double v = qd[static_cast<int>(i)];
      out[static_cast<int>(i)] = torque(q_nr.at(joint_names[i])) + damping[i] * v + friction[i] * ((v > 0) - (v < 0));
    }
    return out;
  }
};

}  // namespace dyngen_test
