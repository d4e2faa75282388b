#include "core/union_boundary.h"

namespace hexcut {

UnionBoundary::UnionBoundary(const std::vector<SideField>& sides,
                             const std::vector<SurfaceQuery>& cutters,
                             const ProjectionSurfaces& projection, double tolerance)
    : sides_(sides), cutters_(cutters), projection_(projection), tolerance_(tolerance) {}

int32_t UnionBoundary::cutter_containing(const Vec3& p, const NodeConstraint& c) const {
  for (const SideField& side : sides_) {
    if (side.cutters.size() < 2) continue;
    auto node_is_on = [&](int32_t cutter) {
      for (int i = 0; i < c.num_surfaces; ++i)
        if (projection_.cutter_of(c.surfaces[i]) == cutter) return true;
      return false;
    };
    bool holds_node_surface = false;
    for (int32_t cutter : side.cutters) holds_node_surface |= node_is_on(cutter);
    if (!holds_node_surface) continue;
    for (int32_t cutter : side.cutters)
      if (!node_is_on(cutter) && cutters_[cutter].closest(p).signed_distance(p) < -tolerance_)
        return cutter;
  }
  return -1;
}

bool UnionBoundary::move_onto_boundary(NodeConstraint& c, Vec3& p, const Box& box) const {
  if (c.num_surfaces != 1) return false;
  const int32_t other_cutter = cutter_containing(p, c);
  if (other_cutter < 0) return false;
  const std::vector<SurfaceQuery>& surfaces = projection_.patches();
  const int32_t other = patch_near(other_cutter, p);
  NodeConstraint switched = c;
  switched.surfaces[0] = other;
  const Vec3 q = project_to_constraint(p, switched, surfaces, box);
  if (cutter_containing(q, switched) < 0) {
    c = switched;
    p = q;
    return true;
  }
  if (c.constrained_dimensions() >= 3) return false;
  c.add_surface(other);
  p = project_to_constraint(p, c, surfaces, box);
  return true;
}

}  // namespace hexcut
