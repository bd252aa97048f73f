// sin, cos and atan written once as templates over a "lane" type (double, or the SIMD packs of
// the batch kernels), with only +, -, *, /, floor and lane-wise selects. The scalar reference path
// and every batch kernel evaluate the same operations in the same order, so with floating-point
// contraction off (the build sets -ffp-contract=off) their results are bit-identical; libm's and
// libmvec's functions differ by a few ulp and that difference grows in rudder limit cycles.
//
// Accuracy (tested against libm): sin/cos within 2 ulp for |x| <= 1e5 (Cody-Waite reduction by
// pi/2 in three parts, exact products for |x| < 2^26 * pi/2; beyond that the result stays in
// [-1, 1] (r is clamped) and is deterministic but loses accuracy: such headings only occur in a diverged run);
// atan within 3 ulp everywhere. NaN propagates; sin(+-inf) is NaN.
//
// ceres::Jet (and any other scalar) goes through lane_sin/lane_cos/lane_atan to its own overloads,
// so derivatives stay exact.
#pragma once

#include <bit>
#include <cmath>
#include <concepts>
#include <cstdint>

#include "guidance/lanes.hpp"

namespace guidance {


namespace lane_math_detail {

constexpr double factorial(int n) { return n <= 1 ? 1.0 : n * factorial(n - 1); }  // exact to 22!
constexpr double inv_factorial(int n) { return 1.0 / factorial(n); }

// pi/2 = kHalfPi1 + kHalfPi2 + kHalfPi3: the first two hold 26 and 27 significant bits, so q * them
// is exact for |q| < 2^26; the third is the rounding tail of the double nearest pi/2.
inline constexpr double kHalfPi = 1.5707963267948966;
inline constexpr double kHalfPi1 = std::bit_cast<double>(std::bit_cast<std::uint64_t>(kHalfPi) & ~((std::uint64_t{1} << 27) - 1));
inline constexpr double kHalfPi2 = kHalfPi - kHalfPi1;
inline constexpr double kHalfPi3 = 6.123233995736766e-17;
inline constexpr double kTwoOverPi = 0.63661977236758134;

// Taylor polynomials on |r| <= pi/4 (+ rounding); the first omitted terms are below 1e-19
// relative, far under the rounding of the evaluation:
//   sin r = r + r^3 * (-1/3! + r^2/5! - ... + r^14/17!)
//   cos r = (1 - r^2/2) + r^4 * (1/4! - r^2/6! + ... - r^14/18!)
// Both have eight coefficients (listed from the constant term up), so one evaluation with
// per-lane coefficients computes the one each lane needs (half the work of both plus a select).
// Estrin's scheme instead of Horner's: the sums at each level are independent, so the latency is
// three multiply-add levels instead of seven (the physics chains four sines per step).
inline constexpr double kSinCoef[8] = {-inv_factorial(3),  inv_factorial(5),   -inv_factorial(7),  inv_factorial(9),
                                       -inv_factorial(11), inv_factorial(13),  -inv_factorial(15), inv_factorial(17)};
inline constexpr double kCosCoef[8] = {inv_factorial(4),   -inv_factorial(6),  inv_factorial(8),   -inv_factorial(10),
                                       inv_factorial(12),  -inv_factorial(14), inv_factorial(16),  -inv_factorial(18)};

// c[0] + c[1] z + ... + c[7] z^7 by Estrin's scheme.
template <class T>
GUIDANCE_ALWAYS_INLINE T estrin8(T z, const T (&c)[8]) {
  const T z2 = z * z;
  const T z4 = z2 * z2;
  const T a = (c[0] + c[1] * z) + (c[2] + c[3] * z) * z2;
  const T b = (c[4] + c[5] * z) + (c[6] + c[7] * z) * z2;
  return a + b * z4;
}

// sin(r + k*pi/2) for the reduced r and the quadrant k in {0, 1, 2, 3}.
template <class T>
GUIDANCE_ALWAYS_INLINE T by_quadrant(T r, T k) {
  using lanes::floor;
  using lanes::greater;
  using lanes::select;
  const auto odd = greater(k - 2.0 * floor(k * 0.5), T(0.5));  // quadrants 1 and 3 take the cosine
  const T r2 = r * r;
  T c[8];
  for (int i = 0; i < 8; ++i) c[i] = select(odd, T(kSinCoef[i]), T(kCosCoef[i]));
  const T p = estrin8(r2, c);
  const T base = select(odd, r, 1.0 - 0.5 * r2);
  const T scale = select(odd, r * r2, r2 * r2);
  const T v = base + scale * p;
  return select(greater(k, T(1.5)), v, -v);  // quadrants 2 and 3 change sign
}

// The same arithmetic for one double, with a branch instead of eight selects.
inline double by_quadrant(double r, double k) {
  const bool odd = k - 2.0 * lanes::floor(k * 0.5) > 0.5;
  const double r2 = r * r;
  const double p = estrin8(r2, odd ? kCosCoef : kSinCoef);
  const double v = odd ? (1.0 - 0.5 * r2) + (r2 * r2) * p : r + (r * r2) * p;
  return k > 1.5 ? -v : v;
}

template <class T>
GUIDANCE_ALWAYS_INLINE T sin_or_cos(T x, double quadrant_shift) {
  using lanes::floor;
  using lanes::greater;
  using lanes::less;
  using lanes::select;
  const T q = floor(x * kTwoOverPi + 0.5);
  T r = ((x - q * kHalfPi1) - q * kHalfPi2) - q * kHalfPi3;
  // Beyond |x| ~ 1e8 the products stop being exact and r can leave [-pi/4, pi/4]; clamping keeps
  // the result in [-1, 1] (such headings only come from a diverged run). A no-op below that.
  r = select(greater(r, T(0.8)), r, T(0.8));
  r = select(less(r, T(-0.8)), r, T(-0.8));
  const T qs = q + quadrant_shift;
  const T k = qs - 4.0 * floor(qs * 0.25);
  return by_quadrant(r, k);
}

}  // namespace lane_math_detail

template <class T>
GUIDANCE_ALWAYS_INLINE T poly_sin(T x) {
  return lane_math_detail::sin_or_cos(x, 0.0);
}

template <class T>
GUIDANCE_ALWAYS_INLINE T poly_cos(T x) {
  return lane_math_detail::sin_or_cos(x, 1.0);
}

namespace lane_math_detail {
inline constexpr double kSqrt3 = 1.7320508075688772;
inline constexpr double kTanPi12 = 0.26794919243112270;
inline constexpr double kPi6 = 0.52359877559829887;

// atan t for |t| <= tan(pi/12): t - t^3 * (1/3 - t^2/5 + ... - t^30/33), by Estrin's scheme in
// four levels; omitted terms < 1e-19 relative.
inline constexpr double kAtanCoef[16] = {1.0 / 3,   -1.0 / 5,  1.0 / 7,   -1.0 / 9,  1.0 / 11,  -1.0 / 13,
                                         1.0 / 15,  -1.0 / 17, 1.0 / 19,  -1.0 / 21, 1.0 / 23,  -1.0 / 25,
                                         1.0 / 27,  -1.0 / 29, 1.0 / 31,  -1.0 / 33};
template <class T>
GUIDANCE_ALWAYS_INLINE T atan_poly(T t) {
  const T z = t * t;
  const T z2 = z * z;
  const T z4 = z2 * z2;
  const T z8 = z4 * z4;
  const double* c = kAtanCoef;
  auto pair = [&](int i) { return c[i] + c[i + 1] * z; };
  const T lo = (pair(0) + pair(2) * z2) + (pair(4) + pair(6) * z2) * z4;
  const T hi = (pair(8) + pair(10) * z2) + (pair(12) + pair(14) * z2) * z4;
  return t - t * z * (lo + hi * z8);
}
}  // namespace lane_math_detail

// atan: odd symmetry, atan(a) = pi/2 - atan(1/a) above 1, atan(b) = pi/6 + atan((b*sqrt3 - 1)/(b + sqrt3))
// above tan(pi/12), then the series. The reduced argument is one quotient num/den in every case
// (for a > 1, b = 1/a multiplied through), so a lane pays one division, not two:
//   a <= tan(pi/12):          t = a                                atan a = atan t
//   tan(pi/12) < a <= 1:      t = (a sqrt3 - 1) / (a + sqrt3)      atan a = pi/6 + atan t
//   1 < a < cot(pi/12):       t = (sqrt3 - a) / (1 + a sqrt3)      atan a = pi/2 - (pi/6 + atan t)
//   a >= cot(pi/12):          t = 1 / a                            atan a = pi/2 - atan t
inline constexpr double kCotPi12 = 3.7320508075688772;  // 2 + sqrt3
template <class T>
GUIDANCE_ALWAYS_INLINE T poly_atan(T x) {
  using lanes::greater;
  using lanes::less;
  using lanes::select;
  using std::abs;
  using namespace lane_math_detail;
  const T a = abs(x);
  const auto big = greater(a, T(1.0));
  const auto above_lo = greater(a, T(kTanPi12));  // the pi/6 shift, for a <= 1
  const auto below_hi = less(a, T(kCotPi12));     // the pi/6 shift, for a > 1
  const T num = select(big, select(above_lo, a, a * kSqrt3 - 1.0), select(below_hi, T(1.0), kSqrt3 - a));
  const T den = select(big, select(above_lo, T(1.0), a + kSqrt3), select(below_hi, a, 1.0 + a * kSqrt3));
  const T y = atan_poly(num / den);
  const T y_small = select(above_lo, y, y + kPi6);
  const T y_big = select(below_hi, y, y + kPi6);
  const T r = select(big, y_small, lane_math_detail::kHalfPi - y_big);
  return select(less(x, T(0.0)), r, -r);
}

// The same arithmetic for one double, computing only the branch it takes.
inline double poly_atan(double x) {
  using namespace lane_math_detail;
  const double a = std::abs(x);
  double y;
  if (a > 1.0) {
    y = a < kCotPi12 ? atan_poly((kSqrt3 - a) / (1.0 + a * kSqrt3)) + kPi6 : atan_poly(1.0 / a);
    y = kHalfPi - y;
  } else {
    y = a > kTanPi12 ? atan_poly((a * kSqrt3 - 1.0) / (a + kSqrt3)) + kPi6 : atan_poly(a / 1.0);
  }
  return x < 0.0 ? -y : y;
}

// The entry points the physics calls: plain doubles take the polynomials above, the packs
// define sin/cos/atan as the same polynomials, ceres::Jet keeps its own (exact derivatives).
// For |x| < 0.78 the reduction is the identity (q = 0, r = x, quadrant 0), so one double skips it:
// the same operations as the general path, hence the same bits.
inline double lane_sin(double x) {
  if (std::abs(x) < 0.78) {
    const double r2 = x * x;
    return x + (x * r2) * lane_math_detail::estrin8(r2, lane_math_detail::kSinCoef);
  }
  return poly_sin(x);
}
inline double lane_cos(double x) {
  if (std::abs(x) < 0.78) {  // quadrant 1 of the shifted argument, r = x: the cosine polynomial
    const double r2 = x * x;
    return (1.0 - 0.5 * r2) + (r2 * r2) * lane_math_detail::estrin8(r2, lane_math_detail::kCosCoef);
  }
  return poly_cos(x);
}
inline double lane_atan(double x) { return poly_atan(x); }

// sin and cos of one angle from one reduction: the same operations as lane_sin(x) and
// lane_cos(x) (cos(x) = sin(x + pi/2) is quadrant k + 1 of the same r), so the same bits, for
// about the price of one. Jets take their own sin and cos.
template <class S>
struct SinCos {
  S sin, cos;
};
namespace lane_math_detail {
template <class T>
GUIDANCE_ALWAYS_INLINE SinCos<T> sincos_reduced(T r, T k) {
  using lanes::floor;
  using lanes::greater;
  using lanes::select;
  const T r2 = r * r;
  T cs[8], cc[8];
  for (int i = 0; i < 8; ++i) {
    cs[i] = T(kSinCoef[i]);
    cc[i] = T(kCosCoef[i]);
  }
  const T ps = r + (r * r2) * estrin8(r2, cs);                 // sin(r)
  const T pc = (1.0 - 0.5 * r2) + (r2 * r2) * estrin8(r2, cc);  // cos(r)
  // sin(r + k pi/2): quadrant 0 sin, 1 cos, 2 -sin, 3 -cos; cos(x) is the same at k + 1.
  const auto odd = greater(k - 2.0 * floor(k * 0.5), T(0.5));
  const T v_sin = select(odd, ps, pc);
  const T v_cos = select(odd, pc, -ps);
  const auto neg = greater(k, T(1.5));
  return {select(neg, v_sin, -v_sin), select(neg, v_cos, -v_cos)};
}
}  // namespace lane_math_detail
template <class T>
GUIDANCE_ALWAYS_INLINE SinCos<T> poly_sincos(T x) {
  using lanes::floor;
  using lanes::greater;
  using lanes::less;
  using lanes::select;
  using namespace lane_math_detail;
  const T q = floor(x * kTwoOverPi + 0.5);
  T r = ((x - q * kHalfPi1) - q * kHalfPi2) - q * kHalfPi3;
  r = select(greater(r, T(0.8)), r, T(0.8));
  r = select(less(r, T(-0.8)), r, T(-0.8));
  const T k = q - 4.0 * floor(q * 0.25);
  return sincos_reduced(r, k);
}
inline SinCos<double> lane_sincos(double x) {
  if (std::abs(x) < 0.78) {
    const double r2 = x * x;
    return {x + (x * r2) * lane_math_detail::estrin8(r2, lane_math_detail::kSinCoef),
            (1.0 - 0.5 * r2) + (r2 * r2) * lane_math_detail::estrin8(r2, lane_math_detail::kCosCoef)};
  }
  return {poly_sin(x), poly_cos(x)};
}

// sin and cos of (a + d) from those of a, for the small step d an RK4 stage adds to a heading
// (d = c*h*r: at most a few hundredths of a radian for a ship). Why: each stage of a step
// otherwise reduces and evaluates a full sine (and cosine) of the stage heading, the largest
// part of a Nomoto step's cost; here a stage costs two short polynomials and a rotation,
//   sin(a + d) = sin a cos d + cos a sin d,   cos(a + d) = cos a cos d - sin a sin d.
// For |d| <= kSmallStep the Taylor polynomials below omit terms under 3e-20 relative, so the result
// is within a few ulp of the exact sine of a + d (tests/test_lane_math.cpp), and it is the sine of
// the stage's exact heading a + d rather than of a + d rounded. A lane whose |d| is larger (a
// long step, a spinning ship) takes lane_sincos(angle), angle being the stage's heading as the
// state holds it; a pack computes that only when one of its lanes needs it, and selects per lane,
// so every path (double, packs, Twin, Jet) takes the same branch per candidate and rounds alike.
inline constexpr double kSmallStep = 0.0625;  // [rad]: 1/16, a 0.5 s step at 0.125 rad/s
namespace lane_math_detail {
//   sin d = d + d^3 (-1/3! + d^2/5! - d^4/7! + d^6/9!),  cos d = (1 - d^2/2) + d^4 (1/4! - d^2/6! + d^4/8! - d^6/10!)
template <class T>
GUIDANCE_ALWAYS_INLINE SinCos<T> small_sincos(const T& d) {
  const T z = d * d;
  const T ps = ((inv_factorial(9) * z - inv_factorial(7)) * z + inv_factorial(5)) * z - inv_factorial(3);
  const T pc = ((-inv_factorial(10) * z + inv_factorial(8)) * z - inv_factorial(6)) * z + inv_factorial(4);
  return {d + (d * z) * ps, (1.0 - 0.5 * z) + (z * z) * pc};
}
}  // namespace lane_math_detail
template <class S>
GUIDANCE_ALWAYS_INLINE SinCos<S> lane_sincos_step(const SinCos<S>& at, const S& d, const S& angle);

// exp(x) for -20 <= x <= 0 (the MMG wake correction's exp(-C1*|beta_P|); callers clamp): written
// once over the lane type, so a SIMD kernel and the double path round identically. exp(x) =
// p(x/32)^32 with p the degree-16 Taylor polynomial (truncation < 1e-18 on [-0.625, 0]) by Horner,
// then five squarings; within about 1e-14 relative of libm.
template <class T>
GUIDANCE_ALWAYS_INLINE T poly_exp_nonpositive(T x) {
  const T y = x * (1.0 / 32.0);
  T p = T(1.0 / 20922789888000.0);  // 1/16!
  constexpr double inv_fact[16] = {1.0,          1.0,           0.5,            1.0 / 6,         1.0 / 24,
                                   1.0 / 120,    1.0 / 720,     1.0 / 5040,     1.0 / 40320,     1.0 / 362880,
                                   1.0 / 3628800, 1.0 / 39916800, 1.0 / 479001600, 1.0 / 6227020800.0,
                                   1.0 / 87178291200.0, 1.0 / 1307674368000.0};
  for (int k = 15; k >= 0; --k) p = p * y + inv_fact[k];
  for (int i = 0; i < 5; ++i) p = p * p;
  return p;
}
inline double lane_exp_nonpositive(double x) { return poly_exp_nonpositive(x); }
template <class S>
GUIDANCE_ALWAYS_INLINE S lane_sin(const S& x) {
  using std::sin;
  return sin(x);
}
template <class S>
GUIDANCE_ALWAYS_INLINE S lane_cos(const S& x) {
  using std::cos;
  return cos(x);
}
template <class S>
GUIDANCE_ALWAYS_INLINE S lane_atan(const S& x) {
  using std::atan;
  return atan(x);
}
// Jets (exact derivatives) and the packs (their own exp_nonpositive, found by ADL).
template <class S>
GUIDANCE_ALWAYS_INLINE S lane_exp_nonpositive(const S& x) {
  if constexpr (requires { exp_nonpositive(x); }) {
    return exp_nonpositive(x);
  } else {
    using std::exp;
    return exp(x);
  }
}

// The packs (poly_sincos, found by ADL through their sincos()) and every other scalar (Jets:
// their own sin and cos).
template <class S>
GUIDANCE_ALWAYS_INLINE SinCos<S> lane_sincos(const S& x) {
  if constexpr (requires { sincos(x); }) {
    return sincos(x);
  } else {
    return {lane_sin(x), lane_cos(x)};
  }
}


template <class S>
GUIDANCE_ALWAYS_INLINE SinCos<S> lane_sincos_step(const SinCos<S>& at, const S& d, const S& angle) {
  using std::abs;
  const SinCos<S> sd = lane_math_detail::small_sincos(d);
  SinCos<S> out{at.sin * sd.cos + at.cos * sd.sin, at.cos * sd.cos - at.sin * sd.sin};
  if constexpr (requires { { abs(d) > kSmallStep } -> std::convertible_to<bool>; }) {
    if (abs(d) > kSmallStep) out = lane_sincos(angle);  // double and Jet: a branch
  } else {
    using lanes::any_greater;
    using lanes::greater;
    using lanes::select;
    const S ad = abs(d);
    if (any_greater(ad, S(kSmallStep))) {
      const SinCos<S> full = lane_sincos(angle);
      const auto far = greater(ad, S(kSmallStep));
      out = {select(far, out.sin, full.sin), select(far, out.cos, full.cos)};
    }
  }
  return out;
}

}  // namespace guidance
