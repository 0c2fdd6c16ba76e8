// Reading robot files (robots/*.toml, schema in README.md) with toml++.
#pragma once
#include <array>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "dyngen/robot.hpp"

namespace dyngen {

/// A robot file that cannot be used. what() reads "FILE:LINE: FIELD: what is wrong"
/// (LINE where toml++ knows it).
class RobotFileError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Which joint friction the model keeps (--friction): viscous and Coulomb, viscous only, none
/// (the rigid-body torques, as KDL, Pinocchio or a simulator compute them).
enum class Friction { all, viscous, none };

struct LoadOptions {
  bool strict = false;  // warnings (physically unrealizable but usable data) become errors
  Friction friction = Friction::all;
};

/// What a URDF chain was made of (dyngen check prints it; the generated header names it).
struct UrdfLumpedLink {
  std::string link;        // the URDF link
  std::string joint;       // the joint that moves it (a chain link's own) or fixed it to the chain link
  bool locked = false;     // fixed by --lock or --lock-rest, at `position`
  double position = 0;
  bool has_inertial = false;
  double mass = 0;
};
struct UrdfChainLink {
  std::vector<UrdfLumpedLink> links;  // links[0]: the link the joint moves; then those lumped into it
  std::array<double, 3> frame_xyz{}, frame_rpy{};  // dyngen's frame i in that link's URDF frame
};
struct UrdfReport {
  std::string base, tip;                           // the URDF links
  std::array<double, 3> frame_xyz{}, frame_rpy{};  // dyngen's frame 0 in the base link's frame
  std::vector<UrdfChainLink> chain;                // joint 1 first
  std::vector<std::string> ignored;                // joints off the chain on links fixed to the base
};

struct LoadResult {
  RobotDescription robot;
  std::vector<std::string> warnings;  // "FILE:LINE: links[2].inertia: ..." — the caller prints them
  std::vector<std::string> notes;     // what the loader decided for the user ("ignored 4 joints ...")
  std::optional<UrdfReport> urdf;     // URDF files only
};

/// Drops the friction `friction` says to drop (Coulomb for viscous; both for none).
void apply_friction(RobotDescription& robot, Friction friction);

/// What is physically wrong with an inertia tensor (Ixx Iyy Izz Ixy Ixz Iyz): `error` if it is
/// not positive semi-definite, `warning` if its principal moments violate the triangle
/// inequality; empty strings if nothing. Shared by every loader.
struct InertiaProblems {
  std::string error, warning;
};
InertiaProblems inertia_problems(const std::array<double, 6>& inertia);

/// Reads and validates a robot file. Throws RobotFileError.
LoadResult load_robot_file(const std::string& path, const LoadOptions& options = {});

/// The same, from text (path is used in messages only).
LoadResult parse_robot(const std::string& text, const std::string& path, const LoadOptions& options = {});

}  // namespace dyngen
