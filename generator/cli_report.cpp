// What dyngen made of a robot file, for dyngen check and generate: friction per joint and, for a
// URDF chain, the frames the code computes in and the links lumped into each chain link.
#include <fmt/core.h>

#include "cli.hpp"

namespace dyngen::cli {

namespace {
std::string triple(const std::array<double, 3>& v) { return fmt::format("({:.6g}, {:.6g}, {:.6g})", v[0], v[1], v[2]); }
}  // namespace

void print_friction(std::FILE* out, const RobotDescription& r, const std::string& mode) {
  fmt::print(out, "friction as the model keeps it (--friction {}): tau_i += viscous qd_i + Coulomb+ if qd_i > 0, "
                  "Coulomb- if qd_i < 0\n", mode);
  fmt::print(out, "{:>5} {:<24} {:>10} {:>10} {:>10}\n", "joint", r.convention == Convention::transforms ? "URDF joint" : "",
             "viscous", "Coulomb+", "Coulomb-");
  for (int i = 0; i < r.dof(); ++i) {
    const LinkDescription& L = r.links[static_cast<std::size_t>(i)];
    // + 0.0: a zero Coulomb- of URDF's symmetric friction (-0.0) prints as 0
    fmt::print(out, "{:>5} {:<24} {:>10g} {:>10g} {:>10g}\n", i + 1, L.joint_name, L.viscous, L.coulomb[0] + 0.0,
               L.coulomb[1] + 0.0);
  }
}

void print_link_frames(std::FILE* out, const UrdfReport& u, const RobotDescription& r) {
  fmt::print(out,
             "link frames: dyngen's frame i in the URDF frame of link i (xyz in m, rpy in rad); q_i is the URDF "
             "joint's position; gravity is in the frame of base link '{}'\n",
             u.base);
  fmt::print(out, "{:>5} {:<28} {:<24} {:<32} {}\n", "frame", "URDF link", "moved by joint", "xyz", "rpy");
  fmt::print(out, "{:>5} {:<28} {:<24} {:<32} {}\n", 0, u.base, "(base)", triple(u.frame_xyz), triple(u.frame_rpy));
  for (std::size_t i = 0; i < u.chain.size(); ++i) {
    const UrdfChainLink& c = u.chain[i];
    fmt::print(out, "{:>5} {:<28} {:<24} {:<32} {}\n", i + 1, c.links[0].link, r.links[i].joint_name,
               triple(c.frame_xyz), triple(c.frame_rpy));
  }
  fmt::print(out, "tip link '{}'\n", u.tip);
}

void print_lumping(std::FILE* out, const UrdfReport& u) {
  fmt::print(out, "lumped: the URDF links of each chain link, merged rigidly (mass in kg), and the joint that fixed each\n");
  for (std::size_t i = 0; i < u.chain.size(); ++i) {
    const std::vector<UrdfLumpedLink>& links = u.chain[i].links;
    double total = 0;
    for (const UrdfLumpedLink& l : links) total += l.mass;
    fmt::print(out, "{:>5} {:<28} {:>10g} kg in all, {} URDF link(s)\n", i + 1, links[0].link, total, links.size());
    for (std::size_t k = 0; k < links.size(); ++k) {
      const UrdfLumpedLink& l = links[k];
      const std::string mass = l.has_inertial ? fmt::format("{:g}", l.mass) : "no <inertial>";
      const std::string how = k == 0       ? fmt::format("moved by joint '{}'", l.joint)
                              : l.locked   ? fmt::format("joint '{}' locked at {:g}", l.joint, l.position)
                                           : fmt::format("fixed joint '{}'", l.joint);
      fmt::print(out, "      {} {:<26} {:>13}  {}\n", k == 0 ? ' ' : '+', l.link, mass, how);
    }
  }
  if (!u.ignored.empty())
    fmt::print(out, "ignored: {} joint(s) off the chain on links fixed to '{}'\n", u.ignored.size(), u.base);
}

}  // namespace dyngen::cli
