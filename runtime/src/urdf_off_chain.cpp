// Joints off the chain: see urdf_off_chain.hpp.
#include "urdf_off_chain.hpp"

#include <algorithm>
#include <charconv>
#include <functional>

namespace dyngen::urdf_off_chain {

bool movable_type(int type) {
  return type == urdf::Joint::REVOLUTE || type == urdf::Joint::CONTINUOUS || type == urdf::Joint::PRISMATIC;
}

std::string number(double v) {
  char buffer[32];
  const auto [end, ec] = std::to_chars(buffer, buffer + sizeof buffer, v);
  return ec == std::errc() ? std::string(buffer, end) : std::string("nan");
}

double suggested_lock(const urdf::Joint& j) {
  if (j.type == urdf::Joint::CONTINUOUS || !j.limits || !(j.limits->lower <= j.limits->upper)) return 0.0;
  return std::clamp(0.0, j.limits->lower, j.limits->upper);
}

OffChain classify(const urdf::ModelInterface& model, const urdf::Link& base, const std::set<std::string>& on_chain,
                  const std::map<std::string, double>& locked) {
  OffChain out;
  // Every non-fixed joint below a link, the joint into it first.
  std::function<void(const urdf::Joint&)> ignore = [&](const urdf::Joint& j) {
    if (j.type != urdf::Joint::FIXED) out.ignored.push_back(&j);
    for (const urdf::JointSharedPtr& below : model.getLink(j.child_link_name)->child_joints) ignore(*below);
  };
  // rigid: the link is fixed to the base (through fixed and locked joints only).
  std::function<void(const urdf::Link&, bool)> walk = [&](const urdf::Link& link, bool rigid) {
    for (const urdf::JointSharedPtr& j : link.child_joints) {
      const urdf::Link& child = *model.getLink(j->child_link_name);
      const bool fixed = j->type == urdf::Joint::FIXED || locked.count(j->name);
      if (on_chain.count(child.name)) {
        if (!fixed && j->mimic && movable_type(j->type)) out.mimic_on_chain.push_back(j.get());
        walk(child, rigid && fixed);
      } else if (fixed) {
        walk(child, rigid);
      } else if (rigid) {
        ignore(*j);
      } else {
        (movable_type(j->type) ? out.need_lock : out.unsupported).push_back(j.get());
        walk(child, false);
      }
    }
  };
  walk(base, true);
  return out;
}

}  // namespace dyngen::urdf_off_chain
