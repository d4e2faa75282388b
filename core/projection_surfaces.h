// The surfaces that mesh nodes are projected onto: every cutter split at its sharp creases into
// smooth patches. A node on two patches of one cutter lies on their crease, on three at a
// corner, exactly as a node on two cutters lies on their intersection curve.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "core/node_constraint.h"
#include "core/surface_query.h"
#include "core/tri_surface.h"

namespace hexcut {

class ProjectionSurfaces {
 public:
  // `cutters` must outlive this object.
  ProjectionSurfaces(const std::vector<TriSurface>& cutters, double crease_degrees);

  const std::vector<SurfaceQuery>& patches() const { return queries_; }
  int32_t cutter_of(int32_t patch) const { return cutter_of_patch_[patch]; }
  int32_t patch_of(int32_t cutter, int32_t triangle) const {
    return patch_of_triangle_[cutter][triangle];
  }
  int32_t num_patches() const { return static_cast<int32_t>(queries_.size()); }
  // Whether a closest point on `patch` lies on one of its creases (on an edge or vertex where
  // it meets another patch of its cutter, not on the cutter's own rim).
  bool on_crease(int32_t patch, const SurfacePoint& point) const;
  bool has_creases() const { return has_creases_; }
  // Whether a node constrained by `c` is held on a crease: on two or three patches of one
  // cutter.
  bool holds_crease(const NodeConstraint& c) const;
  // Whether a closest point on `patch` is a corner: a vertex where three or more patches meet.
  bool at_corner(int32_t patch, const SurfacePoint& point) const;

 private:
  std::vector<TriSurface> patch_surfaces_;
  std::vector<SurfaceQuery> queries_;
  std::vector<int32_t> cutter_of_patch_;
  std::vector<std::vector<int32_t>> patch_of_triangle_;
  // Per patch: its crease edges (vertex ids of the patch, smaller first, sorted) and whether
  // each of its vertices lies on a crease.
  std::vector<std::vector<std::array<int32_t, 2>>> crease_edges_;
  std::vector<std::vector<bool>> crease_vertex_;
  std::vector<std::vector<bool>> corner_vertex_;
  bool has_creases_ = false;
};

}  // namespace hexcut
