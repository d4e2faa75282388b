// Closed cutters form a union: the part of one cutter's surface inside another is not on the
// union's boundary. A node put on such a part belongs on the other cutter, or on the curve
// where the two meet. The fit applies this when it snaps nodes; the smoother again when nodes
// have slid across that curve.
#pragma once

#include <cstdint>
#include <vector>

#include "core/cell_labels.h"
#include "core/node_constraint.h"
#include "core/projection_surfaces.h"
#include "core/surface_query.h"
#include "core/vec.h"

namespace hexcut {

class UnionBoundary {
 public:
  // `cutters[c]` is the query of cutter c, `projection` its patches; `tolerance` is how deep
  // inside another cutter a point must be to count as inside. All must outlive this object.
  UnionBoundary(const std::vector<SideField>& sides, const std::vector<SurfaceQuery>& cutters,
                const ProjectionSurfaces& projection, double tolerance);

  double tolerance() const { return tolerance_; }

  // A closed cutter of the same union as one of the surfaces of `c` that strictly contains p;
  // -1 when there is none.
  int32_t cutter_containing(const Vec3& p, const NodeConstraint& c) const;

  // For a node on one surface at p (on its constraint): when p lies inside another cutter of
  // its union, the node is put on that cutter's nearest patch if its projection there is on
  // the boundary, else on the curve where both meet (when it has a dimension left). Returns
  // whether the constraint changed; p becomes the projection onto the new constraint.
  bool move_onto_boundary(NodeConstraint& c, Vec3& p, const Box& box) const;

  // The patch of `cutter` nearest to p.
  int32_t patch_near(int32_t cutter, const Vec3& p) const {
    return projection_.patch_of(cutter, cutters_[cutter].closest(p).triangle);
  }

 private:
  const std::vector<SideField>& sides_;
  const std::vector<SurfaceQuery>& cutters_;
  const ProjectionSurfaces& projection_;
  double tolerance_;
};

}  // namespace hexcut
