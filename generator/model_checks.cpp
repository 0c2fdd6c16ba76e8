#include "model_checks.hpp"

#include <fmt/core.h>

#include <random>

#include "dyngen/composite_rigid_body.hpp"
#include "dyngen/ldlt.hpp"
#include "dyngen/base_parameters.hpp"  // detail::uniform

namespace dyngen::gen {

std::string singular_inertia(const RobotDescription& robot) {
  const Model<double> arm = build_model<double>(robot);
  const int n = arm.n;
  std::mt19937 rng(1);
  for (int sample = 0; sample < 3; ++sample) {
    JointVector<double> q(n);  // detail::uniform: the same states with every standard library
    for (int i = 0; i < n; ++i) q[i] = arm.link(i + 1).revolute() ? detail::uniform(rng, -3.0, 3.0) : 0.5;
    // Pivot j of D = L diag(d) L^T in joint order, as the generated solve has it, is what joint j adds.
    const JointMatrix<double> D = composite_rigid_body_inertia(arm, q);
    if (const int j = first_bad_pivot(ldlt(D), D.diagonal()))
      return fmt::format("D(q) is singular at joint {}: the links from joint {} on have no inertia about it, "
                         "and it has no armature", j, j);
  }
  return {};
}

}  // namespace dyngen::gen
