// The robot argument every subcommand takes: a robot file (.toml) or a URDF file and its options.
#include <fmt/core.h>

#include "cli.hpp"

namespace dyngen::cli {

void add_robot_options(CLI::App* cmd, RobotArgs& a) {
  cmd->add_option("robot", a.path, "Robot file (TOML) or URDF file, told apart by the content")->required();
  cmd->add_flag("--strict", a.strict, "Treat warnings as errors");
  cmd->add_option("--friction", a.friction,
                  "Joint friction in the model: all (viscous and Coulomb, the default), viscous, or none "
                  "(rigid-body torques only)")
      ->check(CLI::IsMember({"all", "viscous", "none"}));
  cmd->add_option("--base", a.base, "URDF: the link the chain starts from (default: the root)");
  cmd->add_option("--tip", a.tip, "URDF: the link the chain ends at (default: the one tip of the moving joints)");
  cmd->add_option("--gravity", a.gravity, "URDF: gravity gx,gy,gz in the base link's frame (default 0,0,-9.80665)");
  cmd->add_option("--lock", a.locks, "URDF: JOINT=POSITION fixes a joint, e.g. a gripper's (repeatable)");
  cmd->add_option("--lock-rest", a.lock_rest,
                  "URDF: fixes every joint off the chain that rides on it (a gripper, a hand) at this position");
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
  if (!a.lock_rest.empty()) {
    const std::vector<double> v = parse_vector(a.lock_rest, "--lock-rest");
    if (v.size() != 1) throw UsageError(fmt::format("--lock-rest: '{}' gives {} positions, expected one", a.lock_rest, v.size()));
    urdf.lock_rest = v[0];
  }
  const bool urdf_options = !a.base.empty() || !a.tip.empty() || !a.gravity.empty() || !a.locks.empty() || !a.lock_rest.empty();
  if (urdf_options && !is_urdf_file(a.path))
    throw UsageError(fmt::format("{}: --base, --tip, --gravity, --lock and --lock-rest apply to URDF files only", a.path));
  const Friction friction = a.friction == "none" ? Friction::none : a.friction == "viscous" ? Friction::viscous : Friction::all;
  LoadResult r = dyngen::load_robot(a.path, urdf, {.strict = a.strict, .friction = friction});
  if (print_warnings) {
    for (const std::string& w : r.warnings) fmt::print(stderr, "dyngen: warning: {}\n", w);
    for (const std::string& n : r.notes) fmt::print(stderr, "dyngen: note: {}\n", n);
  }
  return r;
}

std::string RobotArgs::options_text() const {
  std::string s;
  if (!base.empty()) s += " --base " + base;
  if (!tip.empty()) s += " --tip " + tip;
  if (!gravity.empty()) s += " --gravity " + gravity;
  for (const std::string& l : locks) s += " --lock " + l;
  if (!lock_rest.empty()) s += " --lock-rest " + lock_rest;
  if (friction != "all") s += " --friction " + friction;
  return s;
}

}  // namespace dyngen::cli
