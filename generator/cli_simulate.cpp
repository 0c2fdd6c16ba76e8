// dyngen simulate: integrate the forward dynamics (runtime/include/dyngen/simulate.hpp) under
// constant joint torques; write the trajectory as CSV and plot joint angles and energy as SVG.
#include <fmt/core.h>

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "cli.hpp"
#include "dyngen/simulate.hpp"
#include "generate.hpp"

namespace dyngen::cli {

namespace {

struct SimulateArgs {
  std::string tau = "0", q0, qd0, out;
  double duration = 5, dt = 1e-3;
  long every = 10;
};

// Empty: zeros; with one_for_all a single value stands for every joint.
JointVector<double> joint_values(const std::string& text, const std::string& option, int dof, bool one_for_all) {
  if (text.empty()) return JointVector<double>::Zero(dof);
  if (one_for_all && text.find(',') == std::string::npos)
    return JointVector<double>::Constant(dof, parse_vector(text, option)[0]);
  return joint_vector(text, option, dof);
}

std::string csv(const std::vector<SimulationSample>& run, int n) {
  std::string s = "t";
  for (int i = 1; i <= n; ++i) s += fmt::format(",q{}", i);
  for (int i = 1; i <= n; ++i) s += fmt::format(",qd{}", i);
  s += ",energy\n";
  for (const SimulationSample& r : run) {
    s += fmt::format("{:.17g}", r.t);
    for (int i = 0; i < n; ++i) s += fmt::format(",{:.17g}", r.q[i]);
    for (int i = 0; i < n; ++i) s += fmt::format(",{:.17g}", r.qd[i]);
    s += fmt::format(",{:.17g}\n", r.energy);
  }
  return s;
}

// One panel of the plot: series over t in the box (x0, y0, w, h), value range labelled.
std::string panel(const std::vector<std::vector<double>>& series, const std::vector<double>& t, double y0,
                  const std::string& title) {
  constexpr double x0 = 70, w = 640, h = 220;
  constexpr const char* colours[] = {"#1f77b4", "#ff7f0e", "#2ca02c", "#d62728", "#9467bd", "#8c564b", "#e377c2",
                                     "#7f7f7f", "#bcbd22", "#17becf"};
  double lo = series[0][0], hi = lo;
  for (const auto& s : series)
    for (double v : s) lo = std::min(lo, v), hi = std::max(hi, v);
  if (hi - lo < 1e-12 * std::max(1.0, std::abs(hi))) lo -= 0.5, hi += 0.5;  // a flat line, centred
  const double t_end = t.back() > 0 ? t.back() : 1;
  std::string svg = fmt::format(
      "<rect x=\"{}\" y=\"{}\" width=\"{}\" height=\"{}\" fill=\"none\" stroke=\"#888\"/>\n"
      "<text x=\"{}\" y=\"{}\" font-size=\"13\">{}</text>\n"
      "<text x=\"{}\" y=\"{}\" font-size=\"11\" text-anchor=\"end\">{:.6g}</text>\n"
      "<text x=\"{}\" y=\"{}\" font-size=\"11\" text-anchor=\"end\">{:.6g}</text>\n"
      "<text x=\"{}\" y=\"{}\" font-size=\"11\" text-anchor=\"end\">t = {:g} s</text>\n",
      x0, y0, w, h, x0, y0 - 6, title, x0 - 4, y0 + 10, hi, x0 - 4, y0 + h, lo, x0 + w, y0 + h + 14, t_end);
  for (std::size_t k = 0; k < series.size(); ++k) {
    svg += fmt::format("<polyline fill=\"none\" stroke-width=\"1.2\" stroke=\"{}\" points=\"", colours[k % 10]);
    for (std::size_t j = 0; j < t.size(); ++j)
      svg += fmt::format("{}{:.2f},{:.2f}", j ? " " : "", x0 + w * t[j] / t_end, y0 + h - h * (series[k][j] - lo) / (hi - lo));
    svg += "\"/>\n";
    if (series.size() > 1)
      svg += fmt::format("<text x=\"{}\" y=\"{}\" font-size=\"11\" fill=\"{}\">q{}</text>\n", x0 + w + 8,
                         y0 + 12 + 14 * static_cast<double>(k), colours[k % 10], k + 1);
  }
  return svg;
}

std::string plot(const std::vector<SimulationSample>& run, int n, const std::string& title) {
  std::vector<double> t;
  std::vector<std::vector<double>> q(static_cast<std::size_t>(n)), energy(1);
  for (const SimulationSample& r : run) {
    t.push_back(r.t);
    for (int i = 0; i < n; ++i) q[static_cast<std::size_t>(i)].push_back(r.q[i]);
    energy[0].push_back(r.energy);
  }
  return fmt::format("<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"780\" height=\"560\" "
                     "font-family=\"sans-serif\">\n<text x=\"70\" y=\"20\" font-size=\"14\">{}</text>\n{}{}</svg>\n",
                     title, panel(q, t, 50, "joint angles q_i (rad)"), panel(energy, t, 320, "mechanical energy K + P (J)"));
}

}  // namespace

void add_simulate_command(CLI::App& app) {
  auto* cmd = app.add_subcommand("simulate", "Integrate the forward dynamics (RK4) under constant torques; CSV and SVG");
  auto robot = std::make_shared<RobotArgs>();
  auto a = std::make_shared<SimulateArgs>();
  add_robot_options(cmd, *robot);
  cmd->add_option("--tau", a->tau, "Joint torques, one value for all joints or one per joint (default 0)");
  cmd->add_option("--duration", a->duration, "Simulated time, s (default 5)");
  cmd->add_option("--dt", a->dt, "RK4 step, s (default 1e-3)");
  cmd->add_option("--q0", a->q0, "Initial joint positions (default 0)");
  cmd->add_option("--qd0", a->qd0, "Initial joint velocities (default 0)");
  cmd->add_option("--every", a->every, "Write every N-th step (default 10)");
  cmd->add_option("--out", a->out, "CSV file to write (default <name>_simulation.csv); the plot goes beside it as .svg");
  cmd->callback([=] {
    const LoadResult r = load_robot(*robot);
    const int n = r.robot.dof();
    if (!(a->dt > 0) || !std::isfinite(a->dt)) throw UsageError(fmt::format("--dt: must be positive, got {:g}", a->dt));
    if (!(a->duration > 0) || !std::isfinite(a->duration))
      throw UsageError(fmt::format("--duration: must be positive, got {:g}", a->duration));
    const double steps = std::round(a->duration / a->dt);
    if (steps > 1e8) throw UsageError(fmt::format("--duration / --dt: {:g} steps, at most 1e8", steps));
    if (std::abs(steps * a->dt - a->duration) > 1e-9 * a->duration)
      throw UsageError(fmt::format("--duration: {:g} s is not a whole number of steps of {:g} s", a->duration, a->dt));
    if (a->every < 1) throw UsageError(fmt::format("--every: must be at least 1, got {}", a->every));
    const JointVector<double> tau = joint_values(a->tau, "--tau", n, true);
    const JointVector<double> q0 = joint_values(a->q0, "--q0", n, false), qd0 = joint_values(a->qd0, "--qd0", n, false);
    const Model<double> model = build_model<double>(r.robot);
    const auto run = simulate(model, q0, qd0, [&](double, const auto&, const auto&) { return tau; }, a->dt,
                              static_cast<long>(steps), a->every);
    for (const SimulationSample& s : run)
      if (!std::isfinite(s.energy) || !s.q.allFinite())
        throw gen::OutputError(fmt::format("the simulation diverged at t = {:g} s; try a smaller --dt", s.t));
    const std::filesystem::path csv_path = a->out.empty() ? r.robot.name + "_simulation.csv" : a->out;
    std::filesystem::path svg_path = csv_path;
    svg_path.replace_extension(".svg");
    gen::write_file(csv_path, csv(run, n));
    gen::write_file(svg_path, plot(run, n, fmt::format("{}: {:g} s, dt {:g} s, tau = ({})", r.robot.name, a->duration,
                                                         a->dt, a->tau)));
    const double e0 = run.front().energy, e1 = run.back().energy;
    fmt::print("{}: {} steps of {:g} s, {} samples; energy {:.9g} J -> {:.9g} J (change {:.3g})\nwrote {} and {}\n",
               r.robot.name, static_cast<long>(steps), a->dt, run.size(), e0, e1, e1 - e0, csv_path.string(),
               svg_path.string());
  });
}

}  // namespace dyngen::cli
