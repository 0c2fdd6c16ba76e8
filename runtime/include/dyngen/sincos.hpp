// The joint trigonometry of `dyngen generate --trig builtin`: sin and cos of N angles in one
// branch-free kernel, written as a plain loop over the angles so that GCC vectorizes it across
// joints (no intrinsics, nothing beyond <cmath>, no heap; double and float).
//
// The text between the two marker lines is the ONE source of this code: the interpreted
// runtime and the accuracy test use it from here (namespace dyngen), and the generator embeds
// it at build time (templates/embed.cmake) and prints it, unchanged, into each generated file
// that uses it (in an anonymous namespace there), so the coefficients exist once.
//
// Two reductions, chosen by the compiler's own macro, so the generated text is the same for
// every target: where the target has a fused multiply-add (__FP_FAST_FMA / __FP_FAST_FMAF:
// x86-64 with -march=haswell or later, the Cortex-M4F's VFMA.F32), three FMAs; elsewhere the
// exact Cody-Waite sum with two-sums. Both are tested on this host (tests/test_sincos.cpp calls
// each by name; std::fma is correctly rounded in software too, so the results are the target's).
// Accuracy (tests/test_sincos.cpp, against libquadmath's sincosq): at most 2 ulp in double and
// in float for |q| <= 1e4 rad, by either reduction; measured maxima are in generator/README.md.
// Range: |q| <= limit (1e6 rad in double, 1.25e4 rad in float). Beyond it, and for inf and NaN,
// the kernel takes those angles' sin and cos from std::sin and std::cos: a compare per angle,
// combined over the lanes into one branch that is never taken for a robot's joint angles (and,
// after the FMA reduction on a SIMD target, a select per angle: dyngen_sincos_store says why).
// Do not compile with -ffast-math: the rounding by adding and subtracting `shifter`, and the
// two-sum error terms, rely on IEEE arithmetic as written (fused multiply-adds are harmless).
#pragma once
#include <cmath>

namespace dyngen {

// ---- dyngen sincos kernel begin ----
// sin and cos of q[0..N-1] (dyngen: runtime/include/dyngen/sincos.hpp). For each angle:
// k = nearest integer to q * 2/pi; r = q - k pi/2 as an unevaluated sum hi + lo (Cody & Waite:
// pi/2 in parts whose products with k are exact, the first subtractions exact, each later one's
// rounding error kept exactly by a two-sum); minimax polynomials for sin and cos on [-pi/4,
// pi/4]; the quadrant k mod 4 swaps and negates them, by selects or by exact multiplies, never
// by branches.
// Polynomials: double, fdlibm's __kernel_sin and __kernel_cos (k_sin.c, k_cos.c; Copyright
// (C) 1993 by Sun Microsystems, Inc. All rights reserved. Developed at SunPro, a Sun
// Microsystems, Inc. business. Permission to use, copy, modify, and distribute this software
// is freely granted, provided that this notice is preserved); float, Cephes' sinf and cosf
// (S. L. Moshier), evaluated in float, since a Cortex-M4F has no double unit.
template <class T> struct dyngen_sincos_constants;

template <> struct dyngen_sincos_constants<double> {
  static constexpr double limit = 1e6;  // |k| < 2^20: k times a part of up to 33 bits is exact
  static constexpr double two_over_pi = 0x1.45f306dc9c883p-1;
  static constexpr double shifter = 0x1.8p52;  // (v + shifter) - shifter rounds v, |v| < 2^51
  // pio2[0]: pi/2's bits down to 2^-32; pio2[1]: to 2^-52; pio2[2]: 29 bits, to 2^-82;
  // pio2[3]: the rest, to 2^-141 (k times its error, and the rounding of k pio2[3], are below
  // 2^-120, against an ulp of at least 2^-114 for the smallest reduced argument: no double comes
  // closer to a multiple of pi/2 than 2^-62).
  static constexpr int parts = 3;
  // q - k pio2[0] - k pio2[1] is exact: where k != 0, |q| >= 1/2, so every term is a multiple of
  // 2^-53 (ulp(q) or the parts' last bits), and the result, below 1, has room for them all (Cody &
  // Waite); the last part needs a two-sum.
  static constexpr int exact = 2;
  static constexpr double pio2[4] = {0x1.921fb544p+0, 0x1.0b46p-34, 0x1.1a62633p-54, 0x1.45c06e0e68948p-86};
#if defined(__FP_FAST_FMA)
  static constexpr bool fast_fma = true;
#else
  static constexpr bool fast_fma = false;
#endif
  // pi/2 in three doubles for the FMA reduction: q - k fma_pio2[0] is exact (both are
  // multiples of 2^-52 and the difference is below 1), each next FMA rounds once; the rest,
  // under 2^-160, times |k| < 2^20, is far below an ulp of the smallest reduced argument.
  static constexpr double fma_pio2[3] = {0x1.921fb54442d18p+0, 0x1.1a62633145c07p-54, -0x1.f1976b7ed8fcp-110};
  static constexpr int sin_terms = 6, cos_terms = 6;
  static constexpr double sin_poly[6] = {-1.66666666666666324348e-01, 8.33333333332248946124e-03,
                                         -1.98412698298579493134e-04, 2.75573137070700676789e-06,
                                         -2.50507602534068634195e-08, 1.58969099521155010221e-10};
  static constexpr double cos_poly[6] = {4.16666666666666019037e-02,  -1.38888888888741095749e-03,
                                         2.48015872894767294178e-05,  -2.75573143513906633035e-07,
                                         2.08757232129817482790e-09,  -1.13596475577881948265e-11};
};

template <> struct dyngen_sincos_constants<float> {
  static constexpr float limit = 1.25e4f;  // |k| < 2^13: k times an 11-bit part is exact
  static constexpr float two_over_pi = 0x1.45f306p-1f;
  static constexpr float shifter = 0x1.8p23f;  // rounds v, |v| < 2^22
  // pio2[0..3]: 11 bits each; pio2[4]: the rest, to 2^-78. The closest a float up to the limit
  // comes to a multiple of pi/2 is 2^-27.8 (at 252.898209; found by trying every float), so
  // k times the error, under 2^-65, stays far below an ulp of the reduced argument.
  static constexpr int parts = 4;
  // q - k pio2[0] - k pio2[1] is exact: every term is a multiple of 2^-22 or of ulp(q), and the
  // result, below 1, has room for them all (Cody & Waite); the next parts need two-sums.
  static constexpr int exact = 2;
  static constexpr float pio2[5] = {0x1.92p+0f, 0x1.fb4p-12f, 0x1.444p-24f, 0x1.68cp-39f, 0x1.1a6264p-54f};
#if defined(__FP_FAST_FMAF)
  static constexpr bool fast_fma = true;
#else
  static constexpr bool fast_fma = false;
#endif
  // pi/2 in three floats for the FMA reduction (as for double; the rest is 2^-76, so k times it
  // is 2^-63, against 2^-27.8 for the smallest reduced argument above).
  static constexpr float fma_pio2[3] = {0x1.921fb6p+0f, -0x1.777a5cp-25f, -0x1.ee59dap-50f};
  static constexpr int sin_terms = 3, cos_terms = 3;
  static constexpr float sin_poly[3] = {-1.6666654611e-1f, 8.3321608736e-3f, -1.9515295891e-4f};
  static constexpr float cos_poly[3] = {4.166664568298827e-2f, -1.388731625493765e-3f, 2.443315711809948e-5f};
};

// Lanes a call is padded to: 4 where the target has SIMD registers (x86-64, Arm NEON), so that
// GCC -O2 vectorizes each loop (2 doubles or 4 floats per SSE register) without a scalar
// remainder; 1 elsewhere (a Cortex-M4F computes lane by lane, and a padded lane is work).
#if defined(__SSE2__) || defined(__ARM_NEON) || defined(__ALTIVEC__)
constexpr int dyngen_sincos_lanes = 4;
#else
constexpr int dyngen_sincos_lanes = 1;
#endif

// SIMD lanes without a fused multiply-add: in practice x86-64's baseline SSE2, GCC's default -O2.
// There a select is three instructions (no blend) and a negation a fourth, so the quadrant is
// applied by multiplies instead; and GCC -O2 does not vectorize an OR of double compares, so the
// range check sums 0s and 1s instead. With FMA (AVX2 and later, NEON on AArch64, which have
// blends), and lane by lane (a Cortex-M4F), selects and the OR are cheaper. The macro is what a
// compiler tells; a target with blends but no FMA (AVX alone, 32-bit NEON) takes this path too,
// with the same bits.
template <class T>
constexpr bool dyngen_sincos_plain_simd = dyngen_sincos_lanes > 1 && !dyngen_sincos_constants<T>::fast_fma;

// a[0] + a[1] z + ... by Estrin's scheme (pairs, then powers of z2 = z^2): a chain of three
// multiply-adds for six terms instead of Horner's five, and a single call waits for that chain.
template <class T, int terms>
inline T dyngen_sincos_poly(const T (&a)[terms], T z, T z2) {
  static_assert(terms == 3 || terms == 6, "the kernel's polynomials have 3 or 6 terms");
  if (terms == 3) return (a[0] + a[1] * z) + z2 * a[2];
  const T z4 = z2 * z2;
  return ((a[0] + a[1] * z) + z2 * (a[2] + a[3] * z)) + z4 * (a[4 % terms] + a[5 % terms] * z);
}

// The polynomials and the quadrant, for one angle q = k pi/2 + r + e (|e| at most about an ulp
// of r plus the reduction's tail, below 2^-65 in double: small enough that e enters to first
// order; with_e = false: e = 0, and the terms in e are not computed, which a compiler may not
// fold). z is r^2, or the square of a partial sum of r close enough to r that sin and cos move
// by far less than an ulp (the caller says by how much): z only scales the polynomials' terms
// beyond the first, and the caller can start it before r is complete (the chain a single call
// waits for).
template <bool with_e, bool rotate, class T>
inline void dyngen_sincos_quadrant(T q, T k, T r, T e, T z, T& s, T& c) {
  using K = dyngen_sincos_constants<T>;
  const T zero = static_cast<T>(0), half = static_cast<T>(0.5), one = static_cast<T>(1);
  const T z2 = z * z;
  const T ps = dyngen_sincos_poly(K::sin_poly, z, z2), pc = dyngen_sincos_poly(K::cos_poly, z, z2);
  // sin(r + e) = r + r^3 P(r^2) + e (1 - r^2/2); cos(r + e) = 1 - r^2/2 + r^4 Q(r^2) - r e,
  // with the rounding error of 1 - r^2/2 put back (fdlibm's __kernel_cos).
  const T sr = with_e ? r + (r * z * ps + (e - half * z * e)) : r + r * z * ps;
  const T hz = half * z, w = one - hz;
  const T cr = with_e ? w + (z2 * pc + (((one - w) - hz) - r * e)) : w + z2 * pc;  // small terms first
  // sin(-0) = -0, where the reduction gives +0. The cosine side reads sr, not sz (the same
  // unless q = 0, where it is multiplied by 0 or not selected): read only by a select, sr's
  // arithmetic would be sunk into a branch, which GCC -O2 does not vectorize.
  const T sz = q == zero ? q : sr;
  // The quadrant k mod 4 (k is an integer, |k| < 2^21): odd swaps sin and cos, 2 and 3 negate
  // sin, 1 and 2 negate cos. No branches. With SIMD lanes k mod 4 is computed in floating point,
  // as j = k - 4 round(k/4) in -2..2 (exact), since GCC -O2 does not vectorize a loop that
  // converts doubles to 32-bit integers for SSE2; lane by lane (a Cortex-M4F, which predicates
  // the selects with IT blocks) one conversion to int is cheaper than four compares.
  bool odd, negate_sin, negate_cos;
  if (dyngen_sincos_lanes > 1) {
    const T j = k - static_cast<T>(4) * ((k * static_cast<T>(0.25) + K::shifter) - K::shifter);
    if (rotate) {
      // Rotated by cos(j pi/2) = 1 - |j| and sin(j pi/2) = j (2 - |j|), which are -1, 0 or 1:
      // the products are exact and the sums add zeros, so the bits are the selects' (tested);
      // (zero - sj), not -sj, so that sin(-0) stays -0 (-0 - +0 = -0, where -0 + +0 = +0).
      const T aj = std::fabs(j), cj = one - aj, sj = j * (static_cast<T>(2) - aj);
      s = cj * sz - (zero - sj) * cr;
      c = cj * cr - sj * sr;
      return;
    }
    odd = std::fabs(j) == one;               // j = -1, 1
    negate_sin = std::fabs(j - half) > one;  // j = -2, -1, 2
    negate_cos = std::fabs(j + half) > one;  // j = -2, 1, 2 (one compare each: || is a branch)
  } else {
    const int quadrant = static_cast<int>(k);
    odd = (quadrant & 1) != 0;
    negate_sin = (quadrant & 2) != 0;
    negate_cos = ((quadrant + 1) & 2) != 0;
  }
  const T sv = odd ? cr : sz, cv = odd ? sr : cr;
  s = negate_sin ? -sv : sv;
  c = negate_cos ? -cv : cv;
}

// Beyond the reduction's range (and inf, NaN): libm, for those angles. `outside` says whether any
// lane is (dyngen_sincos_outside), tested once: a branch never taken for a robot's joint angles.
#if defined(__GNUC__)
#define DYNGEN_SINCOS_COLD __attribute__((noinline, cold))
#else
#define DYNGEN_SINCOS_COLD
#endif
template <class T, int N>
DYNGEN_SINCOS_COLD void dyngen_sincos_libm(const T (&q)[N], T (&s)[N], T (&c)[N]) {
  for (int i = 0; i < N; ++i) s[i] = std::sin(q[i]), c[i] = std::cos(q[i]);
}

// libm's values where an angle is out of range, in place (dyngen_sincos_fix); and the FMA
// reduction's values ks, kc into s, c (dyngen_sincos_store). select: libm writes arrays of its
// own, out of line, and each lane selects. With SIMD lanes, the fix-up inlined into the kernel's
// results made GCC keep them in memory and the caller read each sine and cosine back through a
// general-purpose register, about a dozen cycles before the first use (x86-64 -march=native, GCC
// 12). Lane by lane (a Cortex-M4F) they are fixed in place: the select costs more than it saves.
// The exact reduction fixes its results in place too: the select made the PUMA-600's double tau
// at -O2 (SSE2) 16% slower (77.7 -> 90.3 ns).
template <class T, int N>
inline void dyngen_sincos_fix(const T (&q)[N], int outside, T (&s)[N], T (&c)[N]) {
  using K = dyngen_sincos_constants<T>;
  if (outside)
    for (int i = 0; i < N; ++i)
      if (!(std::fabs(q[i]) <= K::limit)) s[i] = std::sin(q[i]), c[i] = std::cos(q[i]);
}

template <bool select, class T, int N>
inline void dyngen_sincos_store(const T (&q)[N], T (&ks)[N], T (&kc)[N], int outside, T (&s)[N], T (&c)[N]) {
  using K = dyngen_sincos_constants<T>;
  if (!select) {
    dyngen_sincos_fix(q, outside, ks, kc);
    for (int i = 0; i < N; ++i) s[i] = ks[i], c[i] = kc[i];
  } else {
    T ls[N] = {}, lc[N] = {};
    if (outside) dyngen_sincos_libm(q, ls, lc);
    for (int i = 0; i < N; ++i) {
      const bool inside = std::fabs(q[i]) <= K::limit;
      s[i] = inside ? ks[i] : ls[i];
      c[i] = inside ? kc[i] : lc[i];
    }
  }
}

// Whether an angle lies outside the reduction's range (or is inf or NaN), over all the angles: a
// loop of its own, since a reduction in the kernel's loop stops GCC -O2 vectorizing it. An OR
// of the compares; on plain SIMD a 1 or 0 per angle, summed in one accumulator per lane (each
// added in order, so -O2 vectorizes the loops without reassociating anything).
template <class T, int N>
inline int dyngen_sincos_outside(const T (&q)[N]) {
  using K = dyngen_sincos_constants<T>;
  constexpr int L = dyngen_sincos_lanes;
  if constexpr (dyngen_sincos_plain_simd<T> && N % L == 0) {
    const T zero = static_cast<T>(0), one = static_cast<T>(1);
    T beyond[N], sum[L] = {};  // not `far`: <windows.h> defines it away
    for (int i = 0; i < N; ++i) beyond[i] = std::fabs(q[i]) <= K::limit ? zero : one;
    for (int i = 0; i < N; i += L)
      for (int l = 0; l < L; ++l) sum[l] += beyond[i + l];
    T count = zero;
    for (int l = 0; l < L; ++l) count += sum[l];
    return count != zero;
  } else {
    int outside = 0;
    for (int i = 0; i < N; ++i) outside |= !(std::fabs(q[i]) <= K::limit);
    return outside;
  }
}

// The reduction without a fused multiply-add: Cody & Waite's exact products and two-sums.
// One loop over the angles with nothing inside it left to loop over (GCC -O2 vectorizes such a
// loop, on local arrays, where a loop over the parts inside would stay a loop and stop it).
template <class T, int N>
inline void dyngen_sincos_exact(const T (&q)[N], T (&s)[N], T (&c)[N]) {
  using K = dyngen_sincos_constants<T>;
  for (int i = 0; i < N; ++i) {
    const T k = (q[i] * K::two_over_pi + K::shifter) - K::shifter;
    T hi = q[i];
    for (int p = 0; p < K::exact; ++p) hi -= k * K::pio2[p];  // exact; the first by Sterbenz
    // r = q - k pi/2 = hi + lo: each further part's subtraction with its rounding error, by a
    // two-sum. The first error is lo itself, not 0 + it (an addition -O2 may not drop: -0).
    T lo = static_cast<T>(0);
    for (int p = K::exact; p < K::parts; ++p) {  // constant trip counts: -O2 unrolls both loops
      const T t = k * K::pio2[p];
      const T u = hi - t, v = u - hi;
      const T error = (hi - (u - v)) - (t + v);
      lo = p == K::exact ? error : lo + error;
      hi = u;
    }
    // r = hi, e = lo - the rest: each two-sum's error is within half an ulp of its hi, so |lo|
    // stays within about an ulp of r without renormalizing (three dependent additions saved).
    const T e = lo - k * K::pio2[K::parts];
    dyngen_sincos_quadrant<true, dyngen_sincos_plain_simd<T>>(q[i], k, hi, e, hi * hi, s[i], c[i]);
  }
  // Into s and c directly, fixed in place: through arrays of its own and a copy, the caller read
  // each value after two store-to-load forwards instead of one (PUMA-600 double tau at -O2, GCC
  // 12: 0-4% slower in paired runs, never faster).
  dyngen_sincos_fix(q, dyngen_sincos_outside(q), s, c);
}

// The reduction by three fused multiply-adds: r = q - k pi/2 rounded once per part, e = 0.
template <class T, int N>
inline void dyngen_sincos_fma(const T (&q)[N], T (&s)[N], T (&c)[N]) {
  using K = dyngen_sincos_constants<T>;
  T ss[N], cs[N];
  for (int i = 0; i < N; ++i) {
    const T k = (q[i] * K::two_over_pi + K::shifter) - K::shifter;
    const T r1 = std::fma(-k, K::fma_pio2[1], std::fma(-k, K::fma_pio2[0], q[i]));
    // z from r1: r1 - r = k fma_pio2[2] moves sin and cos by |r k fma_pio2[2]| at most, under
    // 2^-89 in double and 2^-36 in float (|k| below 2^20 and 2^13), far below an ulp of either.
    const T r = std::fma(-k, K::fma_pio2[2], r1);
    dyngen_sincos_quadrant<false, dyngen_sincos_plain_simd<T>>(q[i], k, r, static_cast<T>(0), r1 * r1, ss[i], cs[i]);
  }
  dyngen_sincos_store<(dyngen_sincos_lanes > 1)>(q, ss, cs, dyngen_sincos_outside(q), s, c);
}

template <class T, int N>
inline void dyngen_sincos_unpadded(const T (&q)[N], T (&s)[N], T (&c)[N]) {
  if (dyngen_sincos_constants<T>::fast_fma)
    dyngen_sincos_fma(q, s, c);
  else
    dyngen_sincos_exact(q, s, c);
}

template <class T, int N>
inline void dyngen_sincos(const T (&q)[N], T (&s)[N], T (&c)[N]) {
  constexpr int M = (N + dyngen_sincos_lanes - 1) / dyngen_sincos_lanes * dyngen_sincos_lanes;
  if (M == N) {
    dyngen_sincos_unpadded(q, s, c);
  } else {  // zeros in the padding lanes
    T qm[M], sm[M], cm[M];
    for (int i = 0; i < M; ++i) qm[i] = i < N ? q[i] : static_cast<T>(0);
    dyngen_sincos_unpadded(qm, sm, cm);
    for (int i = 0; i < N; ++i) s[i] = sm[i], c[i] = cm[i];
  }
}
// ---- dyngen sincos kernel end ----

}  // namespace dyngen
