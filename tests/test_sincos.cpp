// The builtin joint trigonometry (runtime/include/dyngen/sincos.hpp, the kernel that
// `dyngen generate --trig builtin` prints into the generated code) against a binary128
// reference (libquadmath's sincosq): at most 2 ulp in double and in float over |q| <= 1e4 rad,
// on random angles, edge cases, and the libm fallback beyond the reduction's range; both
// reductions (exact two-sums, and fused multiply-adds, which the generated code takes where the
// target has them: std::fma is correctly rounded here too, so these are the target's results).
// 2e5 random angles per type here; DYNGEN_SINCOS_SAMPLES=10000000 runs the long sweep.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include "dyngen/quad.hpp"
#include "dyngen/sincos.hpp"
#include "test_support.hpp"

namespace {

constexpr double kMaxUlp = 2.0;  // the documented bound
constexpr int kLanes = 8;        // angles per kernel call, as a generated function passes them

long samples() {
  const char* env = std::getenv("DYNGEN_SINCOS_SAMPLES");
  return env ? std::strtol(env, nullptr, 10) : 200000;
}

// |got - exact| in units of the last place of T at exact (subnormal spacing below the normals).
template <class T> double ulp_error(T got, __float128 exact) {
  if (std::isnan(got)) return std::numeric_limits<double>::infinity();
  const __float128 a = fabsq(exact);
  int e = 0;
  frexpq(a, &e);  // a = f 2^e, 0.5 <= f < 1: an ulp of T there is 2^(e - digits)
  e = std::max(e, std::numeric_limits<T>::min_exponent);
  const __float128 ulp = ldexpq(1, e - std::numeric_limits<T>::digits);
  return static_cast<double>(fabsq(static_cast<__float128>(got) - exact) / ulp);
}

template <class T> struct Worst {
  double ulp = 0;
  T at = 0;
  const char* what = "";
  void take(double u, T x, const char* w) {
    if (u > ulp) ulp = u, at = x, what = w;
  }
};

enum class Reduction { exact, fma };
const char* name(Reduction r) { return r == Reduction::fma ? "fma" : "exact"; }

template <class T, int N> void kernel(Reduction r, const T (&q)[N], T (&s)[N], T (&c)[N]) {
  if (r == Reduction::fma)
    dyngen::dyngen_sincos_fma(q, s, c);
  else
    dyngen::dyngen_sincos_exact(q, s, c);
}

// Runs the kernel on the angles kLanes at a time and keeps the largest error of sin and cos.
template <class T> Worst<T> check(const std::vector<T>& angles, Reduction reduction) {
  Worst<T> worst;
  for (std::size_t first = 0; first < angles.size(); first += kLanes) {
    T q[kLanes] = {}, s[kLanes], c[kLanes];
    const std::size_t n = std::min<std::size_t>(kLanes, angles.size() - first);
    for (std::size_t i = 0; i < n; ++i) q[i] = angles[first + i];
    kernel(reduction, q, s, c);
    for (std::size_t i = 0; i < n; ++i) {
      __float128 es, ec;
      sincosq(static_cast<__float128>(q[i]), &es, &ec);
      worst.take(ulp_error(s[i], es), q[i], "sin");
      worst.take(ulp_error(c[i], ec), q[i], "cos");
    }
  }
  return worst;
}

template <class T> std::vector<T> random_angles(long count, double range, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> uniform(-range, range);
  std::uniform_real_distribution<double> exponent(-30, std::log2(range));
  std::vector<T> v;
  for (long i = 0; i < count; ++i) {
    // Half uniform in [-range, range], half log-uniform in magnitude: small angles are where
    // sin q ~ q needs every bit.
    const double x = i % 2 ? uniform(rng) : std::copysign(std::exp2(exponent(rng)), uniform(rng));
    v.push_back(static_cast<T>(x));
  }
  return v;
}

// Edge cases: +-0, subnormals, the smallest normals, and the representable angles nearest to
// every multiple of pi/4 up to 1e4 (and near the kernel's limit), where the reduced argument
// cancels to a few bits of q; plus 1000 multiples near the largest |q| of the range.
template <class T> std::vector<T> edge_angles() {
  using L = std::numeric_limits<T>;
  // 252.898209f is the float closest to a multiple of pi/2 (2^-27.8 away) below the float limit.
  std::vector<T> v = {T(0), -T(0), L::denorm_min(), -L::denorm_min(), L::min(), -L::min(),
                      L::min() / 3, -L::min() / 7, L::epsilon(), T(1), T(-1), T(252.898209f), T(-252.898209f)};
  auto near = [&](__float128 x) {
    const T t = static_cast<T>(x);  // nearest, and its neighbours
    for (T y : {std::nextafter(t, -L::infinity()), t, std::nextafter(t, L::infinity())}) v.push_back(y), v.push_back(-y);
  };
  const __float128 pio4 = acosq(-1) / 4;
  for (int k = 1; k * 0.785398 <= 1e4; ++k) near(k * pio4);
  const double limit = dyngen::dyngen_sincos_constants<T>::limit;
  for (int k = 0; k < 1000; ++k) near(static_cast<__float128>(static_cast<long>(limit / 0.7853981633974483) - k) * pio4);
  return v;
}

template <class T> void expect_within_bound(const Worst<T>& w, const std::string& where) {
  EXPECT_LE(w.ulp, kMaxUlp) << where << ": " << w.what << "(" << static_cast<double>(w.at) << ") is " << w.ulp << " ulp off";
  std::printf("%s: max %.3f ulp (%s at %.17g)\n", where.c_str(), w.ulp, w.what, static_cast<double>(w.at));
}

template <class T> void random_within_bound(const char* type, Reduction reduction) {
  const unsigned seed = dyngen_test::test_seed(14);
  const Worst<T> w = check(random_angles<T>(samples(), 1e4, seed), reduction);
  expect_within_bound(w, std::string(type) + ", " + name(reduction) + ", |q| <= 1e4, " + std::to_string(samples()) +
                             " random angles");
}

TEST(BuiltinSinCos, DoubleWithinTwoUlpOfBinary128) {
  random_within_bound<double>("double", Reduction::exact);
  random_within_bound<double>("double", Reduction::fma);
}
TEST(BuiltinSinCos, FloatWithinTwoUlpOfBinary128) {
  random_within_bound<float>("float", Reduction::exact);
  random_within_bound<float>("float", Reduction::fma);
}

TEST(BuiltinSinCos, EdgeCasesWithinTwoUlp) {
  for (Reduction r : {Reduction::exact, Reduction::fma}) {
    const std::string how = std::string(", ") + name(r);
    expect_within_bound(check(edge_angles<double>(), r), "double" + how + ", edge cases");
    expect_within_bound(check(edge_angles<float>(), r), "float" + how + ", edge cases");
    // Up to the limit of the reduction, with fewer samples.
    expect_within_bound(check(random_angles<double>(20000, dyngen::dyngen_sincos_constants<double>::limit, 7), r),
                        "double" + how + ", |q| <= limit");
    expect_within_bound(check(random_angles<float>(20000, dyngen::dyngen_sincos_constants<float>::limit, 7), r),
                        "float" + how + ", |q| <= limit");
  }
}

// dyngen_sincos is the FMA reduction exactly where the compiler says the target fuses.
template <class T> void dispatches_by_the_target() {
  const std::vector<T> v = random_angles<T>(64, 100, 3);
  T q[8], s[8], c[8], sr[8], cr[8];
  for (std::size_t first = 0; first < v.size(); first += 8) {
    for (int i = 0; i < 8; ++i) q[i] = v[first + static_cast<std::size_t>(i)];
    dyngen::dyngen_sincos(q, s, c);
    kernel(dyngen::dyngen_sincos_constants<T>::fast_fma ? Reduction::fma : Reduction::exact, q, sr, cr);
    for (int i = 0; i < 8; ++i) {
      EXPECT_EQ(s[i], sr[i]) << q[i];
      EXPECT_EQ(c[i], cr[i]) << q[i];
    }
  }
}

TEST(BuiltinSinCos, DispatchesByTheTargetsFusedMultiplyAdd) {
  dispatches_by_the_target<double>();
  dispatches_by_the_target<float>();
}

void signed_zero_and_exact_values(Reduction r) {
  SCOPED_TRACE(name(r));
  double q[4] = {0.0, -0.0, 1e-300, -5e-324}, s[4], c[4];
  kernel(r, q, s, c);
  EXPECT_FALSE(std::signbit(s[0]));
  EXPECT_TRUE(std::signbit(s[1]));
  EXPECT_EQ(s[2], 1e-300);
  EXPECT_EQ(s[3], -5e-324);
  for (double v : c) EXPECT_EQ(v, 1.0);
  float qf[2] = {-0.0f, 0.0f}, sf[2], cf[2];
  kernel(r, qf, sf, cf);
  EXPECT_TRUE(std::signbit(sf[0]));
  EXPECT_FALSE(std::signbit(sf[1]));
  EXPECT_EQ(cf[0], 1.0f);
}

TEST(BuiltinSinCos, SignedZeroAndExactValues) {
  signed_zero_and_exact_values(Reduction::exact);
  signed_zero_and_exact_values(Reduction::fma);
}

// Beyond the limit, and for inf and NaN, the kernel's answer is libm's, lane by lane; the lanes
// inside the range keep the kernel's.
template <class T> void falls_back_to_libm(Reduction r) {
  SCOPED_TRACE(name(r));
  const T limit = dyngen::dyngen_sincos_constants<T>::limit;
  const T inside = static_cast<T>(0.5);
  T q[5] = {std::nextafter(limit, 2 * limit), inside, -4 * limit, std::numeric_limits<T>::infinity(),
            std::numeric_limits<T>::quiet_NaN()};
  T s[5], c[5];
  kernel(r, q, s, c);
  for (int i : {0, 2}) {
    EXPECT_EQ(s[i], std::sin(q[i])) << q[i];
    EXPECT_EQ(c[i], std::cos(q[i])) << q[i];
  }
  T one[1] = {inside}, s1[1], c1[1];
  kernel(r, one, s1, c1);
  EXPECT_EQ(s[1], s1[0]);
  EXPECT_EQ(c[1], c1[0]);
  EXPECT_TRUE(std::isnan(s[3]) && std::isnan(c[3]));
  EXPECT_TRUE(std::isnan(s[4]) && std::isnan(c[4]));
  // At the limit itself the kernel still answers, within the bound.
  T at[1] = {limit}, sa[1], ca[1];
  kernel(r, at, sa, ca);
  __float128 es, ec;
  sincosq(static_cast<__float128>(limit), &es, &ec);
  EXPECT_LE(ulp_error(sa[0], es), kMaxUlp);
  EXPECT_LE(ulp_error(ca[0], ec), kMaxUlp);
}

TEST(BuiltinSinCos, FallsBackToLibmBeyondTheLimit) {
  for (Reduction r : {Reduction::exact, Reduction::fma}) {
    falls_back_to_libm<double>(r);
    falls_back_to_libm<float>(r);
  }
}

template <class T> bool same_bits(T a, T b) { return std::memcmp(&a, &b, sizeof a) == 0; }

// The quadrant applied by rotation (SIMD without FMA: SSE2) and by selects (with FMA) give the
// same bits, with and without the error term e, in every quadrant, and for q = +-0: the host tests
// one of the two through the kernel, and this holds the other to it.
template <class T> void rotation_has_the_selects_bits() {
  std::mt19937_64 random(dyngen_test::test_seed(15));
  std::uniform_real_distribution<double> angle(-0.8, 0.8), small(-1e-16, 1e-16);
  std::uniform_int_distribution<int> quadrant(-(1 << 12), 1 << 12);
  long differ = 0, compared = 0;
  for (int n = 0; n < 100000; ++n) {
    // r = +-0 only for q = +-0, where k = 0 (no other angle is a multiple of pi/2 exactly).
    const bool zero = n % 1000 == 999;
    const T k = static_cast<T>(zero ? 0 : n < 16 ? n - 8 : quadrant(random));  // -8..7 first: every residue
    const T r = static_cast<T>(zero ? (n % 2000 == 999 ? -0.0 : 0.0) : angle(random));
    const T e = static_cast<T>(small(random)) * r, z = r * r;
    const T q = zero ? r : static_cast<T>(1);
    T s[4], c[4];
    dyngen::dyngen_sincos_quadrant<true, true>(q, k, r, e, z, s[0], c[0]);
    dyngen::dyngen_sincos_quadrant<true, false>(q, k, r, e, z, s[1], c[1]);
    dyngen::dyngen_sincos_quadrant<false, true>(q, k, r, T(0), z, s[2], c[2]);
    dyngen::dyngen_sincos_quadrant<false, false>(q, k, r, T(0), z, s[3], c[3]);
    for (int i : {0, 2}) {
      ++compared;
      if (!same_bits(s[i], s[i + 1]) || !same_bits(c[i], c[i + 1])) {
        if (++differ <= 5)
          ADD_FAILURE() << "k = " << k << ", r = " << r << ": rotation " << s[i] << ", " << c[i]
                        << "; selects " << s[i + 1] << ", " << c[i + 1];
      }
    }
  }
  EXPECT_EQ(differ, 0) << "of " << compared;
}

TEST(BuiltinSinCos, QuadrantByRotationHasTheSelectsBits) {
  rotation_has_the_selects_bits<double>();
  rotation_has_the_selects_bits<float>();
}

// The ulp measure itself can fail: one ulp off is 1, libm's float sin is not 2 ulp off.
TEST(BuiltinSinCos, UlpMeasureCanFail) {
  EXPECT_EQ(ulp_error(std::nextafter(1.0, 2.0), __float128(1)), 1.0);
  EXPECT_EQ(ulp_error(1.5f + 0x1p-23f, __float128(1.5)), 1.0);
  EXPECT_GT(ulp_error(static_cast<float>(std::sin(1.0) * (1 + 1e-6)), sinq(1)), kMaxUlp);
}

}  // namespace
