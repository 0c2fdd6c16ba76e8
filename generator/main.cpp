// dyngen: symbolic inverse dynamics of serial arms, after the four formulations of the seed paper.
#include <fmt/core.h>

#include <CLI/CLI.hpp>
#include <cstring>
#include <string>
#include <vector>

#include "cli.hpp"
#include "dyngen/robot_file.hpp"
#include "generate.hpp"
#include "provenance.hpp"

namespace {
// "--q -1.2,0.8" would read -1.2,0.8 as an option name: glue such values to their option.
std::vector<std::string> glue_negative_values(int argc, char** argv) {
  std::vector<std::string> args(argv, argv + argc);
  std::vector<std::string> out;
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    const bool vector_option = a == "--q" || a == "--qd" || a == "--qdd" || a == "--gravity";
    if (vector_option && i + 1 < args.size() && args[i + 1].size() > 1 && args[i + 1][0] == '-' &&
        (std::isdigit(static_cast<unsigned char>(args[i + 1][1])) || args[i + 1][1] == '.')) {
      out.push_back(a + "=" + args[i + 1]);
      ++i;
    } else {
      out.push_back(a);
    }
  }
  return out;
}
}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"dyngen: symbolic inverse dynamics for serial robot arms"};
  app.require_subcommand(1);
  // The GiNaC version too: generated/ depends on it (README, "What generated/ depends on").
  std::string version = dyngen::gen::version_text();
  version.pop_back();  // CLI11 ends the text with a newline itself
  app.set_version_flag("--version", version, "Print dyngen's version and the GiNaC version it was built with");
  dyngen::cli::add_base_parameters_command(app);
  dyngen::cli::add_check_command(app);
  dyngen::cli::add_eval_command(app);
  dyngen::cli::add_generate_command(app);
  dyngen::cli::add_ops_command(app);
  dyngen::cli::add_simulate_command(app);
  std::vector<std::string> args = glue_negative_values(argc, argv);
  std::vector<char*> argv2;
  for (auto& a : args) argv2.push_back(a.data());
  try {
    app.parse(static_cast<int>(argv2.size()), argv2.data());
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  } catch (const dyngen::RobotFileError& e) {
    fmt::print(stderr, "dyngen: error: {}\n", e.what());
    return 1;
  } catch (const dyngen::gen::ModelError& e) {
    fmt::print(stderr, "dyngen: error: {}\n", e.what());
    return 1;
  } catch (const dyngen::gen::UnprintableConstant& e) {  // a double constant out of range
    fmt::print(stderr, "dyngen: error: {}\n", e.what());
    return 1;
  } catch (const dyngen::gen::OutputError& e) {
    fmt::print(stderr, "dyngen: error: {}\n", e.what());
    return 1;
  } catch (const dyngen::cli::UsageError& e) {
    fmt::print(stderr, "dyngen: error: {}\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    fmt::print(stderr, "dyngen: internal error: {}\n", e.what());
    return 3;
  }
  return 0;
}
