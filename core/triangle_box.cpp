#include "core/triangle_box.h"

#include <algorithm>
#include <cmath>

namespace hexcut {
namespace {

// True when `axis` separates the triangle (corners relative to the box centre) from the box.
bool separates(const Vec3& axis, const Vec3 (&v)[3], const Vec3& half) {
  const double p0 = axis.dot(v[0]), p1 = axis.dot(v[1]), p2 = axis.dot(v[2]);
  const double radius = half.dot(axis.cwiseAbs());
  // A relative slack so that a triangle lying in a face of the box is not separated by the
  // rounding of its own projection.
  const double slack = 1e-12 * (radius + std::max({std::abs(p0), std::abs(p1), std::abs(p2)}));
  return std::min({p0, p1, p2}) > radius + slack || std::max({p0, p1, p2}) < -radius - slack;
}

}  // namespace

bool triangle_meets_box(const Vec3& a, const Vec3& b, const Vec3& c, const Box& box) {
  const Vec3 centre = (box.lo + box.hi) / 2, half = (box.hi - box.lo) / 2;
  const Vec3 v[3] = {a - centre, b - centre, c - centre};
  const Vec3 edges[3] = {v[1] - v[0], v[2] - v[1], v[0] - v[2]};
  for (int axis = 0; axis < 3; ++axis)
    if (separates(Vec3::Unit(axis), v, half)) return false;
  if (separates(edges[0].cross(edges[1]), v, half)) return false;
  for (int axis = 0; axis < 3; ++axis)
    for (const Vec3& e : edges)
      if (separates(Vec3::Unit(axis).cross(e), v, half)) return false;
  return true;
}

}  // namespace hexcut
