#include "core/portable_math.h"

#include <array>
#include <cmath>
#include <cstdint>

namespace hexcut {
namespace {

// atan(t) for 0 <= t <= 1: two half-angle reductions bring t below tan(pi/16) ~ 0.199, where
// the Taylor series to t^19 is exact to double precision.
double atan_unit(double t) {
  for (int i = 0; i < 2; ++i) t = t / (1.0 + std::sqrt(1.0 + t * t));
  const double t2 = t * t;
  double sum = 0;
  for (int k = 19; k >= 1; k -= 2) sum = 1.0 / k - t2 * sum;
  // sum = 1 - t2/3 + t2^2/5 ... built backwards; atan(t) = t * sum.
  return 4.0 * t * sum;
}

// Unsigned integers below 2^192 as six base-2^32 digits, least significant first: room for
// the cube of a 54-bit integer, which decides a cube root's rounding exactly.
using Wide = std::array<uint32_t, 6>;

// v · 2^(32·digits).
Wide wide(uint64_t v, int digits) {
  Wide w{};
  w[digits] = static_cast<uint32_t>(v);
  w[digits + 1] = static_cast<uint32_t>(v >> 32);
  return w;
}

// a · b, for a product below 2^192.
Wide times(const Wide& a, uint64_t b) {
  Wide out{};
  const uint32_t halves[2] = {static_cast<uint32_t>(b), static_cast<uint32_t>(b >> 32)};
  for (int j = 0; j < 2; ++j) {
    uint64_t carry = 0;
    for (int i = 0; i + j < 6; ++i) {
      const uint64_t t = uint64_t{a[i]} * halves[j] + out[i + j] + carry;  // < 2^64
      out[i + j] = static_cast<uint32_t>(t);
      carry = t >> 32;
    }
  }
  return out;
}

Wide cube(uint64_t v) { return times(times(wide(v, 0), v), v); }

bool less(const Wide& a, const Wide& b) {
  for (int i = 5; i >= 0; --i) {
    if (a[i] != b[i]) return a[i] < b[i];
  }
  return false;
}

}  // namespace

double portable_cbrt(double x) {
  if (x < 0) return -portable_cbrt(-x);
  if (!(x > 0) || std::isinf(x)) return x;
  // x = m · 2^(3q + r) with m in [1, 2) and r in {0, 1, 2}: cbrt(x) = cbrt(m · 2^r) · 2^q.
  int e;
  const double m = 2 * std::frexp(x, &e);
  --e;
  const int q = (e >= 0 ? e : e - 2) / 3;
  const int r = e - 3 * q;
  const double a = std::ldexp(m, r);  // in [1, 8), so its root is in [1, 2)
  // A quartic fit of cbrt(m) (within 3e-5), times cbrt(2^r); two Newton steps reach an ulp.
  constexpr double kRootOf2[3] = {1, 1.2599210498948732, 1.5874010519681994};
  double y = (0.5087655 + m * (0.7135151 + m * (-0.2962064 + m * (0.0842782 - m * 0.0103309)))) *
             kRootOf2[r];
  for (int i = 0; i < 2; ++i) y -= (y - a / (y * y)) * (1.0 / 3);
  // y = Y · 2^-52. The exact root rounds to Y when it lies between the midpoints
  // (2Y ± 1) · 2^-53, i.e. when a · 2^159 = M · 2^(107 + r), M = m · 2^52, lies between their
  // cubes (2Y ± 1)^3, all integers: step Y until it does. No cube of an odd number equals the
  // even M · 2^(107 + r), so there are no ties.
  const double two52 = 4503599627370496.0;
  uint64_t root = static_cast<uint64_t>(std::fmin(std::fmax(y, 1.0), 2.0) * two52);
  const Wide scaled = times(wide(static_cast<uint64_t>(m * two52), 3), uint64_t{1} << (11 + r));
  while (less(cube(2 * root + 1), scaled)) ++root;
  while (less(scaled, cube(2 * root - 1))) --root;
  return std::ldexp(static_cast<double>(root), q - 52);
}

double portable_atan2(double y, double x) {
  constexpr double kPi = 3.14159265358979323846;
  if (y < 0) return -portable_atan2(-y, x);
  if (y == 0) return x >= 0 ? 0.0 : kPi;
  if (x == 0) return kPi / 2;
  const double ax = std::abs(x);
  const double base = y <= ax ? atan_unit(y / ax) : kPi / 2 - atan_unit(ax / y);
  return x > 0 ? base : kPi - base;
}

double portable_angle(const Vec3& a, const Vec3& b) {
  return portable_atan2(a.cross(b).norm(), a.dot(b));
}

}  // namespace hexcut
