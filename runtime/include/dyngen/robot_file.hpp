// Reading robot files (robots/*.toml, schema in README.md) with toml++.
#pragma once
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

struct LoadOptions {
  bool strict = false;  // warnings (physically unrealizable but usable data) become errors
};

struct LoadResult {
  RobotDescription robot;
  std::vector<std::string> warnings;  // "FILE:LINE: links[2].inertia: ..." — the caller prints them
};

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
