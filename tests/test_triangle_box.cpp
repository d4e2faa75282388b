// triangle_meets_box against hand-made cases and against clipping the triangle to the box.
#include <catch2/catch.hpp>
#include <random>

#include "core/triangle_box.h"

using namespace hexcut;

namespace {

const Box kUnit{Vec3::Zero(), Vec3::Ones()};

// Sutherland-Hodgman: what is left of the triangle after clipping by the six faces.
bool clipped_nonempty(const Vec3& a, const Vec3& b, const Vec3& c, const Box& box) {
  std::vector<Vec3> polygon{a, b, c};
  for (int axis = 0; axis < 3; ++axis)
    for (int side = 0; side < 2; ++side) {
      // Inside where d(p) >= 0.
      auto d = [&](const Vec3& p) {
        return side ? box.hi[axis] - p[axis] : p[axis] - box.lo[axis];
      };
      std::vector<Vec3> out;
      for (size_t i = 0; i < polygon.size(); ++i) {
        const Vec3 &p = polygon[i], &q = polygon[(i + 1) % polygon.size()];
        if (d(p) >= 0) out.push_back(p);
        if ((d(p) >= 0) != (d(q) >= 0)) out.push_back(p + (q - p) * (d(p) / (d(p) - d(q))));
      }
      polygon.swap(out);
      if (polygon.empty()) return false;
    }
  return true;
}

}  // namespace

TEST_CASE("triangle_meets_box: inside, around, beside, and touching the unit box") {
  CHECK(triangle_meets_box({0.2, 0.2, 0.2}, {0.8, 0.2, 0.5}, {0.5, 0.8, 0.7}, kUnit));
  // Every corner outside, the triangle through the middle.
  CHECK(triangle_meets_box({-1, -1, 0.5}, {3, -1, 0.5}, {-1, 3, 0.5}, kUnit));
  CHECK_FALSE(triangle_meets_box({3, 0, 0}, {4, 0, 0}, {3, 1, 0}, kUnit));
  // Overlapping bounding boxes, but the plane x + y + z = 3.5 passes beyond the corner (1,1,1).
  CHECK_FALSE(triangle_meets_box({3.5, 0, 0}, {0, 3.5, 0}, {0, 0, 3.5}, kUnit));
  CHECK(triangle_meets_box({2.9, 0, 0}, {0, 2.9, 0}, {0, 0, 2.9}, kUnit));
  // Separated only by an edge-cross axis: the bounding boxes overlap and the plane cuts the box.
  CHECK_FALSE(triangle_meets_box({-1, 0.5, 0.5}, {-0.75, 1, 1.5}, {0.75, -0.25, 1.5}, kUnit));
  // Touching: in the top face, at one corner, along one edge.
  CHECK(triangle_meets_box({0, 0, 1}, {2, 0, 1}, {0, 2, 1}, kUnit));
  CHECK(triangle_meets_box({1, 1, 1}, {2, 1, 1}, {1, 2, 2}, kUnit));
  CHECK(triangle_meets_box({1, 0, 0}, {1, 1, 0}, {2, 0.5, 0}, kUnit));
  CHECK_FALSE(triangle_meets_box({1 + 1e-9, 0, 0}, {1 + 1e-9, 1, 0}, {2, 0.5, 0}, kUnit));
}

TEST_CASE("triangle_meets_box agrees with clipping on random triangles") {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1.5, 2.5);
  int meets = 0, misses = 0;
  for (int i = 0; i < 20000; ++i) {
    const Vec3 a(u(rng), u(rng), u(rng)), b(u(rng), u(rng), u(rng)), c(u(rng), u(rng), u(rng));
    const Vec3 small_b = a + 0.3 * (b - a), small_c = a + 0.3 * (c - a);  // also small ones
    for (const auto& [p, q] : {std::pair{b, c}, {small_b, small_c}}) {
      const bool expected = clipped_nonempty(a, p, q, kUnit);
      INFO(i);
      REQUIRE(triangle_meets_box(a, p, q, kUnit) == expected);
      (expected ? meets : misses)++;
    }
  }
  CHECK(meets > 1000);  // both outcomes are well represented
  CHECK(misses > 1000);
}
