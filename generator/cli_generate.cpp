// dyngen generate: flat C++ torque functions from a robot file.
#include <fmt/core.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "cli.hpp"
#include "dyngen/robot_file.hpp"
#include "generate.hpp"
#include "provenance.hpp"

namespace dyngen::cli {

namespace {
// --trig's default in words: one method, or one per type if they ever differ again.
std::string trig_default_text() {
  const char* d = gen::name(gen::default_trig_method(gen::ScalarType::double_));
  const char* f = gen::name(gen::default_trig_method(gen::ScalarType::float_));
  return std::string(d) == f ? std::string(d) : fmt::format("{} in double, {} in float", d, f);
}
std::string read_bytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}
}  // namespace

void add_generate_command(CLI::App& app) {
  auto* cmd = app.add_subcommand("generate", "Generate flat C++ torque functions");
  struct Args {
    RobotArgs robot;
    std::string out, scalar = "both", parameters = "baked", forward_dynamics = "fewest", trig;
    std::vector<std::string> formulations, extras;
    bool quiet = false, list_outputs = false, no_fold = false, no_trig = false, no_cse = false, no_factor = false, no_group = false;
  };
  auto a = std::make_shared<Args>();
  add_robot_options(cmd, a->robot);
  cmd->add_option("--out", a->out,
                  "Output directory, created with its parents if missing (default generated/<name> under the "
                  "working directory, with --parameters runtime generated/runtime/<name>)");
  cmd->add_option("--formulation", a->formulations, "Formulation to generate (repeatable; default all)");
  cmd->add_option("--extra", a->extras,
                  "What to generate beside the formulations: inertia (D, D^-1), bias (h, g, C), forward_dynamics, "
                  "derivatives (of the inverse and forward dynamics), regressor (Y, base regressor, base parameters), "
                  "or none (repeatable; default all)");
  cmd->add_option("--parameters", a->parameters,
                  "baked: the robot file's parameters folded into the code; runtime: functions (suffix _p) that "
                  "take them as an argument pi[]")
      ->check(CLI::IsMember({"baked", "runtime"}));
  cmd->add_option("--forward-dynamics", a->forward_dynamics,
                  "The forward dynamics' algorithm: crba (composite-rigid-body + LDL^T), aba (articulated-body) or "
                  "fewest (default: the one with fewer operations for the arm; dyngen ops shows both)")
      ->check(CLI::IsMember({"fewest", "crba", "aba"}));
  cmd->add_option("--scalar", a->scalar, "double, float or both")->check(CLI::IsMember({"double", "float", "both"}));
  cmd->add_option("--trig", a->trig,
                  fmt::format("How the joints' sin and cos are computed: libm (std::sin, std::cos) or builtin (one "
                              "vectorizable polynomial kernel per function, within 2 ulp; libm beyond its range); "
                              "default {} (what measured faster, or tied: generator/README.md)",
                              trig_default_text()))
      ->check(CLI::IsMember({"libm", "builtin"}));
  cmd->add_flag("--quiet", a->quiet, "No progress on stderr");
  cmd->add_flag("--list-outputs", a->list_outputs,
                "Print the names of the files that would be written, one per line, and write nothing "
                "(for build systems)");
  cmd->add_flag("--no-fold", a->no_fold, "Keep robot constants symbolic until emission (shows what folding saves)");
  cmd->add_flag("--no-trig", a->no_trig, "No trigonometric identities");
  cmd->add_flag("--no-cse", a->no_cse, "No common-subexpression elimination");
  cmd->add_flag("--no-factor", a->no_factor, "No factoring of shared coefficients");
  cmd->add_flag("--no-group", a->no_group, "Compute with the inertial parameters as given, not grouped");
  cmd->callback([a] {
    const auto t0 = std::chrono::steady_clock::now();
    const LoadResult r = load_robot(a->robot, !a->quiet);
    if (r.urdf && !a->quiet && !a->list_outputs) print_link_frames(stderr, *r.urdf, r.robot);
    gen::GenerateOptions o;
    std::string extra = a->robot.options_text();
    if (!a->formulations.empty() && !(a->formulations.size() == 1 && a->formulations[0] == "all")) {
      o.formulations.clear();
      for (const std::string& f : a->formulations) {
        const auto parsed = formulation_from_name(f);
        if (!parsed) throw UsageError(fmt::format("--formulation: unknown formulation '{}'", f));
        if (std::find(o.formulations.begin(), o.formulations.end(), *parsed) != o.formulations.end())
          throw UsageError(fmt::format("--formulation: '{}' given twice", f));
        o.formulations.push_back(*parsed);
        extra += " --formulation " + f;
      }
    }
    if (!a->extras.empty()) {
      o.extras.clear();
      o.extras_requested = true;
      for (const std::string& e : a->extras) {
        auto it = std::find_if(gen::kExtras.begin(), gen::kExtras.end(), [&](gen::Extra x) { return gen::name(x) == e; });
        if (e == "none" && a->extras.size() == 1) break;
        if (e == "none" && std::count(a->extras.begin(), a->extras.end(), e) > 1)
          throw UsageError("--extra: 'none' given twice");
        if (e == "none") throw UsageError("--extra: 'none' cannot be combined with other extras");
        if (it == gen::kExtras.end())
          throw UsageError(fmt::format("--extra: unknown '{}' (inertia, bias, forward_dynamics, derivatives, regressor or none)", e));
        if (std::find(o.extras.begin(), o.extras.end(), *it) != o.extras.end())
          throw UsageError(fmt::format("--extra: '{}' given twice", e));
        o.extras.push_back(*it);
        extra += " --extra " + e;
      }
      if (o.extras.empty()) extra += " --extra none";
    }
    o.parameters = a->parameters == "runtime" ? gen::Parameters::runtime : gen::Parameters::baked;
    if (o.parameters == gen::Parameters::runtime) extra += " --parameters runtime";
    if (a->forward_dynamics != "fewest") {
      o.forward_dynamics_algorithm = a->forward_dynamics == "crba" ? 0 : 1;
      extra += " --forward-dynamics " + a->forward_dynamics;
    }
    o.emit_double = a->scalar != "float";
    o.emit_float = a->scalar != "double";
    if (a->scalar != "both") extra += " --scalar " + a->scalar;
    if (!a->trig.empty()) {
      o.trig_method = a->trig == "builtin" ? gen::TrigMethod::builtin : gen::TrigMethod::libm;
      extra += " --trig " + a->trig;
    }
    o.simplify.fold = !a->no_fold;
    o.simplify.trig = !a->no_trig;
    o.simplify.cse = !a->no_cse;
    o.simplify.factor = !a->no_factor;
    o.simplify.group = !a->no_group;
    if (a->no_fold) extra += " --no-fold";
    if (a->no_trig) extra += " --no-trig";
    if (a->no_cse) extra += " --no-cse";
    if (a->no_factor) extra += " --no-factor";
    if (a->no_group) extra += " --no-group";
    // The path as given, normalized (./robots/x.toml and robots/x.toml give the same bytes).
    const std::string source = std::filesystem::path(a->robot.path).lexically_normal().generic_string();
    o.source_name = source;
    o.source_sha256 = gen::sha256_hex(read_bytes(a->robot.path));
    o.regenerate = fmt::format("dyngen generate {}{}", source, extra);
    // Runtime-parameter code defaults to a directory of its own: generated/<name>/ is then exactly
    // what the plain command makes. Relative to the working directory, as every relative path.
    const std::string out = !a->out.empty() ? a->out
                            : o.parameters == gen::Parameters::runtime ? "generated/runtime/" + r.robot.name
                                                                       : "generated/" + r.robot.name;
    if (a->list_outputs) {
      for (const std::string& f : gen::output_names(r.robot, o)) fmt::print("{}\n", f);
      return;
    }
    const gen::Progress progress = [a](const std::string& line) {
      if (!a->quiet) fmt::print(stderr, "dyngen: {}\n", line);
    };
    const gen::GenerateResult result = gen::generate(r.robot, o, progress);
    gen::write_files(out, result.files, gen::output_names(r.robot, o.parameters));
    for (const std::string& w : result.warnings) fmt::print(stderr, "dyngen: warning: {}\n", w);
    if (!result.errors.empty()) {  // files written; the exit status says that something is missing
      std::string text = result.errors[0];
      for (std::size_t i = 1; i < result.errors.size(); ++i) text += "\ndyngen: error: " + result.errors[i];
      throw gen::ModelError(text);
    }
    if (a->quiet) return;
    fmt::print(stderr, "dyngen: wrote {} files to {} in {:.2f} s (expand {:.2f} s, simplify {:.2f} s, emit {:.2f} s)\n",
               result.files.size(), out, std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(),
               result.seconds_expand, result.seconds_simplify, result.seconds_emit);
    for (const gen::GeneratedFunction& f : result.functions) fmt::print(stderr, "  {:<44} {}\n", f.name, f.ops.str());
  });
}

}  // namespace dyngen::cli
