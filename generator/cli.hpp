// The dyngen command line: one function per subcommand, wired up in main.cpp.
#pragma once
#include <CLI/CLI.hpp>
#include <string>
#include <vector>

#include "dyngen/urdf_file.hpp"

namespace dyngen::cli {

/// Thrown for bad command-line values (wrong vector length, unknown name); main prints it.
struct UsageError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

/// The robot positional and the options that read it: --strict, and URDF's --base, --tip,
/// --gravity, --lock.
struct RobotArgs {
  std::string path, base, tip, gravity;
  std::vector<std::string> locks;
  bool strict = false;
  std::string options_text() const;  // the URDF options as given, for "regenerate with" lines
};
void add_robot_options(CLI::App* cmd, RobotArgs& args);
/// Loads the robot (either kind of file); prints its warnings on stderr unless told not to.
LoadResult load_robot(const RobotArgs& args, bool print_warnings = true);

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
