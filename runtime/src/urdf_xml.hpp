// The checks of a URDF file's text that come before urdfdom parses it: well-formed UTF-8, no '%'
// that urdfdom 3.0 would hand to printf, XML syntax, a <robot> root, a tree of links; and the
// line of every element, for messages. Internal to dyngen::urdf.
#pragma once
#include <map>
#include <string>

namespace dyngen::urdf_xml {

struct Lines {
  std::map<std::string, int> joints, links, inertials;  // element name -> line
  int joint(const std::string& name) const { return find(joints, name); }
  int link(const std::string& name) const { return find(links, name); }
  int inertial(const std::string& name) const { return find(inertials, name); }
  static int find(const std::map<std::string, int>& m, const std::string& k) {
    const auto it = m.find(k);
    return it == m.end() ? 0 : it->second;
  }
};

/// Runs every check on the text; throws RobotFileError naming path and line.
Lines check(const std::string& path, const std::string& text);

}  // namespace dyngen::urdf_xml
