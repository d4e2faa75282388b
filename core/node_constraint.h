// Where a node of the fitted mesh may go: on up to three cutting surfaces and on the box faces
// it started on. One surface is a sheet to slide on, two meet in a feature curve, three (or a
// surface and two box faces) pin a corner.
#pragma once

#include <array>
#include <bitset>
#include <cstdint>
#include <vector>

#include "core/surface_query.h"
#include "core/vec.h"

namespace hexcut {

struct NodeConstraint {
  uint8_t planes = 0;  // bit 2*axis + side: on box.lo[axis] (side 0) or box.hi[axis] (side 1)
  int8_t num_surfaces = 0;
  std::array<int32_t, 3> surfaces{{-1, -1, -1}};  // projection surface (patch) indices

  bool has_surface(int s) const {
    for (int i = 0; i < num_surfaces; ++i)
      if (surfaces[i] == s) return true;
    return false;
  }
  // Adds a surface; returns false when three are already held.
  bool add_surface(int s) {
    if (has_surface(s)) return true;
    if (num_surfaces == 3) return false;
    surfaces[num_surfaces++] = s;
    return true;
  }
  int constrained_dimensions() const {
    return static_cast<int>(std::bitset<8>(planes).count()) + num_surfaces;
  }
  bool is_fixed() const { return constrained_dimensions() >= 3; }
  bool on_surface() const { return num_surfaces > 0; }
  // True when every plane and surface of `other` also constrains this node.
  bool within(const NodeConstraint& other) const {
    if ((planes & other.planes) != other.planes) return false;
    for (int i = 0; i < other.num_surfaces; ++i)
      if (!has_surface(other.surfaces[i])) return false;
    return true;
  }
};

// Box faces a grid position lies on.
uint8_t box_planes_of(const Vec3& p, const Box& box);
// p put on the box faces of `planes` and kept in the box: the nearest point of the face (of
// the edge segment, the corner) of the box that those planes bound.
Vec3 place_in_box(Vec3 p, uint8_t planes, const Box& box);
// p moved by `step` less its components across its planes, and stopped halfway to any other
// box face the step would reach (along a face p already lies on, it slides): a point moved
// onto the boundary would flatten the hexes it shares with the nodes there.
Vec3 step_within_box(const Vec3& p, Vec3 step, uint8_t planes, const Box& box);

// Nearest point satisfying the constraint (alternating projections onto its surfaces and
// planes; they converge to the curve or corner where those meet transversally). Always in the
// box: where the surfaces meet a box face or edge line only outside the box, the node stops at
// the nearest point of that face or edge segment (the mesh must not leave the box).
Vec3 project_to_constraint(const Vec3& p, const NodeConstraint& constraint,
                           const std::vector<SurfaceQuery>& surfaces, const Box& box);

// Unit normal of the first surface at the point nearest p (zero for unconstrained nodes).
Vec3 constraint_normal(const Vec3& p, const NodeConstraint& constraint,
                       const std::vector<SurfaceQuery>& surfaces);

}  // namespace hexcut
