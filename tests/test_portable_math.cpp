// The portable cube root: exact where the root is a double, correctly rounded everywhere else
// (checked against the long double root), so that both builds get the same bits from it.
#include <catch2/catch.hpp>
#include <cmath>
#include <cstring>
#include <limits>
#include <random>

#include "core/portable_math.h"

using namespace hexcut;

namespace {

static_assert(std::numeric_limits<long double>::digits >= 64,
              "the reference root needs more precision than a double");

// How far y is from the long double root of x.
long double distance(double y, double x) {
  return std::fabs(y - std::cbrt(static_cast<long double>(x)));
}

// That distance in ulps of y.
double ulps_off(double y, double x) {
  const double ulp = std::nextafter(y, std::numeric_limits<double>::infinity()) - y;
  return static_cast<double>(distance(y, x) / ulp);
}

double from_bits(uint64_t bits) {
  double x;
  std::memcpy(&x, &bits, sizeof x);
  return x;
}

}  // namespace

TEST_CASE("portable_cbrt: exact cubes give their root exactly, at every scale") {
  int64_t wrong = 0;
  for (int64_t k = 1; k <= 208063; ++k) {  // k^3 < 2^53: the cube is exact
    const double c = static_cast<double>(k * k * k);
    wrong += portable_cbrt(c) != k;
    wrong += portable_cbrt(-c) != -k;
    for (int j : {-358, -200, -1, 1, 100, 300}) {
      wrong += portable_cbrt(std::ldexp(c, 3 * j)) != std::ldexp(static_cast<double>(k), j);
    }
  }
  CHECK(wrong == 0);
  CHECK(portable_cbrt(0.125) == 0.5);
  CHECK(portable_cbrt(27.0) == 3.0);  // glibc's cbrt gives 3 + 1 ulp
  CHECK(portable_cbrt(-8.0) == -2.0);
}

TEST_CASE("portable_cbrt: zeros, infinities, NaN and subnormals") {
  CHECK(portable_cbrt(0.0) == 0.0);
  CHECK_FALSE(std::signbit(portable_cbrt(0.0)));
  CHECK(std::signbit(portable_cbrt(-0.0)));
  const double inf = std::numeric_limits<double>::infinity();
  CHECK(portable_cbrt(inf) == inf);
  CHECK(portable_cbrt(-inf) == -inf);
  CHECK(std::isnan(portable_cbrt(std::numeric_limits<double>::quiet_NaN())));
  // The smallest subnormal is 2^-1074 = (2^-358)^3.
  CHECK(portable_cbrt(std::numeric_limits<double>::denorm_min()) == std::ldexp(1.0, -358));
  // Subnormals round as the normal number 2^1074 times larger does, scaled back by 2^358.
  for (double x : {3.0, 5e-324 * 7, 1e-310, 2.2e-308, 1.5e-320}) {
    const double normal = std::isnormal(x) ? x : std::ldexp(x, 1074);
    const double subnormal = std::isnormal(x) ? std::ldexp(x, -1074) : x;
    CHECK(portable_cbrt(subnormal) == std::ldexp(portable_cbrt(normal), -358));
    CHECK(ulps_off(portable_cbrt(subnormal), subnormal) <= 0.5);
  }
}

TEST_CASE("portable_cbrt: correctly rounded over every magnitude, never worse than libm") {
  std::mt19937_64 rng(7);
  int64_t checked = 0, beyond_half_ulp = 0, worse_than_libm = 0, exact_libm = 0, odd = 0;
  double worst = 0;
  for (int i = 0; i < 200000; ++i) {
    // Random bits: uniform over exponents, subnormals included.
    const double x = from_bits(rng() & 0x7FEFFFFFFFFFFFFFull);
    if (!(x > 0)) continue;
    ++checked;
    const double y = portable_cbrt(x), libm = std::cbrt(x);
    const double off = ulps_off(y, x);
    worst = std::max(worst, off);
    // Half an ulp, plus the long double root's own error (a thousandth of a double ulp).
    beyond_half_ulp += off > 0.501;
    worse_than_libm += distance(y, x) > distance(libm, x);
    exact_libm += y == libm;
    odd += portable_cbrt(-x) != -y;
  }
  INFO("worst " << worst << " ulp; libm agrees on " << exact_libm << " of " << checked);
  CHECK(checked > 199000);
  CHECK(beyond_half_ulp == 0);
  CHECK(worse_than_libm == 0);
  CHECK(odd == 0);
}
