// What the tests of generated code share: an arm of the registry with its interpreted model,
// seeded random states, conversions to float.
#pragma once
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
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

// One output of one function over many states: rows of `cols` entries each (a vector is a
// column of rows of one entry). Compares got with want row by row, each row scaled by its
// largest |want| over every state, so that a 1% error in a small wrist row (D_66 is 1e-5 of
// D_11 on the PUMA-600) is 1% of its scale.
struct Output {
  std::string name;
  int rows, cols;
  std::vector<std::vector<double>> got, want;  // per state, rows * cols row-major
  void add(const std::vector<double>& g, const std::vector<double>& w) {
    got.push_back(g);
    want.push_back(w);
  }
  // The largest error of any entry relative to its row's full scale.
  double worst(std::string* where = nullptr) const {
    std::vector<double> scale(static_cast<std::size_t>(rows), 0.0);
    for (const auto& w : want)
      for (int r = 0; r < rows; ++r)
        for (int c = 0; c < cols; ++c)
          scale[static_cast<std::size_t>(r)] = std::max(scale[static_cast<std::size_t>(r)], std::abs(w[static_cast<std::size_t>(r * cols + c)]));
    // A row that is zero but for rounding (g_1 of an arm whose first axis is vertical) has no
    // scale of its own: it is held to the output's; an output that is zero but for rounding (h
    // of a one-joint arm, 1e-17), to an absolute 1e-6, far below any entry that is not zero.
    const double full = std::max(*std::max_element(scale.begin(), scale.end()), 1e-6);
    for (double& s : scale) s = s < 1e-10 * full ? full : s;
    double worst = 0;
    for (std::size_t k = 0; k < got.size(); ++k)
      for (int r = 0; r < rows; ++r) {
        const double s = scale[static_cast<std::size_t>(r)];
        if (s == 0) continue;
        for (int c = 0; c < cols; ++c) {
          const auto e = static_cast<std::size_t>(r * cols + c);
          const double err = std::abs(got[k][e] - want[k][e]) / s;
          if (!(err <= worst)) {  // NaN is the worst
            worst = std::isnan(err) ? INFINITY : err;
            if (where) *where = name + " state " + std::to_string(k) + " row " + std::to_string(r + 1) + " col " + std::to_string(c + 1);
          }
        }
      }
    return worst;
  }
};

inline void expect_within(const Output& o, double bound, const std::string& arm) {
  std::string where;
  const double w = o.worst(&where);
  EXPECT_LT(w, bound) << arm << " " << where;
  std::printf("[  worst   ] %-12s %-36s %.2e\n", arm.c_str(), o.name.c_str(), w);
}

template <class T> std::vector<T> as(const Vec& v) { return std::vector<T>(v.data(), v.data() + v.size()); }
template <class T> std::vector<double> widen(const std::vector<T>& v) { return {v.begin(), v.end()}; }

}  // namespace generated_support
