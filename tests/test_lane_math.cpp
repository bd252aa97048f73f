// The lane templates of sin/cos/atan that the scalar reference and the SIMD kernels share:
// accuracy against libm, the scalar fast paths equal to the general path bit for bit, the exact
// floor, and non-finite inputs.
#include <catch2/catch.hpp>

#include <cmath>
#include <limits>
#include <random>

#include "guidance/lane_math.hpp"

using namespace guidance;

namespace {
// Distance in units in the last place of the reference value.
double ulps(double got, double ref) {
  const double ulp = std::nextafter(std::abs(ref), std::numeric_limits<double>::infinity()) - std::abs(ref);
  return std::abs(got - ref) / ulp;
}
}  // namespace

TEST_CASE("lane sin and cos are within 2 ulp of libm for |x| <= 1e5, atan within 3 ulp", "[lane_math]") {
  std::mt19937_64 rng(5);
  double worst_sin = 0, worst_cos = 0, worst_atan = 0;
  for (double range : {1.0, 10.0, 1e3, 1e5}) {
    std::uniform_real_distribution<double> d(-range, range);
    for (int i = 0; i < 200000; ++i) {
      const double x = d(rng);
      worst_sin = std::max(worst_sin, ulps(lane_sin(x), std::sin(x)));
      worst_cos = std::max(worst_cos, ulps(lane_cos(x), std::cos(x)));
      const double y = x * x * x;  // atan over many magnitudes
      worst_atan = std::max(worst_atan, ulps(lane_atan(y), std::atan(y)));
      worst_atan = std::max(worst_atan, ulps(lane_atan(1.0 / y), std::atan(1.0 / y)));
    }
  }
  INFO("worst: sin " << worst_sin << ", cos " << worst_cos << ", atan " << worst_atan << " ulp");
  CHECK(worst_sin <= 2.0);
  CHECK(worst_cos <= 2.0);
  CHECK(worst_atan <= 3.0);
  // Values a tuner sees every step: exact where the function is.
  CHECK(lane_sin(0.0) == 0.0);
  CHECK(lane_cos(0.0) == 1.0);
  CHECK(lane_atan(0.0) == 0.0);
  CHECK(std::abs(lane_atan(1.0) - 0.78539816339744831) <= 1.2e-16);
  CHECK(lane_atan(1e300) == Approx(1.5707963267948966).epsilon(1e-16));
}

TEST_CASE("the scalar fast paths do the general path's arithmetic bit for bit", "[lane_math]") {
  // lane_sin/lane_cos skip the reduction for |x| < 0.78 and poly_atan(double) branches instead
  // of selecting; the packs run the general templates, so these must agree exactly.
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> small(-0.78, 0.78), wide(-50.0, 50.0);
  int differ = 0;
  for (int i = 0; i < 200000; ++i) {
    const double x = i % 2 ? small(rng) : wide(rng);
    differ += lane_sin(x) != poly_sin<double>(x);
    differ += lane_cos(x) != poly_cos<double>(x);
    differ += lane_atan(x) != poly_atan<double>(x);
    differ += lane_atan(x * 1e-3) != poly_atan<double>(x * 1e-3);
  }
  CHECK(differ == 0);
}

TEST_CASE("lane_sincos gives lane_sin and lane_cos bit for bit, on one double and through the template", "[lane_math]") {
  // The plants take sin and cos of the heading and of the rudder from one reduction; the packs run
  // poly_sincos<T>, the double path lane_sincos(double). All four quadrants, both fast-path sides,
  // large arguments, zero signs.
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> small(-0.78, 0.78), wide(-1e4, 1e4);
  int differ = 0;
  for (int i = 0; i < 200000; ++i) {
    const double x = i % 2 ? small(rng) : wide(rng);
    const SinCos<double> a = lane_sincos(x);
    const SinCos<double> b = poly_sincos<double>(x);
    differ += a.sin != lane_sin(x) || a.cos != lane_cos(x);
    differ += b.sin != poly_sin<double>(x) || b.cos != poly_cos<double>(x);
  }
  CHECK(differ == 0);
  for (double x : {0.0, -0.0, 0.785, -0.785, 1.5707963267948966, 3.141592653589793, -3.141592653589793, 4.71238898038469}) {
    CHECK(poly_sincos<double>(x).sin == poly_sin<double>(x));
    CHECK(poly_sincos<double>(x).cos == poly_cos<double>(x));
  }
}

TEST_CASE("the exact floor equals std::floor, sign of zero and non-finite values included", "[lane_math]") {
  const double inf = std::numeric_limits<double>::infinity();
  for (double x : {0.0, -0.0, 0.5, -0.5, -1.0, 1.0, -1e-300, 2.5, -2.5, 4.4e15, -4.4e15, 1e20, -1e20, inf, -inf}) {
    INFO(x);
    CHECK(lanes::floor(x) == std::floor(x));
    CHECK(std::signbit(lanes::floor(x)) == std::signbit(std::floor(x)));
  }
  CHECK(std::isnan(lanes::floor(std::nan(""))));
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> d(-1e6, 1e6);
  int differ = 0;
  for (int i = 0; i < 100000; ++i) {
    const double x = d(rng);
    differ += lanes::floor(x) != std::floor(x);
  }
  CHECK(differ == 0);
}

TEST_CASE("non-finite inputs give NaN where libm does", "[lane_math]") {
  const double inf = std::numeric_limits<double>::infinity();
  CHECK(std::isnan(lane_sin(std::nan(""))));
  CHECK(std::isnan(lane_sin(inf)));
  CHECK(std::isnan(lane_cos(-inf)));
  CHECK(std::isnan(lane_atan(std::nan(""))));
  CHECK(lane_atan(inf) == Approx(1.5707963267948966).epsilon(1e-16));
  CHECK(lane_atan(-inf) == Approx(-1.5707963267948966).epsilon(1e-16));
  // Large arguments (a diverged run) stay bounded.
  CHECK(std::abs(lane_sin(1e12)) <= 1.0);
  CHECK(std::abs(lane_cos(-3e17)) <= 1.0);
}

TEST_CASE("lane_sincos_step: a heading advanced by a small step is within 4 ulp of the exact sine and cosine", "[lane_math]") {
  // rk4_step's stages: sin and cos of a + d from those of a. The oracle is libm's long double at
  // the exact sum a + d (the rotation's point: the stage heading is not rounded first).
  std::mt19937_64 rng(17);
  std::uniform_real_distribution<double> heading(-20.0, 20.0), step(-kSmallStep, kSmallStep);
  double worst = 0.0;
  for (int i = 0; i < 200000; ++i) {
    const double a = heading(rng);
    const double d = i % 4 == 0 ? step(rng) * 1e-3 : step(rng);  // small steps and the edge of the range
    const SinCos<double> s = lane_sincos_step(lane_sincos(a), d, a + d);
    const long double x = static_cast<long double>(a) + static_cast<long double>(d);
    worst = std::max({worst, std::abs(s.sin - static_cast<double>(std::sin(x))) / 0x1p-53,
                      std::abs(s.cos - static_cast<double>(std::cos(x))) / 0x1p-53});
  }
  INFO("worst absolute error: " << worst << " half-ulps of 1");
  CHECK(worst <= 8.0);  // 4 ulp of a value of magnitude up to 1
  // d = 0 gives the start's values exactly.
  const SinCos<double> at = lane_sincos(0.7);
  CHECK(lane_sincos_step(at, 0.0, 0.7).sin == at.sin);
  CHECK(lane_sincos_step(at, 0.0, 0.7).cos == at.cos);
}

TEST_CASE("lane_sincos_step takes the full evaluation of the stage angle beyond kSmallStep", "[lane_math]") {
  const double a = 1.3;
  for (double d : {0.0625000001, -0.07, 0.5, -2.0, 40.0}) {
    INFO(d);
    const SinCos<double> s = lane_sincos_step(lane_sincos(a), d, a + d);
    CHECK(s.sin == lane_sin(a + d));
    CHECK(s.cos == lane_cos(a + d));
  }
  // At the bound itself the rotation is used, and is still accurate.
  const SinCos<double> edge = lane_sincos_step(lane_sincos(a), kSmallStep, a + kSmallStep);
  CHECK(std::abs(edge.sin - std::sin(static_cast<long double>(a) + kSmallStep)) < 5e-16);
  // NaN propagates through the rotation (a NaN step compares false and is not sent to the fallback).
  CHECK(std::isnan(lane_sincos_step(lane_sincos(a), std::nan(""), std::nan("")).sin));
}
