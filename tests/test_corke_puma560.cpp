// robots/puma560.toml against Peter Corke's Robotics Toolbox: the torques its rne gives for its
// Puma560 model, motor inertia, viscous and Coulomb friction included, as its own unit tests
// assert them (to 4 decimals):
//   python: robotics-toolbox-python tests/test_DHRobot.py (commit 2227105a), test_rne,
//           test_gravload, test_inertia, test_coriolis, with qn = [0, pi/4, pi, 0, pi/4, 0];
//   matlab: robotics-toolbox-matlab unit_test/SerialLinkTest.m (commit 38f19609), rne_test and
//           gravload_test, with its own qn = [0 pi/4 -pi 1 pi/4 0].
// Every formulation, interpreted and generated, is held to them.
#include <numbers>

#include "dyngen/coriolis_matrix.hpp"
#include "dyngen/formulations.hpp"
#include "dyngen/robot_file.hpp"
#include "generated_registry.hpp"
#include "test_support.hpp"

namespace dyngen_test {
namespace {

constexpr double kToolboxDecimals = 1.5e-4;  // the toolbox's tests: assert_array_almost_equal(decimal=4)
constexpr double pi = std::numbers::pi;

struct Case {
  const char* source;
  std::array<double, 6> q, qd, qdd, tau;
};

const std::array<double, 6> qn_python{0, pi / 4, pi, 0, pi / 4, 0};
const std::array<double, 6> qn_matlab{0, pi / 4, -pi, 1, pi / 4, 0};
const std::array<double, 6> zero{}, one{1, 1, 1, 1, 1, 1};

const Case kCases[] = {
    {"python test_rne t0", qn_python, zero, zero, {-0.0000, 31.6399, 6.0351, 0.0000, 0.0283, 0}},
    {"python test_rne t1", qn_python, zero, one, {3.35311, 36.0025, 7.42596, 0.190043, 0.203441, 0.194133}},
    {"python test_rne t2", qn_python, one, one, {32.4952, 60.867, 17.7436, 1.45452, 1.29911, 0.713781}},
    {"python test_rne t3", qn_python, one, zero, {29.1421, 56.5044, 16.3528, 1.26448, 1.12392, 0.519648}},
    {"matlab rne_test", qn_matlab, {0, 1, 0, 0, 2, 0}, {0, 1, 0, 0, 2, 0},
     {-0.9748, 59.1306, 5.9889, -0.0108, 1.8872, 0.0001}},
    {"matlab gravload_test", qn_matlab, zero, zero, {-0.0000, 31.6334, 6.0286, -0.0119, 0.0218, 0}},
    {"matlab gravload_test 2", {0, pi / 2, -pi, 1, pi / 2, 0}, zero, zero, {0.0000, 7.7198, 8.7439, -0.0238, -0.0000, 0}},
};

Vec vec(const std::array<double, 6>& a) { return Eigen::Map<const Eigen::Matrix<double, 6, 1>>(a.data()); }

RobotDescription puma560() {
  return dyngen::load_robot_file(std::string(DYNGEN_SOURCE_DIR) + "/robots/puma560.toml").robot;
}

void expect_toolbox(const Vec& want, const Vec& got, const std::string& what) {
  for (int i = 0; i < 6; ++i) EXPECT_NEAR(got[i], want[i], kToolboxDecimals) << what << ", joint " << i + 1;
}

TEST(CorkePuma560, EveryFormulationGivesTheToolboxsRne) {
  const Model m = model_of(puma560());
  for (const Case& c : kCases)
    for (dyngen::Formulation f : dyngen::kFormulations)
      expect_toolbox(vec(c.tau), dyngen::inverse_dynamics(f, m, vec(c.q), vec(c.qd), vec(c.qdd)),
                     std::string(c.source) + ", " + std::string(dyngen::name(f)));
}

TEST(CorkePuma560, WithoutGravityAsTheToolboxsTestRneT4) {
  RobotDescription r = puma560();
  r.gravity = {0, 0, 0};
  const Model m = model_of(r);
  for (dyngen::Formulation f : dyngen::kFormulations)
    expect_toolbox(vec({32.4952, 29.2271, 11.7085, 1.45452, 1.27086, 0.713781}),
                   dyngen::inverse_dynamics(f, m, vec(qn_python), vec(one), vec(one)), std::string(dyngen::name(f)));
}

TEST(CorkePuma560, GeneratedFunctionsGiveTheToolboxsRne) {
  const GeneratedArm* arm = nullptr;
  for (const GeneratedArm& a : generated_arms())
    if (a.name == "puma560") arm = &a;
#ifdef DYNGEN_TEST_ARMS_LIMITED
  if (!arm) GTEST_SKIP() << "robots/puma560.toml's code is not built here (DYNGEN_TEST_ARMS)";
#endif
  ASSERT_NE(arm, nullptr) << "robots/puma560.toml is not among the generated arms";
  for (const Case& c : kCases)
    for (std::size_t f = 0; f < dyngen::kFormulations.size(); ++f) {
      std::array<double, 6> tau{};
      arm->d.tau[f](c.q.data(), c.qd.data(), c.qdd.data(), tau.data());
      expect_toolbox(vec(c.tau), vec(tau), std::string(c.source) + ", generated " +
                                                std::string(dyngen::name(dyngen::kFormulations[f])));
    }
}

TEST(CorkePuma560, InertiaMatrixWithRotorInertiasIsTheToolboxs) {
  // python test_inertia: inertia(qn), the rotor inertias G^2 Jm on its diagonal.
  const double want[6][6] = {{3.6594, -0.4044, 0.1006, -0.0025, 0.0000, -0.0000},
                             {-0.4044, 4.4137, 0.3509, 0.0000, 0.0024, 0.0000},
                             {0.1006, 0.3509, 0.9378, 0.0000, 0.0015, 0.0000},
                             {-0.0025, 0.0000, 0.0000, 0.1925, 0.0000, 0.0000},
                             {0.0000, 0.0024, 0.0015, 0.0000, 0.1713, 0.0000},
                             {-0.0000, 0.0000, 0.0000, 0.0000, 0.0000, 0.1941}};
  const Mat D = dyngen::inertia_matrix(model_of(puma560()), vec(qn_python));
  for (int i = 0; i < 6; ++i)
    for (int j = 0; j < 6; ++j) EXPECT_NEAR(D(i, j), want[i][j], kToolboxDecimals) << "D" << i + 1 << j + 1;
}

TEST(CorkePuma560, CoriolisMatrixIsTheToolboxs) {
  // python test_coriolis: coriolis(qn, [1, 2, 3, 1, 2, 3]), friction removed.
  const double want[6][6] = {{-0.1735, -2.0494, -0.1178, -0.0002, -0.0045, 0.0001},
                             {0.6274, 1.1572, 1.9287, -0.0015, -0.0003, -0.0000},
                             {-0.3608, -0.7734, -0.0018, -0.0009, -0.0064, -0.0000},
                             {0.0011, 0.0005, -0.0001, 0.0002, 0.0002, -0.0001},
                             {-0.0002, 0.0028, 0.0046, -0.0002, -0.0000, -0.0000},
                             {0.0001, 0.0000, 0.0000, 0.0000, 0.0000, 0}};
  const Mat C = dyngen::coriolis_matrix(model_of(puma560()), vec(qn_python), vec({1, 2, 3, 1, 2, 3}));
  for (int i = 0; i < 6; ++i)
    for (int j = 0; j < 6; ++j) EXPECT_NEAR(C(i, j), want[i][j], kToolboxDecimals) << "C" << i + 1 << j + 1;
}

}  // namespace
}  // namespace dyngen_test
