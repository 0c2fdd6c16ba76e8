// dyngen ops: operation counts of every formulation, interpreted, generated (with each
// simplification step switched off in turn) and published.
#include <fmt/core.h>

#include <optional>

#include "cli.hpp"
#include "dyngen/coriolis_matrix.hpp"
#include "dyngen/forward_dynamics.hpp"
#include "dyngen/regressor.hpp"
#include "dyngen/op_counter.hpp"
#include "dyngen/robot_file.hpp"
#include "generate.hpp"

namespace dyngen::cli {

namespace {

struct Count {
  long mul = 0, add = 0, div = 0, sin = 0, cos = 0;
};

struct Published {
  long mul, add;
  std::string source;
};

struct Row {
  std::string function;  // tau of a formulation, or an L-E term
  Count interpreted;
  Count generated;
  std::vector<std::pair<std::string, Count>> without;  // generated with one step off
  std::optional<Published> published;
};

Count from(const OpTally& t) { return {t.mul, t.add, t.div, t.sin, t.cos}; }
Count from(const gen::OpCount& c) { return {c.mul, c.add, c.div, c.sin, c.cos}; }

// The general-n figures for this n (../shared/notes/seed-reading.md lists the sources).
std::optional<Published> published(Formulation f, int n) {
  switch (f) {
    case Formulation::improved_newton_euler:
      return Published{150L * n - 48, 131L * n - 48, "Luh, Walker & Paul 1980: 150n-48 mul, 131n-48 add"};
    case Formulation::recursive_lagrange:
      return Published{830L * n - 592, 675L * n - 464, "Hollerbach 1980, 4x4: 830n-592 mul, 675n-464 add"};
    case Formulation::recursive_lagrange_3x3:
      return Published{412L * n - 277, 320L * n - 201, "Hollerbach 1980, 3x3: 412n-277 mul, 320n-201 add"};
    case Formulation::lagrange_euler:
      if (n == 6) return Published{66271, 51548, "Uicker/Kahn as tabulated by Hollerbach 1980 (n = 6)"};
      return std::nullopt;
    case Formulation::newton_euler:
      return std::nullopt;  // no general-n count of the base-coordinate form is published
  }
  return std::nullopt;
}

// The interpreted counterpart of a generated function that is not a formulation's tau. The
// interpreted code always takes its parameters at run time, so X_p counts as X.
OpTally interpreted_term(std::string term, const RobotDescription& robot) {
  const Model<OpCount> arm = build_model<OpCount>(robot);
  const int n = arm.n;
  JointVector<OpCount> q(n), qd(n), qdd(n);
  for (int i = 0; i < n; ++i) q[i] = 0.3 + 0.17 * i, qd[i] = 0.7 - 0.23 * i, qdd[i] = 0.2 * i - 0.5;
  if (term.ends_with("_p")) term.resize(term.size() - 2);
  if (term.ends_with("_tau")) return interpreted_ops(*formulation_from_name(term.substr(0, term.size() - 4)), robot);
  if (term == "forward_dynamics") return count_ops([&] { forward_dynamics(arm, q, qd, qdd); });
  // The base regressor is the regressor's columns; the interpreted code computes them all.
  if (term == "regressor" || term == "base_regressor") return count_ops([&] { regressor(arm, q, qd, qdd); });
  if (term == "base_parameters" || term == "parameters") return {};  // a matrix product, a copy: no interpreted twin
  if (term == "inertia_matrix") return count_ops([&] { inertia_matrix(arm, q); });
  if (term == "coriolis_centrifugal") return count_ops([&] { coriolis_centrifugal(arm, q, qd); });
  if (term == "coriolis_matrix") return count_ops([&] { coriolis_matrix(arm, q, qd); });
  return count_ops([&] { gravity_loading(arm, q); });
}

std::vector<Row> measure(const RobotDescription& robot) {
  gen::GenerateOptions all;
  const std::vector<std::pair<std::string, void (*)(gen::SimplifyOptions&)>> steps = {
      {"fold", [](gen::SimplifyOptions& o) { o.fold = false; }},
      {"trig", [](gen::SimplifyOptions& o) { o.trig = false; }},
      {"cse", [](gen::SimplifyOptions& o) { o.cse = false; }},
      {"factor", [](gen::SimplifyOptions& o) { o.factor = false; }},
      {"group", [](gen::SimplifyOptions& o) { o.group = false; }},
  };
  auto each_step_off = [&](const gen::GenerateOptions& base) {
    std::vector<gen::GenerateResult> partial;
    for (const auto& [step, off] : steps) {
      gen::GenerateOptions o = base;
      off(o.simplify);
      partial.push_back(gen::generate(robot, o, nullptr));
    }
    return partial;
  };
  const gen::GenerateResult full = gen::generate(robot, all, nullptr);
  const std::vector<gen::GenerateResult> partial = each_step_off(all);
  // With the parameters an argument: the improved N-E, and forward dynamics.
  gen::GenerateOptions runtime = all;
  runtime.parameters = gen::Parameters::runtime;
  runtime.formulations = {Formulation::improved_newton_euler};
  runtime.extras = {gen::Extra::forward_dynamics};
  const gen::GenerateResult full_p = gen::generate(robot, runtime, nullptr);
  const std::vector<gen::GenerateResult> partial_p = each_step_off(runtime);
  std::vector<Row> rows;
  auto add_rows = [&](const gen::GenerateResult& result, const std::vector<gen::GenerateResult>& without) {
    for (std::size_t k = 0; k < result.functions.size(); ++k) {
      Row row;
      const std::string& fn = result.functions[k].name;
      row.function = fn.substr(robot.name.size() + 1);  // drop "<robot>_"
      row.generated = from(result.functions[k].ops);
      for (std::size_t s = 0; s < steps.size(); ++s) row.without.emplace_back(steps[s].first, from(without[s].functions[k].ops));
      row.interpreted = from(interpreted_term(row.function, robot));
      if (row.function.size() > 4 && row.function.ends_with("_tau"))
        row.published = published(*formulation_from_name(row.function.substr(0, row.function.size() - 4)), robot.dof());
      rows.push_back(row);
    }
  };
  add_rows(full, partial);
  add_rows(full_p, partial_p);
  return rows;
}

std::string json_count(const Count& c) {
  return fmt::format("{{\"mul\": {}, \"add\": {}, \"div\": {}, \"sin\": {}, \"cos\": {}}}", c.mul, c.add, c.div, c.sin,
                     c.cos);
}

void print_json(const RobotDescription& robot, const std::vector<Row>& rows) {
  fmt::print("{{\"robot\": \"{}\", \"dof\": {}, \"functions\": [\n", robot.name, robot.dof());
  for (std::size_t k = 0; k < rows.size(); ++k) {
    const Row& r = rows[k];
    std::string formulation = r.function;  // what the function belongs to
    if (formulation.ends_with("_p")) formulation.resize(formulation.size() - 2);
    if (formulation.ends_with("_tau")) formulation.resize(formulation.size() - 4);
    else if (formulation.find("regressor") != std::string::npos || formulation.find("parameters") != std::string::npos)
      formulation = "regressor";
    else if (formulation != "forward_dynamics")
      formulation = "lagrange_euler";
    fmt::print("  {{\"function\": \"{}\", \"formulation\": \"{}\", \"interpreted\": {}, \"generated\": {}, "
               "\"generated_without\": {{",
               r.function, formulation, json_count(r.interpreted), json_count(r.generated));
    for (std::size_t s = 0; s < r.without.size(); ++s)
      fmt::print("{}\"{}\": {}", s ? ", " : "", r.without[s].first, json_count(r.without[s].second));
    fmt::print("}}");
    if (r.published)
      fmt::print(", \"published\": {{\"mul\": {}, \"add\": {}, \"source\": \"{}\"}}", r.published->mul, r.published->add,
                 r.published->source);
    fmt::print("}}{}\n", k + 1 < rows.size() ? "," : "");
  }
  fmt::print("], \"customized_puma\": [{{\"mul\": 224, \"add\": 174, \"source\": \"Murray & Neuman, ARM\"}}, "
             "{{\"mul\": 739, \"add\": 426, \"source\": \"Armstrong, Khatib & Burdick 1986, explicit model\"}}]}}\n");
}

void print_table(const RobotDescription& robot, const std::vector<Row>& rows) {
  fmt::print("Operation counts for {} ({} joints): multiplications / additions (subtractions included)\n\n",
             robot.name, robot.dof());
  fmt::print("{:<28} {:>13} {:>11} {:>5} | generated with one step off: {:>11} {:>11} {:>11} {:>11} {:>11} | {:>11}\n",
             "function", "interpreted", "generated", "trig", "no fold", "no trig", "no cse", "no factor", "no group",
             "published");
  for (const Row& r : rows) {
    std::string without;
    for (const auto& [step, c] : r.without) without += fmt::format(" {:>11}", fmt::format("{}/{}", c.mul, c.add));
    const std::string pub = r.published ? fmt::format("{}/{}", r.published->mul, r.published->add) : "-";
    fmt::print("{:<28} {:>13} {:>11} {:>5} |                             {} | {:>11}\n", r.function,
               fmt::format("{}/{}", r.interpreted.mul, r.interpreted.add),
               fmt::format("{}/{}", r.generated.mul, r.generated.add),
               fmt::format("{}+{}", r.generated.sin, r.generated.cos), without.substr(1), pub);
  }
  fmt::print("\nPublished figures (general n, evaluated at n = {}):\n", robot.dof());
  for (const Row& r : rows)
    if (r.published) fmt::print("  {:<26} {}\n", r.function, r.published->source);
  fmt::print("  {:<26} {}\n", "newton_euler_tau", "none published for the base-coordinate form");
  fmt::print("Customized PUMA 560 models, for comparison: Murray & Neuman's ARM 224/174; Armstrong, Khatib &\n"
             "Burdick (1986) explicit model 739/426.\n\n");
  fmt::print(
      "Counting conventions: interpreted counts are exact tallies of the templates run once on a counting\n"
      "scalar (every product, including those by the model's zeros and ones, which the generic algorithms\n"
      "do not skip); generated counts are those of the emitted text, where products with 0 and +-1 have\n"
      "folded away. Negations are free in both; sin and cos are counted apart (\"trig\" = sin+cos calls;\n"
      "the generated code fuses each joint's pair into one sincos). The published general-n figures count\n"
      "the algorithm with generic link parameters and, as usual in that literature, leave out the\n"
      "evaluation of sin and cos; the customized PUMA figures exploit the PUMA's zero parameters, as the\n"
      "generated column does, but for the PUMA 560's own parameter set. The generated code, like those\n"
      "customized models, computes with grouped inertial parameters (\"no group\": with the file's own).\n"
      "Beyond the paper: the regressor Y (the improved N-E once per parameter) and the base regressor\n"
      "(its independent columns; interpreted, the whole Y is computed); base_parameters is K pi;\n"
      "forward_dynamics also divides once per joint (the JSON has the divisions); _p functions take the\n"
      "parameters as an argument, as the interpreted code always does.\n");
}

}  // namespace

void add_ops_command(CLI::App& app) {
  auto* cmd = app.add_subcommand("ops", "Operation counts: interpreted, generated (each step off in turn), published");
  auto robot = std::make_shared<RobotArgs>();
  auto json = std::make_shared<bool>(false);
  add_robot_options(cmd, *robot);
  cmd->add_flag("--json", *json, "Machine-readable output");
  cmd->callback([=] {
    const LoadResult r = load_robot(*robot);
    const std::vector<Row> rows = measure(r.robot);
    if (*json)
      print_json(r.robot, rows);
    else
      print_table(r.robot, rows);
  });
}

}  // namespace dyngen::cli
