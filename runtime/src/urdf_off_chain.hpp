// The joints of a URDF tree that are not on the chain base -> tip, sorted by what they can do to
// its torques. Internal to dyngen::urdf (urdf_file.cpp).
#pragma once
#include <urdf_model/model.h>

#include <map>
#include <set>
#include <string>
#include <vector>

namespace dyngen::urdf_off_chain {

struct OffChain {
  // Hang, with all below them, from a link fixed to the base: they cannot move the chain's
  // torques and are left out. Every non-fixed joint of those subtrees, in tree order.
  std::vector<const urdf::Joint*> ignored;
  // Move (revolute, continuous, prismatic, mimic or not) a link that rides on a moving link of
  // the chain: each must be locked, as the user says (--lock, --lock-rest).
  std::vector<const urdf::Joint*> need_lock;
  // Off the chain on a moving link, and of a type that cannot be locked (floating, planar).
  std::vector<const urdf::Joint*> unsupported;
  // Moving joints of the chain itself that mimic another joint: coupled joints are not supported.
  std::vector<const urdf::Joint*> mimic_on_chain;
};

/// Walks the tree below `base`. `on_chain` holds the chain's links (base excluded), `locked` the
/// joints fixed with --lock. Joints on the chain of a type other than revolute, continuous,
/// prismatic and fixed are left to the caller.
OffChain classify(const urdf::ModelInterface& model, const urdf::Link& base, const std::set<std::string>& on_chain,
                  const std::map<std::string, double>& locked);

/// A position inside the joint's <limit> to suggest for --lock: 0, or the limit nearest to it.
double suggested_lock(const urdf::Joint& j);

/// True for the joint types the chain can hold: revolute, continuous, prismatic.
bool movable_type(int type);

/// The shortest text that reads back as v ("0.1", "-3.1415926535897931").
std::string number(double v);

}  // namespace dyngen::urdf_off_chain
