// Reading a serial chain out of a URDF file (urdfdom), and loading either kind of robot file.
//
// The chain keeps the formulations' representation {i-1}A_i = M_i(q_i) C_i (robot.hpp): each
// joint's axis is turned onto the local z axis by a constant rotation, which goes into the
// neighbouring C's, and everything rigidly attached to a moving link (fixed joints, joints fixed
// with --lock) is lumped into it.
#pragma once
#include <array>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "dyngen/robot_file.hpp"

namespace dyngen {

struct UrdfOptions {
  std::string base;                              // empty: the root link
  std::string tip;                               // empty: the one link that ends a chain of moving joints
  std::optional<std::array<double, 3>> gravity;  // in the base link's frame; default (0, 0, -9.80665)
  std::vector<std::pair<std::string, double>> locks;  // joint name, position it is fixed at (rad or m)
  std::optional<double> lock_rest;  // fixes every joint off the chain that rides on it, at this position
};

/// Reads a URDF file and extracts the chain base -> tip. Throws RobotFileError, whose what()
/// reads "FILE:LINE: joint 'x': what is wrong" (LINE of the element, where there is one).
/// Joints off the chain on links fixed to the base are ignored (a note); all others that move
/// must be locked (--lock, or urdf.lock_rest), else one error lists them with a --lock list.
LoadResult load_urdf_file(const std::string& path, const UrdfOptions& urdf = {}, const LoadOptions& options = {});

/// The same, from text (path is used in messages only).
LoadResult parse_urdf(const std::string& text, const std::string& path, const UrdfOptions& urdf = {},
                      const LoadOptions& options = {});

enum class RobotFileKind { toml, urdf };
/// The kind of a robot file, from its content: "<robot" (or any XML) is URDF, the rest TOML; any
/// extension. A xacro file (.xacro, or a xacro namespace) is a RobotFileError: run xacro first.
RobotFileKind robot_file_kind(const std::string& path, const std::string& text);
/// robot_file_kind() of the file's content; throws RobotFileError if it cannot be read.
bool is_urdf_file(const std::string& path);

/// A robot file of either kind, by its content (robot_file_kind()).
LoadResult load_robot(const std::string& path, const UrdfOptions& urdf = {}, const LoadOptions& options = {});

}  // namespace dyngen
