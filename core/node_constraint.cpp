#include "core/node_constraint.h"

#include <algorithm>
#include <cmath>

namespace hexcut {

uint8_t box_planes_of(const Vec3& p, const Box& box) {
  uint8_t planes = 0;
  for (int axis = 0; axis < 3; ++axis) {
    if (p[axis] == box.lo[axis]) planes |= static_cast<uint8_t>(1 << (2 * axis));
    if (p[axis] == box.hi[axis]) planes |= static_cast<uint8_t>(1 << (2 * axis + 1));
  }
  return planes;
}

Vec3 place_in_box(Vec3 p, uint8_t planes, const Box& box) {
  for (int axis = 0; axis < 3; ++axis) {
    if (planes & (1 << (2 * axis))) p[axis] = box.lo[axis];
    if (planes & (1 << (2 * axis + 1))) p[axis] = box.hi[axis];
  }
  return p.cwiseMax(box.lo).cwiseMin(box.hi);
}

Vec3 step_within_box(const Vec3& p, Vec3 step, uint8_t planes, const Box& box) {
  double fraction = 1;
  for (int axis = 0; axis < 3; ++axis) {
    if (planes & (3 << (2 * axis))) step[axis] = 0;
    if (step[axis] == 0) continue;
    const double room = step[axis] < 0 ? p[axis] - box.lo[axis] : box.hi[axis] - p[axis];
    if (room <= 0) {
      step[axis] = 0;
    } else if (std::abs(step[axis]) >= room) {
      fraction = std::min(fraction, room / (2 * std::abs(step[axis])));
    }
  }
  return place_in_box(p + fraction * step, planes, box);
}

Vec3 project_to_constraint(const Vec3& p, const NodeConstraint& constraint,
                           const std::vector<SurfaceQuery>& surfaces, const Box& box) {
  Vec3 x = place_in_box(p, constraint.planes, box);
  if (constraint.num_surfaces == 0) return x;
  if (constraint.num_surfaces == 1 && constraint.planes == 0) {
    return place_in_box(surfaces[constraint.surfaces[0]].closest(x).point, 0, box);
  }
  const double tolerance = 1e-12 * (box.size().norm() + 1.0);
  for (int iteration = 0; iteration < 64; ++iteration) {
    const Vec3 previous = x;
    for (int s = 0; s < constraint.num_surfaces; ++s) {
      x = surfaces[constraint.surfaces[s]].closest(x).point;
      x = place_in_box(x, constraint.planes, box);
    }
    if ((x - previous).norm() <= tolerance) break;
  }
  return x;
}

Vec3 constraint_normal(const Vec3& p, const NodeConstraint& constraint,
                       const std::vector<SurfaceQuery>& surfaces) {
  if (constraint.num_surfaces == 0) return Vec3::Zero();
  return surfaces[constraint.surfaces[0]].closest(p).normal;
}

}  // namespace hexcut
