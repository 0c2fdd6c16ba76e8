// A two-link URDF arm for the URDF tests, and the error a text gives.
#pragma once
#include <string>

#include "dyngen/urdf_file.hpp"

namespace dyngen_test {

// A two-link arm; each test breaks one thing in it.
inline std::string arm(const std::string& joint2_axis = "0 1 0", const std::string& link2_inertial =
                    "<inertial><mass value=\"1\"/><inertia ixx=\"0.1\" iyy=\"0.1\" izz=\"0.1\" ixy=\"0\" ixz=\"0\" iyz=\"0\"/></inertial>",
                const std::string& extra = "") {
  return R"(<?xml version="1.0"?>
<robot name="two-link arm">
  <link name="base"/>
  <link name="l1"><inertial><mass value="1"/><inertia ixx="0.1" iyy="0.1" izz="0.1" ixy="0" ixz="0" iyz="0"/></inertial></link>
  <link name="l2">)" + link2_inertial + R"(</link>
  <joint name="j1" type="revolute"><parent link="base"/><child link="l1"/><axis xyz="0 0 1"/>
    <limit effort="1" velocity="1" lower="-1" upper="1"/></joint>
  <joint name="j2" type="continuous"><parent link="l1"/><child link="l2"/><origin xyz="0.3 0 0"/><axis xyz=")" +
         joint2_axis + R"("/></joint>
)" + extra + "</robot>\n";
}

inline std::string error_of(const std::string& text, const dyngen::UrdfOptions& options = {},
                     const dyngen::LoadOptions& load = {}) {
  try {
    dyngen::parse_urdf(text, "arm.urdf", options, load);
  } catch (const dyngen::RobotFileError& e) {
    return e.what();
  }
  return "";
}

}  // namespace dyngen_test
