// The base-parameter matrix K that the generator emits is exact (exact_base_parameters.cpp:
// the symbolic regressor evaluated in rationals, Gauss-Jordan elimination), so that it depends
// on the arm only, not on the sampler, the standard library or the floating-point unit (issue
// #13). Checked here: two exact eliminations from different states give the same rationals, and
// the numeric search (find_base_parameters: doubles, least squares) finds the same base set
// and, to 1e-9, the same K; together they fail if either method is wrong.
#include <gtest/gtest.h>

#include <cmath>

#include "dyngen/base_parameters.hpp"
#include "dyngen/regressor.hpp"
#include "dyngen/robot_file.hpp"
#include "exact_base_parameters.hpp"
#include "generate.hpp"

namespace {

using GiNaC::ex;
using GiNaC::numeric;
using dyngen::kParametersPerLink;

// The generator's regressor program, recorded as generate() records it.
dyngen::gen::Program regressor_program(const dyngen::RobotDescription& robot, dyngen::gen::SymbolTable& symbols) {
  namespace gen = dyngen::gen;
  const int p = kParametersPerLink * robot.dof();
  symbols.add_tau();
  symbols.add_parameters(p);
  symbols.add_motion_signs();
  gen::SimplifyOptions o;
  o.group = false;  // as the generator records the regressor
  return gen::record(robot, symbols, o, [](const auto& m, const auto& q, const auto& qd, const auto& qdd) {
    const dyngen::RegressorMatrix<gen::Sym> R = dyngen::regressor(m, q, qd, qdd);
    std::vector<gen::Sym> out;
    for (int i = 0; i < R.rows(); ++i)
      for (int k = 0; k < R.cols(); ++k) out.push_back(R(i, k));
    return out;
  });
}

class ExactK : public ::testing::TestWithParam<std::string> {};

// The exact K from two sets of states is the same set of rationals: the dependencies it
// records are identities of the arm, not of the samples (with too few or degenerate states, or
// a wrong elimination, the two would differ).
TEST_P(ExactK, ExactKDoesNotDependOnTheStates) {
  const dyngen::RobotDescription robot =
      dyngen::load_robot_file(std::string(DYNGEN_SOURCE_DIR) + "/robots/" + GetParam() + ".toml").robot;
  dyngen::gen::SymbolTable symbols = dyngen::gen::symbols_for(robot);
  const dyngen::gen::Program Y = regressor_program(robot, symbols);
  const int n = robot.dof(), p = kParametersPerLink * n;
  const auto one = dyngen::gen::exact_base_parameters(Y, symbols, n, p, 7);
  const auto other = dyngen::gen::exact_base_parameters(Y, symbols, n, p, 8);
  ASSERT_EQ(one.independent, other.independent);
  for (std::size_t i = 0; i < one.K.size(); ++i)
    for (int k = 0; k < p; ++k)
      EXPECT_TRUE(one.K[i][static_cast<std::size_t>(k)].is_equal(other.K[i][static_cast<std::size_t>(k)]))
          << "K(" << i << ", " << k << ")";
}

// The numeric search (dyngen base-parameters, the interpreted identification) finds the same
// base set, and its K agrees with the exact one to 1e-9.
TEST_P(ExactK, NumericKAgreesWithTheExactK) {
  const dyngen::RobotDescription robot =
      dyngen::load_robot_file(std::string(DYNGEN_SOURCE_DIR) + "/robots/" + GetParam() + ".toml").robot;
  dyngen::gen::SymbolTable symbols = dyngen::gen::symbols_for(robot);
  const dyngen::gen::Program Y = regressor_program(robot, symbols);
  const int n = robot.dof(), p = kParametersPerLink * n;
  const auto exact = dyngen::gen::exact_base_parameters(Y, symbols, n, p);
  const dyngen::BaseParameters numeric_base = dyngen::find_base_parameters(dyngen::build_model<double>(robot));
  ASSERT_EQ(numeric_base.independent, exact.independent) << "the base sets differ";
  for (int i = 0; i < numeric_base.rank(); ++i)
    for (int k = 0; k < p; ++k) {
      const double want = exact.K[static_cast<std::size_t>(i)][static_cast<std::size_t>(k)].to_double();
      EXPECT_NEAR(numeric_base.K(i, k), want, 1e-9 * std::max(1.0, std::abs(want))) << "K(" << i << ", " << k << ")";
    }
}

// The robot files whose generated code is committed (the check is exact, so arms whose
// rotations are not exactly orthogonal, URDF rpy ones, are not among them).
INSTANTIATE_TEST_SUITE_P(Robots, ExactK, ::testing::Values("puma600", "stanford", "puma560", "puma560_mdh", "panda_mdh"));

}  // namespace
