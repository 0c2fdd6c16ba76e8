// Forward dynamics and simulation (forward_dynamics.hpp, simulate.hpp): forward(tau(qdd)) = qdd
// on every robot file and random arms, motor terms included; with no friction and tau = 0 the
// RK4 simulation keeps the mechanical energy to 1e-6 relative over 5 s, and with friction it
// does not (so the check can fail).
#include "test_support.hpp"
#include "dyngen/robot_file.hpp"
#include "dyngen/simulate.hpp"

namespace dyngen_test {
namespace {

void expect_forward_inverts_inverse(const RobotDescription& r, std::mt19937& rng, int states) {
  const Model m = model_of(r);
  for (int k = 0; k < states; ++k) {
    const State s = random_state(r, rng);
    const Vec tau = dyngen::improved_newton_euler(m, s.q, s.qd, s.qdd);
    ASSERT_TRUE(vectors_near(s.qdd, dyngen::forward_dynamics(m, s.q, s.qd, tau), 1e-9)) << describe(r, s, k);
  }
}

TEST(ForwardDynamics, InvertsInverseDynamicsOnEveryRobotFile) {
  Seeded seeded(1301);
  for (const auto& file : robot_files()) {
    SCOPED_TRACE(file.string());
    expect_forward_inverts_inverse(dyngen::load_robot_file(file.string()).robot, seeded.rng, 200);
  }
}

TEST(ForwardDynamics, InvertsInverseDynamicsOnRandomArmsWithMotorTerms) {
  Seeded seeded(1302);
  for (Convention c : {Convention::standard, Convention::modified})
    for (int a = 0; a < 20; ++a) expect_forward_inverts_inverse(random_arm(seeded.rng, c, a), seeded.rng, 20);
}

TEST(ForwardDynamics, MechanicalEnergyIsTheIndependentKineticPlusPotential) {
  // Up to a constant: the model leaves out a modified-DH arm's base translation, which moves P only.
  Seeded seeded(1303);
  for (int a = 0; a < 10; ++a) {
    const RobotDescription r = random_arm(seeded.rng, a % 2 ? Convention::modified : Convention::standard, a);
    const State s = random_state(r, seeded.rng), t = random_state(r, seeded.rng);
    const Model m = model_of(r);
    const double want = kinetic_energy(r, s.q, s.qd) + potential_energy(r, s.q) - kinetic_energy(r, t.q, t.qd) -
                        potential_energy(r, t.q);
    const double got = dyngen::mechanical_energy(m, s.q, s.qd) - dyngen::mechanical_energy(m, t.q, t.qd);
    EXPECT_NEAR(got, want, 1e-10 * std::max(1.0, std::abs(want))) << describe(r, s, 0) << describe(r, t, 1);
  }
}

// max |E(t) - E(0)| over the run, relative to the larger of |E(0)| and the largest kinetic energy.
double relative_energy_drift(const Model& m, const std::vector<dyngen::SimulationSample>& run) {
  double drift = 0, scale = std::abs(run.front().energy);
  for (const auto& s : run) {
    drift = std::max(drift, std::abs(s.energy - run.front().energy));
    scale = std::max(scale, 0.5 * s.qd.dot(dyngen::inertia_matrix(m, s.q) * s.qd));
  }
  return drift / scale;
}

TEST(Simulation, WithoutFrictionAndTorquesEnergyDriftsLessThan1e6In5Seconds) {
  Seeded seeded(1304);
  for (const auto& file : robot_files()) {
    SCOPED_TRACE(file.string());
    const RobotDescription r = without_friction_and_armature(dyngen::load_robot_file(file.string()).robot);
    RobotDescription with_rotors = r;  // rotor inertia stores energy but dissipates none
    for (auto& l : with_rotors.links) l.armature = 0.05;
    for (const RobotDescription& arm : {r, with_rotors}) {
      const Model m = model_of(arm);
      const State s = random_state(arm, seeded.rng);
      const auto zero = [n = arm.dof()](double, const Vec&, const Vec&) { return Vec(Vec::Zero(n)); };
      const auto run = dyngen::simulate(m, s.q, Vec(0.5 * s.qd), zero, 1e-3, 5000, 10);
      ASSERT_EQ(run.size(), 501u);
      EXPECT_NEAR(run.back().t, 5.0, 1e-12);
      EXPECT_LT(relative_energy_drift(m, run), 1e-6) << "q0 " << format_vector(s.q);
    }
  }
}

TEST(Simulation, FrictionDissipatesWhatTheEnergyCheckWouldCatch) {
  RobotDescription r = puma600();
  for (std::size_t i = 0; i < 3; ++i) r.links[i].viscous = 0.5;  // not on the wrist: I/b < dt is stiff for RK4
  const Model m = model_of(r);
  std::mt19937 rng(5);
  const State s = random_state(r, rng);
  const auto zero = [](double, const Vec&, const Vec&) { return Vec(Vec::Zero(6)); };
  const auto run = dyngen::simulate(m, s.q, s.qd, zero, 1e-3, 2000, 100);
  EXPECT_GT(relative_energy_drift(m, run), 1e-3);
  EXPECT_LT(run.back().energy, run.front().energy);
}

}  // namespace
}  // namespace dyngen_test
