// The dyngen command line: one function per subcommand, wired up in main.cpp.
#pragma once
#include <CLI/CLI.hpp>
#include <string>

namespace dyngen::cli {

/// Thrown for bad command-line values (wrong vector length, unknown name); main prints it.
struct UsageError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

void add_check_command(CLI::App& app);
void add_eval_command(CLI::App& app);
void add_generate_command(CLI::App& app);
void add_ops_command(CLI::App& app);

/// Parses "v1,v2,..." into numbers; names the option in any error.
std::vector<double> parse_vector(const std::string& text, const std::string& option);

}  // namespace dyngen::cli
