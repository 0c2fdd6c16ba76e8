// The Coriolis matrix (coriolis_matrix.hpp): C qd = h, dD/dt - 2C skew-symmetric, and C equal to
// the Christoffel form computed here from finite differences of D(q) alone, on every robot file
// and on random arms of both conventions.
#include "test_support.hpp"
#include "dyngen/coriolis_matrix.hpp"
#include "dyngen/robot_file.hpp"

namespace dyngen_test {
namespace {

// dD/dq_m by central differences of the interpreted D(q).
Mat partial_D(const Model& m, const Vec& q, int joint, double step) {
  Vec plus = q, minus = q;
  plus[joint] += step;
  minus[joint] -= step;
  return (dyngen::inertia_matrix(m, plus) - dyngen::inertia_matrix(m, minus)) / (2 * step);
}

double scale_of(const Mat& M) { return std::max(1.0, M.cwiseAbs().maxCoeff()); }

void expect_coriolis_matrix_properties(const RobotDescription& r, std::mt19937& rng, int states) {
  const Model m = model_of(r);
  const int n = r.dof();
  for (int k = 0; k < states; ++k) {
    const State s = random_state(r, rng);
    const Mat C = dyngen::coriolis_matrix(m, s.q, s.qd);
    const Vec h = dyngen::coriolis_centrifugal(m, s.q, s.qd);
    ASSERT_TRUE(vectors_near(h, C * s.qd, 1e-10)) << "C qd = h, " << describe(r, s, k);

    constexpr double step = 1e-5;
    std::vector<Mat> dD;
    for (int j = 0; j < n; ++j) dD.push_back(partial_D(m, s.q, j, step));
    Mat D_dot = Mat::Zero(n, n), christoffel = Mat::Zero(n, n);
    for (int j = 0; j < n; ++j) D_dot += dD[static_cast<std::size_t>(j)] * s.qd[j];
    for (int i = 0; i < n; ++i)
      for (int a = 0; a < n; ++a)
        for (int j = 0; j < n; ++j) {
          const auto uj = static_cast<std::size_t>(j), ua = static_cast<std::size_t>(a), ui = static_cast<std::size_t>(i);
          christoffel(i, a) += 0.5 * (dD[uj](i, a) + dD[ua](i, j) - dD[ui](a, j)) * s.qd[j];
        }
    const Mat N = D_dot - 2 * C;
    const double tolerance = 1e-7 * scale_of(D_dot);
    ASSERT_LE((N + N.transpose()).cwiseAbs().maxCoeff(), tolerance) << "dD/dt - 2C skew, " << describe(r, s, k);
    ASSERT_LE((christoffel - C).cwiseAbs().maxCoeff(), 1e-7 * scale_of(christoffel))
        << "Christoffel symbols of D, " << describe(r, s, k);
  }
}

TEST(CoriolisMatrix, EveryRobotFile) {
  Seeded seeded(1201);
  for (const auto& file : robot_files()) {
    SCOPED_TRACE(file.string());
    expect_coriolis_matrix_properties(dyngen::load_robot_file(file.string()).robot, seeded.rng, 50);
  }
}

TEST(CoriolisMatrix, RandomArmsInBothConventions) {
  Seeded seeded(1202);
  for (Convention c : {Convention::standard, Convention::modified})
    for (int a = 0; a < 10; ++a) expect_coriolis_matrix_properties(random_arm(seeded.rng, c, a), seeded.rng, 10);
}

TEST(CoriolisMatrix, IsNotJustAnyFactorizationOfH) {
  // h = C qd does not determine C (C + S with S qd = 0 gives h as well); the skew-symmetry is
  // what singles out the Christoffel form. The check rejects another factorization of h, the
  // rank-one h qd^T / |qd|^2, so it can fail.
  const RobotDescription r = puma600();
  const Model m = model_of(r);
  std::mt19937 rng(7);
  const State s = random_state(r, rng);
  const Vec h = dyngen::coriolis_centrifugal(m, s.q, s.qd);
  const Mat rank_one = h * s.qd.transpose() / s.qd.squaredNorm();
  ASSERT_TRUE(vectors_near(h, rank_one * s.qd, 1e-10));
  Mat D_dot = Mat::Zero(r.dof(), r.dof());
  for (int j = 0; j < r.dof(); ++j) D_dot += partial_D(m, s.q, j, 1e-5) * s.qd[j];
  const Mat N = D_dot - 2 * rank_one;
  EXPECT_GT((N + N.transpose()).cwiseAbs().maxCoeff(), 1e-3 * scale_of(D_dot)) << "the skew check can fail";
}

}  // namespace
}  // namespace dyngen_test
