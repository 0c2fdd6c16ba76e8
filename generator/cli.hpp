// The dyngen command line: one function per subcommand, wired up in main.cpp.
#pragma once
#include <CLI/CLI.hpp>
#include <cstdio>
#include <string>
#include <vector>

#include "dyngen/urdf_file.hpp"

namespace dyngen::cli {

/// Thrown for bad command-line values (wrong vector length, unknown name); main prints it.
struct UsageError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

/// The robot positional and the options that read it: --strict, --friction, and URDF's --base,
/// --tip, --gravity, --lock, --lock-rest.
struct RobotArgs {
  std::string path, base, tip, gravity, lock_rest, friction = "all";
  std::vector<std::string> locks;
  bool strict = false;
  std::string options_text() const;  // the options as given, but --strict, for "regenerate with" lines
};
void add_robot_options(CLI::App* cmd, RobotArgs& args);
/// Loads the robot (either kind of file); prints its warnings and notes on stderr unless told not to.
LoadResult load_robot(const RobotArgs& args, bool print_warnings = true);

/// Each joint's viscous and Coulomb friction as the model has them (cli_report.cpp).
void print_friction(std::FILE* out, const RobotDescription& robot, const std::string& mode);
/// A URDF chain's frames: dyngen's frame i in the URDF frame of the link joint i moves.
void print_link_frames(std::FILE* out, const UrdfReport& urdf, const RobotDescription& robot);
/// The URDF links merged into each chain link, their masses and the joints that fixed them.
void print_lumping(std::FILE* out, const UrdfReport& urdf);

void add_base_parameters_command(CLI::App& app);
void add_check_command(CLI::App& app);
void add_eval_command(CLI::App& app);
void add_generate_command(CLI::App& app);
void add_ops_command(CLI::App& app);
void add_simulate_command(CLI::App& app);

/// Parses "v1,v2,..." into numbers; names the option in any error.
std::vector<double> parse_vector(const std::string& text, const std::string& option);
/// parse_vector with exactly dof values.
JointVector<double> joint_vector(const std::string& text, const std::string& option, int dof);

}  // namespace dyngen::cli
