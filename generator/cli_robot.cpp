// The robot argument every subcommand takes: a robot file (.toml) or a URDF file and its options.
#include <fmt/core.h>

#include "cli.hpp"

namespace dyngen::cli {

void add_robot_options(CLI::App* cmd, RobotArgs& a) {
  cmd->add_option("robot", a.path, "Robot file (.toml) or URDF file (.urdf)")->required();
  cmd->add_flag("--strict", a.strict, "Treat warnings as errors");
  cmd->add_option("--base", a.base, "URDF: the link the chain starts from (default: the root)");
  cmd->add_option("--tip", a.tip, "URDF: the link the chain ends at (default: the one tip of the moving joints)");
  cmd->add_option("--gravity", a.gravity, "URDF: gravity gx,gy,gz in the base link's frame (default 0,0,-9.80665)");
  cmd->add_option("--lock", a.locks, "URDF: JOINT=POSITION fixes a joint, e.g. a gripper's (repeatable)");
}

LoadResult load_robot(const RobotArgs& a, bool print_warnings) {
  UrdfOptions urdf;
  urdf.base = a.base;
  urdf.tip = a.tip;
  if (!a.gravity.empty()) {
    const std::vector<double> g = parse_vector(a.gravity, "--gravity");
    if (g.size() != 3) throw UsageError(fmt::format("--gravity: {} values given, expected gx,gy,gz", g.size()));
    urdf.gravity = std::array<double, 3>{g[0], g[1], g[2]};
  }
  for (const std::string& lock : a.locks) {
    const std::size_t eq = lock.rfind('=');  // joint names may hold '=', numbers do not
    if (eq == std::string::npos || eq == 0)
      throw UsageError(fmt::format("--lock: '{}' is not JOINT=POSITION", lock));
    const std::vector<double> v = parse_vector(lock.substr(eq + 1), "--lock " + lock.substr(0, eq));
    if (v.size() != 1) throw UsageError(fmt::format("--lock: '{}' gives {} positions, expected one", lock, v.size()));
    urdf.locks.emplace_back(lock.substr(0, eq), v[0]);
  }
  if (!is_urdf_path(a.path) && (!a.base.empty() || !a.tip.empty() || !a.gravity.empty() || !a.locks.empty()))
    throw UsageError(fmt::format("{}: --base, --tip, --gravity and --lock apply to URDF files only", a.path));
  LoadResult r = dyngen::load_robot(a.path, urdf, {.strict = a.strict});
  if (print_warnings)
    for (const std::string& w : r.warnings) fmt::print(stderr, "dyngen: warning: {}\n", w);
  return r;
}

std::string RobotArgs::options_text() const {
  std::string s;
  if (!base.empty()) s += " --base " + base;
  if (!tip.empty()) s += " --tip " + tip;
  if (!gravity.empty()) s += " --gravity " + gravity;
  for (const std::string& l : locks) s += " --lock " + l;
  return s;
}

}  // namespace dyngen::cli
