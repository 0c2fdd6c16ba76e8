// dyngen check and dyngen eval: validate a robot file; evaluate the interpreted formulations.
#include <fmt/core.h>

#include <charconv>
#include <cmath>

#include "cli.hpp"
#include "dyngen/quad.hpp"  // before formulations.hpp: Eigen must know the scalar first
#include "dyngen/formulations.hpp"
#include "dyngen/robot_file.hpp"

namespace dyngen::cli {

std::vector<double> parse_vector(const std::string& text, const std::string& option) {
  std::vector<double> values;
  std::size_t start = 0;
  while (start <= text.size()) {
    const std::size_t comma = std::min(text.find(',', start), text.size());
    const std::string item = text.substr(start, comma - start);
    double v = 0;
    const auto [end, ec] = std::from_chars(item.data(), item.data() + item.size(), v);
    if (item.empty() || ec != std::errc() || end != item.data() + item.size() || !std::isfinite(v))
      throw UsageError(fmt::format("{}: '{}' is not a finite number (expected v1,v2,...)", option, item));
    values.push_back(v);
    start = comma + 1;
  }
  return values;
}

JointVector<double> joint_vector(const std::string& text, const std::string& option, int dof) {
  const std::vector<double> v = parse_vector(text, option);
  if (static_cast<int>(v.size()) != dof)
    throw UsageError(fmt::format("{}: {} values given, the arm has {} joints", option, v.size(), dof));
  JointVector<double> out(dof);
  for (int i = 0; i < dof; ++i) out[i] = v[static_cast<std::size_t>(i)];
  return out;
}

namespace {

std::string format_torques(const JointVector<double>& tau, const char* separator) {
  std::string s;
  for (int i = 0; i < tau.size(); ++i) s += fmt::format("{}{:.17g}", i ? separator : "", tau[i]);
  return s;
}

void print_summary(const RobotDescription& r, std::size_t warnings) {
  const bool urdf = r.convention == Convention::transforms;
  const char* kind = urdf ? "URDF chain" : r.convention == Convention::standard ? "standard (Paul) DH" : "modified (Craig) DH";
  fmt::print("{}: {} joints, {}, gravity ({:g}, {:g}, {:g}) m/s^2, from {}\n", r.name, r.dof(), kind, r.gravity[0],
             r.gravity[1], r.gravity[2], r.source);
  if (urdf)
    fmt::print("{:>5} {:<24} {:>9} {:>8}  {:<30} {}\n", "joint", "URDF joint", "type", "mass", "com (frame i)",
               "Ixx Iyy Izz");
  else
    fmt::print("{:>5} {:>9} {:>8} {:>9} {:>9} {:>8} {:>8}  {:<26} {}\n", "joint", "type", "alpha", "a", "d", "theta",
               "mass", "com", "Ixx Iyy Izz");
  double total = 0;
  for (int i = 0; i < r.dof(); ++i) {
    const LinkDescription& L = r.links[static_cast<std::size_t>(i)];
    total += L.mass;
    const std::string com = fmt::format("({:g}, {:g}, {:g})", L.com[0], L.com[1], L.com[2]);
    const char* type = L.joint == JointType::revolute ? "revolute" : "prismatic";
    if (urdf)
      fmt::print("{:>5} {:<24} {:>9} {:>8g}  {:<30} {:g} {:g} {:g}\n", i + 1, L.joint_name, type, L.mass, com,
                 L.inertia[0], L.inertia[1], L.inertia[2]);
    else
      fmt::print("{:>5} {:>9} {:>8g} {:>9g} {:>9g} {:>8g} {:>8g}  {:<26} {:g} {:g} {:g}\n", i + 1, type, L.alpha_deg,
                 L.a, L.d, L.theta_deg, L.mass, com, L.inertia[0], L.inertia[1], L.inertia[2]);
  }
  fmt::print("total moving mass {:g} kg; {} warning(s)\n", total, warnings);
}

}  // namespace

void add_check_command(CLI::App& app) {
  auto* cmd = app.add_subcommand("check", "Validate a robot file and print a summary");
  auto robot = std::make_shared<RobotArgs>();
  add_robot_options(cmd, *robot);
  cmd->callback([=] {
    const LoadResult r = load_robot(*robot);
    print_summary(r.robot, r.warnings.size());
    print_friction(stdout, r.robot, robot->friction);
    if (r.urdf) {
      print_link_frames(stdout, *r.urdf, r.robot);
      print_lumping(stdout, *r.urdf);
    }
  });
}

void add_eval_command(CLI::App& app) {
  auto* cmd = app.add_subcommand("eval", "Joint torques from the interpreted formulations");
  struct Args {
    RobotArgs robot;
    std::string formulation = "all", q, qd, qdd;
    std::string precision = "quad";
    bool json = false;
  };
  auto a = std::make_shared<Args>();
  add_robot_options(cmd, a->robot);
  cmd->add_option("--formulation", a->formulation, "Formulation name, or all")->capture_default_str();
  cmd->add_option("--q", a->q, "Joint positions q1,q2,... (rad or m)")->required();
  cmd->add_option("--qd", a->qd, "Joint velocities")->required();
  cmd->add_option("--qdd", a->qdd, "Joint accelerations")->required();
  cmd->add_option("--precision", a->precision,
                  "quad: evaluate in binary128 and round once, so all formulations agree to the bit; double: as "
                  "a controller would")
      ->check(CLI::IsMember({"quad", "double"}))
      ->capture_default_str();
  cmd->add_flag("--json", a->json, "Machine-readable output");
  cmd->callback([a] {
    std::vector<Formulation> chosen;
    if (a->formulation == "all") {
      chosen.assign(kFormulations.begin(), kFormulations.end());
    } else if (auto f = formulation_from_name(a->formulation)) {
      chosen.push_back(*f);
    } else {
      std::string known = "all";
      for (Formulation f : kFormulations) known += fmt::format(", {}", name(f));
      throw UsageError(fmt::format("--formulation: unknown formulation '{}' (known: {})", a->formulation, known));
    }
    const LoadResult r = load_robot(a->robot);
    const int n = r.robot.dof();
    const JointVector<double> q = joint_vector(a->q, "--q", n), qd = joint_vector(a->qd, "--qd", n),
                              qdd = joint_vector(a->qdd, "--qdd", n);
    const Model<double> model = build_model<double>(r.robot);
    const Model<__float128> model_quad = build_model<__float128>(r.robot);
    auto torques = [&](Formulation f) -> JointVector<double> {
      if (a->precision == "double") return inverse_dynamics(f, model, q, qd, qdd);
      return inverse_dynamics(f, model_quad, JointVector<__float128>(q.cast<__float128>()),
                              JointVector<__float128>(qd.cast<__float128>()),
                              JointVector<__float128>(qdd.cast<__float128>()))
          .cast<double>();
    };
    std::string json = fmt::format("{{\"robot\": \"{}\", \"tau\": {{", r.robot.name);
    for (std::size_t k = 0; k < chosen.size(); ++k) {
      const JointVector<double> tau = torques(chosen[k]);
      if (a->json)
        json += fmt::format("{}\"{}\": [{}]", k ? ", " : "", name(chosen[k]), format_torques(tau, ", "));
      else if (a->formulation == "all")
        fmt::print("{:<24} {}\n", name(chosen[k]), format_torques(tau, " "));
      else
        fmt::print("{}\n", format_torques(tau, " "));
    }
    if (a->json) fmt::print("{}}}}}\n", json);
  });
}

}  // namespace dyngen::cli
