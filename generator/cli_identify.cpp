// dyngen base-parameters: the base parameters of an arm (the combinations of its dynamic
// parameters that the torques depend on) and, from measured motion, their least-squares values.
#include <fmt/core.h>

#include <cctype>
#include <filesystem>
#include <fstream>
#include <utility>

#include "cli.hpp"
#include "dyngen/identification.hpp"
#include "dyngen/robot_file.hpp"

namespace dyngen::cli {

namespace {

// Rows q1..qn, qd1..qdn, qdd1..qddn, tau1..taun, comma-separated (spaces around fields are
// fine); '#' comments, blank lines and a header line (before any sample, its first field a name,
// not a number) are skipped.
bool is_header(const std::string& line) {
  if (line.empty() || !std::isalpha(static_cast<unsigned char>(line[0]))) return false;
  std::string head = line.substr(0, 3);
  for (char& c : head) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return head != "nan" && head != "inf";
}

std::vector<Sample> read_samples(const std::string& path, int n) {
  if (std::filesystem::is_directory(path)) throw UsageError(fmt::format("--data {}: is a directory", path));
  std::ifstream in(path);
  if (!in) throw UsageError(fmt::format("--data {}: cannot read the file", path));
  std::vector<Sample> samples;
  std::string line;
  bool header_allowed = true;
  for (int number = 1; std::getline(in, line); ++number) {
    if (number == 1 && line.rfind("\xEF\xBB\xBF", 0) == 0) line.erase(0, 3);  // a UTF-8 byte-order mark
    std::erase_if(line, [](char c) { return c == ' ' || c == '\t' || c == '\r'; });
    if (line.empty() || line[0] == '#') continue;
    if (std::exchange(header_allowed, false) && is_header(line)) continue;
    const std::vector<double> v = parse_vector(line, fmt::format("{}:{}", path, number));
    if (static_cast<int>(v.size()) != 4 * n)
      throw UsageError(fmt::format("{}:{}: {} values, expected {} (q, qd, qdd, tau of {} joints)", path, number,
                                   v.size(), 4 * n, n));
    Sample s{JointVector<double>(n), JointVector<double>(n), JointVector<double>(n), JointVector<double>(n)};
    for (int i = 0; i < n; ++i) {
      const auto k = static_cast<std::size_t>(i);
      s.q[i] = v[k], s.qd[i] = v[k + n], s.qdd[i] = v[k + 2 * n], s.tau[i] = v[k + 3 * n];
    }
    samples.push_back(s);
  }
  return samples;
}

}  // namespace

void add_base_parameters_command(CLI::App& app) {
  auto* cmd = app.add_subcommand("base-parameters",
                                 "The base parameters of an arm; with --data, their least-squares values from samples");
  struct Args {
    RobotArgs robot;
    std::string data;
    unsigned seed = 1;
  };
  auto a = std::make_shared<Args>();
  add_robot_options(cmd, a->robot);
  cmd->add_option("--data", a->data,
                  "CSV of measured samples, one per line: q1..qn, qd1..qdn, qdd1..qddn, tau1..taun");
  cmd->add_option("--seed", a->seed, "Seed of the random states the base parameters are found on (default 1)");
  cmd->callback([a] {
    const LoadResult r = load_robot(a->robot);
    const Model<double> arm = build_model<double>(r.robot);
    const BaseParameters base = find_base_parameters(arm, a->seed);
    const int n = arm.n, p = kParametersPerLink * n;
    const ParameterVector<double> pi = parameter_vector(arm);
    const Eigen::VectorXd file_pi_B = base.K * Eigen::VectorXd(pi);
    std::vector<std::string> unidentifiable;
    for (int k = 0; k < p; ++k)
      if (base.K.col(k).isZero(0)) unidentifiable.push_back(parameter_name(k));
    const std::string summary = fmt::format("{}: {} base parameters of {} (numeric QR on random states, seed {}; "
                                            "base_parameters.hpp)\n", r.robot.name, base.rank(), p, a->seed);
    Identified id;
    if (a->data.empty()) fmt::print("{}", summary);
    if (!a->data.empty()) {
      const std::vector<Sample> samples = read_samples(a->data, n);
      if (static_cast<int>(samples.size()) * n < base.rank())
        throw UsageError(fmt::format("--data {}: {} samples give {} equations, fewer than the {} base parameters",
                                     a->data, samples.size(), samples.size() * static_cast<std::size_t>(n), base.rank()));
      id = identify(arm, base, samples);
      // Beyond this the samples do not tell some base parameter from the others: the least-squares
      // answer would be one of many, and meaningless.
      constexpr double kLargestCondition = 1e8;
      if (!(id.condition <= kLargestCondition))
        throw UsageError(fmt::format("--data {}: the samples do not excite every base parameter (condition number {:.3g} "
                                     "of the stacked base regressor, more than {:g}): move every joint, at varied "
                                     "speeds and accelerations, and some at rest", a->data, id.condition,
                                     kLargestCondition));
      fmt::print("{}", summary);
      fmt::print("identified from {} samples ({} equations): residual rms {:.3g} (N m; N for prismatic joints), "
                 "condition number {:.3g}\n", samples.size(), id.equations, id.residual_rms, id.condition);
      fmt::print("largest |identified - robot file| {:.3g} (largest |robot file| {:.3g})\n",
                 (id.pi_B - file_pi_B).cwiseAbs().maxCoeff(), file_pi_B.cwiseAbs().maxCoeff());
    }
    fmt::print("\n{:>4} {:>16} {:>16}  {}\n", "k", "robot file", a->data.empty() ? "" : "identified", "base parameter");
    for (int b = 0; b < base.rank(); ++b)
      fmt::print("{:>4} {:>16.8g} {:>16}  {}\n", b + 1, file_pi_B[b],
                 a->data.empty() ? "" : fmt::format("{:.8g}", id.pi_B[b]), base.describe(b));
    std::string list;
    for (const std::string& u : unidentifiable) list += (list.empty() ? "" : " ") + u;
    fmt::print("\nno effect on the torques ({}): {}\n", unidentifiable.size(), list.empty() ? "none" : list);
  });
}

}  // namespace dyngen::cli
