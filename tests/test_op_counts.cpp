// The counting scalar: it computes what double computes, it counts what Eigen and the templates
// really execute, and the counts it gives the five formulations grow as the seed paper says
// (Lagrange-Euler as n^4, the recursive ones linearly). The published general-n polynomials are
// printed beside ours and the differences recorded, not asserted: the published counts are of
// hand-optimized algorithms, ours of the interpreted templates with every 0 and 1 multiplied out.
#include <array>
#include <string>
#include <thread>
#include <type_traits>

#include "dyngen/op_counter.hpp"
#include "test_support.hpp"

namespace dyngen {
// For gtest's messages.
void PrintTo(const OpTally& t, std::ostream* os) {
  *os << t.mul << " mul, " << t.add << " add, " << t.div << " div, " << t.neg << " neg, " << t.sin << " sin, " << t.cos
      << " cos";
}
}  // namespace dyngen

namespace dyngen_test {
namespace {

using dyngen::count_ops;
using dyngen::Formulation;
using dyngen::OpCount;
using dyngen::OpCountScope;
using dyngen::OpTally;

// One scalar per value, nothing behind it: copying a matrix of OpCount never touches the heap.
static_assert(sizeof(OpCount) == sizeof(double));
static_assert(std::is_trivially_copyable_v<OpCount> && std::is_trivially_destructible_v<OpCount>);

constexpr double kSameFunction = 1e-12;  // relative to max(1, |tau|): only the summation order differs

::testing::AssertionResult tally_is(const OpTally& got, long mul, long add, long div = 0, long neg = 0) {
  if (got.mul == mul && got.add == add && got.div == div && got.neg == neg && got.sin == 0 && got.cos == 0)
    return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << "got " << got.mul << " mul, " << got.add << " add, " << got.div << " div, "
                                       << got.neg << " neg, " << got.sin << " sin, " << got.cos << " cos; expected "
                                       << mul << " mul, " << add << " add, " << div << " div, " << neg << " neg";
}

/// A generic all-revolute arm of n joints: no twist a multiple of 90 deg, every a and d nonzero,
/// offsets, full (positive-definite) inertias with products, viscous friction, tilted gravity.
RobotDescription generic_arm(int n) {
  RobotDescription r;
  r.name = "generic-" + std::to_string(n);
  r.convention = Convention::standard;
  r.gravity = {0.3, -0.4, -9.8};
  for (int i = 0; i < n; ++i) {
    const double k = i;
    r.links.push_back(make_link(R, 25.0 + 37.0 * k, 0.15 + 0.05 * k, 0.12 - 0.01 * k, 10.0 + 7.0 * k, 3.0 - 0.3 * k,
                                {0.05 + 0.01 * k, -0.03, 0.07}, {0.05, 0.06, 0.04, 0.004, -0.003, 0.002},
                                0.2 + 0.05 * k));
  }
  return r;
}

dyngen::JointVector<OpCount> to_op_count(const Vec& v) { return v.cast<OpCount>(); }

OpTally ops_at(Formulation f, const dyngen::Model<OpCount>& arm, const State& s) {
  const auto q = to_op_count(s.q), qd = to_op_count(s.qd), qdd = to_op_count(s.qdd);
  return count_ops([&] { dyngen::inverse_dynamics(f, arm, q, qd, qdd); });
}

// ---------------------------------------------------------------------------------------------
// The scalar

TEST(OpCountScalar, EachOperatorCountsOnceInItsOwnColumnAndKeepsTheDoubleValue) {
  const OpCount a = 1.25, b = -0.5;
  OpCount r;
  EXPECT_TRUE(tally_is(count_ops([&] { r = a * b; }), 1, 0));
  EXPECT_EQ(r.value(), 1.25 * -0.5);
  EXPECT_TRUE(tally_is(count_ops([&] { r = a + b; }), 0, 1));
  EXPECT_EQ(r.value(), 0.75);
  EXPECT_TRUE(tally_is(count_ops([&] { r = a - b; }), 0, 1));  // a subtraction is an addition
  EXPECT_EQ(r.value(), 1.75);
  EXPECT_TRUE(tally_is(count_ops([&] { r = a / b; }), 0, 0, 1));
  EXPECT_EQ(r.value(), -2.5);
  EXPECT_TRUE(tally_is(count_ops([&] { r = -a; }), 0, 0, 0, 1));  // negation, on its own
  EXPECT_EQ(r.value(), -1.25);
  EXPECT_TRUE(tally_is(count_ops([&] { r = +a; }), 0, 0));
  EXPECT_TRUE(tally_is(count_ops([&] {
                         r = a;
                         r += b;
                         r -= b;
                         r *= b;
                         r /= b;
                       }),
                       1, 2, 1));
  EXPECT_EQ(r.value(), 1.25);
}

TEST(OpCountScalar, ConstantsCopiesAndComparisonsAreFree) {
  const OpCount a = 2.0, b = 3.0;
  bool all = false;
  EXPECT_TRUE(tally_is(count_ops([&] {
                         const OpCount c = OpCount(0), d = a;  // Eigen's Scalar(0), a formulation's S(2)
                         all = a < b && a <= b && b > a && b >= a && a != b && c == OpCount(0.0) && d == a;
                       }),
                       0, 0));
  EXPECT_TRUE(all);
}

TEST(OpCountScalar, SinCosCountsOneSinAndOneCosWithDoublesValues) {
  const OpCount q = 0.7;
  dyngen::SinCos<OpCount> sc;
  const OpTally t = count_ops([&] { sc = dyngen::sin_cos(q); });
  EXPECT_EQ(t.sin, 1);
  EXPECT_EQ(t.cos, 1);
  EXPECT_EQ(t.mul + t.add + t.div + t.neg, 0);
  const dyngen::SinCos<double> expected = dyngen::sin_cos(0.7);  // double: one sincos call
  EXPECT_EQ(sc.s.value(), expected.s);
  EXPECT_EQ(sc.c.value(), expected.c);
}

TEST(OpCountScope, ResetsOnEntryAndNestedScopesStillCountInTheOuter) {
  const OpCount a = 1.0, b = 2.0;
  OpCount r;
  r = a * b;  // before any scope: not seen below
  OpCountScope outer;
  r = a + b;
  {
    OpCountScope inner;
    r = a * b;
    r = a * b;
    EXPECT_TRUE(tally_is(inner.tally(), 2, 0));
  }
  EXPECT_TRUE(tally_is(outer.tally(), 2, 1));
}

TEST(OpCountScope, TalliesAreThreadLocal) {
  const OpCount a = 1.0, b = 2.0;
  OpCountScope here;
  OpTally there;
  std::thread worker([&] {
    OpCountScope scope;
    OpCount r = a * b;
    r = r * b;
    there = scope.tally();
  });
  worker.join();
  EXPECT_TRUE(tally_is(there, 2, 0));
  EXPECT_TRUE(tally_is(here.tally(), 0, 0));
}

// ---------------------------------------------------------------------------------------------
// What Eigen does on the scalar

// Fixed-size products and reductions start from the first product (Eigen's Redux.h and its
// coefficient-based product), so they cost exactly the textbook counts: no 0 + a*b.
TEST(OpCountEigen, FixedSizeProductsAndReductionsStartFromTheFirstTerm) {
  dyngen::Mat3<OpCount> A;
  dyngen::Mat4<OpCount> B, C;
  dyngen::Vec3<OpCount> v(1.0, 2.0, 3.0), w(-4.0, 5.0, 0.5);
  dyngen::Vec4<OpCount> x(1.0, -2.0, 3.0, 0.25);
  for (int i = 0; i < 9; ++i) A(i) = 1.0 + 0.5 * i;
  for (int i = 0; i < 16; ++i) {
    B(i) = 0.2 * i - 1.0;
    C(i) = 1.5 - 0.1 * i;
  }
  dyngen::Vec3<OpCount> v3;
  dyngen::Vec4<OpCount> v4;
  dyngen::Mat3<OpCount> m3;
  dyngen::Mat4<OpCount> m4;
  OpCount s;
  EXPECT_TRUE(tally_is(count_ops([&] { v3 = A * v; }), 9, 6));
  EXPECT_TRUE(tally_is(count_ops([&] { v3 = A.transpose() * v; }), 9, 6));
  EXPECT_TRUE(tally_is(count_ops([&] { m3 = A * A; }), 27, 18));
  EXPECT_TRUE(tally_is(count_ops([&] { v4 = B * x; }), 16, 12));
  EXPECT_TRUE(tally_is(count_ops([&] { m4 = B * C; }), 64, 48));
  EXPECT_TRUE(tally_is(count_ops([&] { m3 = v * w.transpose(); }), 9, 0));
  EXPECT_TRUE(tally_is(count_ops([&] { s = v.dot(w); }), 3, 2));
  EXPECT_TRUE(tally_is(count_ops([&] { v3 = v.cross(w); }), 6, 3));
  EXPECT_TRUE(tally_is(count_ops([&] { s = B.trace(); }), 0, 3));
  EXPECT_TRUE(tally_is(count_ops([&] { s = B.cwiseProduct(C).sum(); }), 16, 15));
  EXPECT_TRUE(tally_is(count_ops([&] { v3 = -v; }), 0, 0, 0, 3));
  // A scalar factor is applied once per coefficient, and the product's operand is evaluated once,
  // not once per use: 16 (2 B) + 64 (product) + 16 (times x0).
  EXPECT_TRUE(tally_is(count_ops([&] { m4 = OpCount(2) * B * C * x(0); }), 96, 48));
  // The values are double's.
  const Eigen::Matrix4d Bd = B.cast<double>(), Cd = C.cast<double>();
  EXPECT_TRUE(((B * C).cast<double>() - Bd * Cd).cwiseAbs().maxCoeff() < 1e-14);
  EXPECT_EQ(v.cross(w).cast<double>(), Eigen::Vector3d(1.0, 2.0, 3.0).cross(Eigen::Vector3d(-4.0, 5.0, 0.5)));
}

// Eigen decides from NumTraits' costs whether an operand used several times is evaluated once
// into a temporary or recomputed at each use, so the costs change the count (with the symbolic
// scalar's costs, improved N-E would count 3 mul and 3 add per joint fewer). OpCount has double's
// costs, so it takes double's decisions: in a cross product each operand coefficient is read
// twice, and a scaled operand is rescaled at each read, as in v.cross(z0 * qd).
static_assert(int(Eigen::NumTraits<OpCount>::ReadCost) == int(Eigen::NumTraits<double>::ReadCost) &&
              int(Eigen::NumTraits<OpCount>::AddCost) == int(Eigen::NumTraits<double>::AddCost) &&
              int(Eigen::NumTraits<OpCount>::MulCost) == int(Eigen::NumTraits<double>::MulCost));

TEST(OpCountEigen, CrossProductRecomputesAScaledOperandAtEachUseAsForDouble) {
  const dyngen::Vec3<OpCount> v(1.0, 2.0, 3.0), w(-4.0, 5.0, 0.5);
  const OpCount s = 2.0;
  dyngen::Vec3<OpCount> r;
  EXPECT_TRUE(tally_is(count_ops([&] { r = v.cross(w * s); }), 6 + 6, 3));
  EXPECT_EQ(r.cast<double>(), Eigen::Vector3d(1.0, 2.0, 3.0).cross(2.0 * Eigen::Vector3d(-4.0, 5.0, 0.5)));
}

// A joint-space matrix times a joint-space vector (dynamic size, capacity kMaxDof) is not the
// coefficient-based product but Eigen's GEMV (GeneralProduct.h): the result is zeroed, alpha = 1
// is combined with the operands' scalar factors (alpha * 1 * 1: 2 mul), each row accumulates from
// 0 (n mul, n add) and is added to the result times alpha (1 mul, 1 add). So n^2 + n + 2 mul and
// n^2 + n add, where n^2 and n^2 - n would do. Lagrange-Euler's D qdd pays this.
TEST(OpCountEigen, JointSpaceMatrixVectorProductAccumulatesFromZeroAndScalesByOne) {
  for (int n = 2; n <= dyngen::kMaxDof; ++n) {
    SCOPED_TRACE("n = " + std::to_string(n));
    dyngen::JointMatrix<OpCount> D(n, n);
    dyngen::JointVector<OpCount> q(n), r;
    for (int i = 0; i < n * n; ++i) D(i) = 0.5 + 0.25 * i;
    for (int i = 0; i < n; ++i) q(i) = 1.0 - 0.375 * i;
    EXPECT_TRUE(tally_is(count_ops([&] { r = D * q; }), long(n) * n + n + 2, long(n) * n + n));
    EXPECT_TRUE(vectors_near(D.cast<double>() * q.cast<double>(), r.cast<double>(), 1e-15));
  }
}

// ---------------------------------------------------------------------------------------------
// The formulations on the counting scalar

TEST(OpCountFormulations, ComputeTheSameTorquesAsDoubleOnPuma600AndRandomArms) {
  Seeded seeded(5001);
  std::vector<RobotDescription> arms = {puma600(), generic_arm(6)};
  for (Convention c : {Convention::standard, Convention::modified})
    for (int a = 0; a < 3; ++a) arms.push_back(random_arm(seeded.rng, c, a));
  for (const RobotDescription& r : arms) {
    const Model m = model_of(r);
    const dyngen::Model<OpCount> mc = dyngen::build_model<OpCount>(r);
    for (int k = 0; k < 10; ++k) {
      const State s = random_state(r, seeded.rng);
      for (Formulation f : dyngen::kFormulations) {
        const Vec expected = dyngen::inverse_dynamics(f, m, s.q, s.qd, s.qdd);
        const Vec got =
            dyngen::inverse_dynamics(f, mc, to_op_count(s.q), to_op_count(s.qd), to_op_count(s.qdd)).cast<double>();
        ASSERT_TRUE(vectors_near(expected, got, kSameFunction)) << dyngen::name(f) << ", " << describe(r, s, k) << "\n"
                                                                << describe_arm(r);
      }
    }
  }
}

// interpreted_ops counts one torque evaluation: the same count at any state, and nothing of
// build_model (which does arithmetic of its own).
TEST(OpCountFormulations, InterpretedOpsCountsOneTorqueEvaluationAtAnyState) {
  Seeded seeded(5002);
  for (const RobotDescription& r : {puma600(), stanford_like(), modified_dh_arm(), generic_arm(4)}) {
    SCOPED_TRACE(r.name);
    dyngen::Model<OpCount> mc;
    const OpTally building = count_ops([&] { mc = dyngen::build_model<OpCount>(r); });
    EXPECT_GT(building.mul, 0);
    for (Formulation f : dyngen::kFormulations) {
      const OpTally once = dyngen::interpreted_ops(f, r);
      EXPECT_GT(once.mul, 0) << dyngen::name(f);
      for (int k = 0; k < 3; ++k) EXPECT_EQ(ops_at(f, mc, random_state(r, seeded.rng)), once) << dyngen::name(f);
    }
  }
}

// The interpreted templates multiply out every 0 and 1 (that is the generator's job to fold), so
// the count depends on the joint types only: the PUMA-600, with its right-angle twists and zero
// lengths, costs exactly what a generic six-revolute arm costs.
TEST(OpCountFormulations, CountsDependOnTheJointTypesNotOnTheGeometry) {
  for (Formulation f : dyngen::kFormulations)
    EXPECT_EQ(dyngen::interpreted_ops(f, puma600()), dyngen::interpreted_ops(f, generic_arm(6))) << dyngen::name(f);
}

// The templates branch on the joint type, so a prismatic joint changes the count; this is why the
// growth fits below use all-revolute arms. Recorded per formulation: the cost of turning joint k
// of the generic six-joint arm prismatic.
TEST(OpCountFormulations, APrismaticJointChangesTheCount) {
  std::printf("[ op count ] all-revolute generic 6-joint arm vs the same arm with joint k prismatic (mul/add)\n");
  for (Formulation f : dyngen::kFormulations) {
    const OpTally revolute = dyngen::interpreted_ops(f, generic_arm(6));
    std::printf("[ op count ] %-24s all R %7ld/%7ld", std::string(dyngen::name(f)).c_str(), revolute.mul, revolute.add);
    for (int k = 0; k < 6; ++k) {
      RobotDescription r = generic_arm(6);
      r.links[static_cast<std::size_t>(k)].joint = P;
      const OpTally t = dyngen::interpreted_ops(f, r);
      std::printf("  P%d %+6ld/%+6ld", k + 1, t.mul - revolute.mul, t.add - revolute.add);
      EXPECT_NE(t, revolute) << dyngen::name(f) << ", joint " << k + 1 << " prismatic";
      EXPECT_EQ(t.sin, revolute.sin) << "sin_cos is called for every joint, prismatic too";
    }
    std::printf("\n");
  }
}

// ---------------------------------------------------------------------------------------------
// Growth in n, all-revolute generic arms of 2..7 joints

constexpr int kFirstN = 2, kLastN = 7, kPoints = kLastN - kFirstN + 1;
using Series = std::array<long, kPoints>;

struct Counts {
  Series mul{}, add{}, div{}, neg{}, sin{}, cos{};
};

Counts counts_over_n(Formulation f) {
  Counts c;
  for (int n = kFirstN; n <= kLastN; ++n) {
    const OpTally t = dyngen::interpreted_ops(f, generic_arm(n));
    const auto k = static_cast<std::size_t>(n - kFirstN);
    c.mul[k] = t.mul;
    c.add[k] = t.add;
    c.div[k] = t.div;
    c.neg[k] = t.neg;
    c.sin[k] = t.sin;
    c.cos[k] = t.cos;
  }
  return c;
}

/// The order-th forward differences of s (kPoints - order of them).
std::vector<long> differences(const Series& s, int order) {
  std::vector<long> d(s.begin(), s.end());
  for (int k = 0; k < order; ++k) {
    for (std::size_t i = 0; i + 1 < d.size(); ++i) d[i] = d[i + 1] - d[i];
    d.pop_back();
  }
  return d;
}

std::string str(const std::vector<long>& d) {
  std::string s;
  for (long x : d) s += (s.empty() ? "" : ", ") + std::to_string(x);
  return "[" + s + "]";
}

/// s is exactly a + b n over n = 2..7 (all second differences zero); the slope is b.
::testing::AssertionResult exactly_linear(const Series& s) {
  const std::vector<long> d2 = differences(s, 2);
  for (long x : d2)
    if (x != 0) return ::testing::AssertionFailure() << "second differences " << str(d2) << " over n = 2..7";
  return ::testing::AssertionSuccess() << "slope " << s[1] - s[0];
}

/// s is exactly a polynomial of degree 4 in n over n = 2..7: the fourth differences are one
/// positive constant (so the fifth is zero).
::testing::AssertionResult exactly_quartic(const Series& s) {
  const std::vector<long> d4 = differences(s, 4), d5 = differences(s, 5);
  if (d4.front() <= 0 || d5 != std::vector<long>{0})
    return ::testing::AssertionFailure() << "fourth differences " << str(d4) << ", fifth " << str(d5)
                                         << " over n = 2..7";
  return ::testing::AssertionSuccess();
}

void expect_linear_in_n(Formulation f) {
  SCOPED_TRACE(std::string(dyngen::name(f)));
  const Counts c = counts_over_n(f);
  EXPECT_TRUE(exactly_linear(c.mul));
  EXPECT_TRUE(exactly_linear(c.add));
  EXPECT_TRUE(exactly_linear(c.neg));
  EXPECT_EQ(c.div, Series{});                  // no formulation divides
  for (std::size_t k = 0; k < kPoints; ++k) {  // one sin_cos per joint
    EXPECT_EQ(c.sin[k], long(k) + kFirstN);
    EXPECT_EQ(c.cos[k], long(k) + kFirstN);
  }
}

TEST(OpCountGrowth, ImprovedNewtonEulerIsExactlyLinearInN) { expect_linear_in_n(Formulation::improved_newton_euler); }

TEST(OpCountGrowth, RecursiveLagrangeAndBaseFrameNewtonEulerAreExactlyLinearInN) {
  for (Formulation f :
       {Formulation::recursive_lagrange, Formulation::recursive_lagrange_3x3, Formulation::newton_euler})
    expect_linear_in_n(f);
}

TEST(OpCountGrowth, LagrangeEulerIsExactlyAQuarticInN) {
  const Counts c = counts_over_n(Formulation::lagrange_euler);
  EXPECT_TRUE(exactly_quartic(c.mul)) << "mul";
  EXPECT_TRUE(exactly_quartic(c.add)) << "add";
  EXPECT_EQ(c.div, Series{});
  // Not one sin_cos per joint: the chain loop rebuilds {b-1}A_b, with its sin_cos, for every
  // {a}A_b, a < b, so n (n + 1) / 2 of them.
  for (std::size_t k = 0; k < kPoints; ++k) {
    const long n = long(k) + kFirstN;
    EXPECT_EQ(c.sin[k], n * (n + 1) / 2);
    EXPECT_EQ(c.cos[k], n * (n + 1) / 2);
  }
  std::printf("[ op count ] lagrange_euler: 4th differences mul %s add %s (leading coefficients %.4g n^4, %.4g n^4)\n",
              str(differences(c.mul, 4)).c_str(), str(differences(c.add, 4)).c_str(),
              double(differences(c.mul, 4).front()) / 24.0, double(differences(c.add, 4).front()) / 24.0);
}

// ---------------------------------------------------------------------------------------------
// Beside the published counts (Hollerbach 1980; Luh, Walker & Paul 1980)
//
// Ours are higher, for reasons of the interpreted templates, not of the counter: every product
// with a 0 or 1 is done (z0 * qd, Q as a row shuffle with negations, the identity R_{n+1} at the
// free tip, omega_0 = 0 at the base), {i-1}R_i is a full 3x3 product Rot(z, q) C_i instead of the
// DH closed form, p*_i and the 4x4 pseudo-inertia J_i are recomputed at each use (Lagrange-Euler
// recomputes J_j in its innermost loop, rebuilds U_ijk for every (j, k, m), and rebuilds each
// {b-1}A_b for every {a}A_b), and D qdd goes through Eigen's GEMV. Folding these is the
// generator's job; its op counts are tested with the generated code.

struct Published {
  Formulation f;
  const char* source;
  long mul_slope, mul_intercept, add_slope, add_intercept;  // 0 slope: only the n = 6 value is given
};
constexpr Published kPublished[] = {
    {Formulation::lagrange_euler, "Uicker/Kahn L-E (n = 6 only)", 0, 66271, 0, 51548},
    {Formulation::recursive_lagrange, "Hollerbach 4x4 830n-592, 675n-464", 830, -592, 675, -464},
    {Formulation::recursive_lagrange_3x3, "Hollerbach 3x3 412n-277, 320n-201", 412, -277, 320, -201},
    {Formulation::newton_euler, "(none published for base-frame N-E)", 0, 0, 0, 0},
    {Formulation::improved_newton_euler, "Luh-Walker-Paul 150n-48, 131n-48", 150, -48, 131, -48},
};

bool has_polynomial(const Published& p) { return p.mul_slope != 0; }
bool has_value_at(const Published& p, int n) { return has_polynomial(p) || (n == 6 && p.mul_intercept != 0); }
long published_mul(const Published& p, int n) { return p.mul_slope * n + p.mul_intercept; }
long published_add(const Published& p, int n) { return p.add_slope * n + p.add_intercept; }

// Prints our counts beside the published ones (the record), and holds each to within a factor of
// two of its published figure at every n where one exists: a counter that lost Eigen's kernels or
// counted them twice would leave that band, as would a template that computed something else.
TEST(OpCountPublished, OurCountsStayWithinAFactorOfTwoOfThePublishedOnes) {
  std::printf("[ op count ] interpreted templates on all-revolute generic arms vs published general-n counts\n");
  std::printf("[ op count ] %-24s %2s %9s %9s %8s   %9s %9s %8s %6s %4s %4s  %s\n", "formulation", "n", "ours mul",
              "publ mul", "diff", "ours add", "publ add", "diff", "neg", "sin", "cos", "published");
  for (const Published& p : kPublished) {
    const Counts c = counts_over_n(p.f);
    const std::string fname(dyngen::name(p.f));
    for (int n = kFirstN; n <= kLastN; ++n) {
      const auto k = static_cast<std::size_t>(n - kFirstN);
      if (has_value_at(p, n)) {
        const long pm = published_mul(p, n), pa = published_add(p, n);
        EXPECT_GE(2 * c.mul[k], pm) << fname << " n = " << n;
        EXPECT_LE(c.mul[k], 2 * pm) << fname << " n = " << n;
        EXPECT_GE(2 * c.add[k], pa) << fname << " n = " << n;
        EXPECT_LE(c.add[k], 2 * pa) << fname << " n = " << n;
        std::printf("[ op count ] %-24s %2d %9ld %9ld %+8ld   %9ld %9ld %+8ld %6ld %4ld %4ld  %s\n", fname.c_str(), n,
                    c.mul[k], pm, c.mul[k] - pm, c.add[k], pa, c.add[k] - pa, c.neg[k], c.sin[k], c.cos[k], p.source);
      } else {
        std::printf("[ op count ] %-24s %2d %9ld %9s %8s   %9ld %9s %8s %6ld %4ld %4ld  %s\n", fname.c_str(), n,
                    c.mul[k], "-", "-", c.add[k], "-", "-", c.neg[k], c.sin[k], c.cos[k], p.source);
      }
      if (n == 6) {
        RecordProperty(fname + "_n6_mul", std::to_string(c.mul[k]));
        RecordProperty(fname + "_n6_add", std::to_string(c.add[k]));
        RecordProperty(fname + "_n6_neg", std::to_string(c.neg[k]));
        if (has_value_at(p, n)) {
          RecordProperty(fname + "_n6_mul_minus_published", std::to_string(c.mul[k] - published_mul(p, n)));
          RecordProperty(fname + "_n6_add_minus_published", std::to_string(c.add[k] - published_add(p, n)));
        }
      }
    }
    if (has_polynomial(p))
      std::printf("[ op count ] %-24s    per joint: ours %ld mul, %ld add; published %ld mul, %ld add\n", fname.c_str(),
                  c.mul[1] - c.mul[0], c.add[1] - c.add[0], p.mul_slope, p.add_slope);
  }
}

// A sanity bound, not a claim about the paper: per link, our improved N-E does the same vector
// operations as Luh-Walker-Paul's (two 3x3 rotations each of omega, omega-dot, v-dot, f, n; six
// cross products; two inertia products), only without exploiting z0 = (0, 0, 1) or the structure
// of the DH rotation, which can cost extra but never doubles the total. A counter that missed the
// operations inside Eigen's kernels, or counted some twice, would leave the factor-of-2 band.
TEST(OpCountPublished, ImprovedNewtonEulerCostPerJointIsWithinAFactorOfTwoOfLuhWalkerPaul) {
  const Counts c = counts_over_n(Formulation::improved_newton_euler);
  const long mul_slope = c.mul[1] - c.mul[0], add_slope = c.add[1] - c.add[0];
  EXPECT_GE(mul_slope, 150 / 2);
  EXPECT_LE(mul_slope, 150 * 2);
  EXPECT_GE(add_slope, 131 / 2);
  EXPECT_LE(add_slope, 131 * 2);
}

}  // namespace
}  // namespace dyngen_test
