// What the tests of generated code share: an arm of the registry with its interpreted model,
// seeded random states, conversions to float.
#pragma once
#include <random>
#include <string>
#include <vector>

#include "dyngen/formulations.hpp"
#include "dyngen/urdf_file.hpp"
#include "generated_registry.hpp"

namespace generated_support {

using Vec = dyngen::JointVector<double>;

struct Arm {
  const GeneratedArm* generated;
  dyngen::RobotDescription robot;
  dyngen::Model<double> model;
};

inline Arm load(const GeneratedArm& g) {
  dyngen::UrdfOptions urdf;
  urdf.locks = g.locks;
  if (g.gravity.size() == 3) urdf.gravity = std::array<double, 3>{g.gravity[0], g.gravity[1], g.gravity[2]};
  dyngen::RobotDescription r = dyngen::load_robot(std::string(DYNGEN_SOURCE_DIR) + "/" + g.file, urdf).robot;
  return {&g, r, dyngen::build_model<double>(r)};
}

struct State {
  Vec q, qd, qdd;
};

inline State random_state(const dyngen::RobotDescription& r, std::mt19937& rng) {
  std::uniform_real_distribution<double> angle(-3.14159, 3.14159), extension(0.1, 1.0), rate(-2, 2), accel(-5, 5);
  const int n = r.dof();
  State s{Vec(n), Vec(n), Vec(n)};
  for (int i = 0; i < n; ++i) {
    s.q[i] = r.links[static_cast<std::size_t>(i)].joint == dyngen::JointType::revolute ? angle(rng) : extension(rng);
    s.qd[i] = rate(rng);
    s.qdd[i] = accel(rng);
  }
  return s;
}

template <class T> std::vector<T> as(const Vec& v) { return std::vector<T>(v.data(), v.data() + v.size()); }

}  // namespace generated_support
