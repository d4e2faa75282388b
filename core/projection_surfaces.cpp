#include "core/projection_surfaces.h"

#include <algorithm>

#include "core/tri_surface_components.h"

namespace hexcut {

ProjectionSurfaces::ProjectionSurfaces(const std::vector<TriSurface>& cutters,
                                       double crease_degrees) {
  patch_of_triangle_.resize(cutters.size());
  for (size_t c = 0; c < cutters.size(); ++c) {
    std::vector<int32_t> label;
    const int32_t count = crease_patches(cutters[c], crease_degrees, label);
    const int32_t first = static_cast<int32_t>(patch_surfaces_.size());
    std::vector<std::vector<int32_t>> source_vertex;
    std::vector<TriSurface> pieces = split_by_label(cutters[c], label, count, &source_vertex);
    const std::vector<std::array<int32_t, 2>> rim = boundary_edges(cutters[c]);
    // Per vertex of the cutter: the patches around it, counted up to three.
    std::vector<std::array<int32_t, 3>> patches_at(cutters[c].vertices.size(), {{-1, -1, -1}});
    for (size_t t = 0; t < cutters[c].triangles.size(); ++t)
      for (int32_t v : cutters[c].triangles[t]) {
        std::array<int32_t, 3>& at = patches_at[v];
        for (int32_t& slot : at) {
          if (slot == label[t]) break;
          if (slot < 0) {
            slot = label[t];
            break;
          }
        }
      }
    for (int32_t p = 0; p < count; ++p) {
      // The patch's own rim less the cutter's: the edges where it meets other patches.
      std::vector<std::array<int32_t, 2>> creases;
      std::vector<bool> on_crease(pieces[p].vertices.size(), false);
      for (const auto& [a, b] : boundary_edges(pieces[p])) {
        const int32_t u = source_vertex[p][a], v = source_vertex[p][b];
        if (std::binary_search(rim.begin(), rim.end(),
                               std::array<int32_t, 2>{std::min(u, v), std::max(u, v)}))
          continue;
        creases.push_back({a, b});
        has_creases_ = true;
        on_crease[a] = on_crease[b] = true;
      }
      std::vector<bool> corner(pieces[p].vertices.size(), false);
      for (size_t v = 0; v < corner.size(); ++v)
        corner[v] = patches_at[source_vertex[p][v]][2] >= 0;
      crease_edges_.push_back(std::move(creases));
      corner_vertex_.push_back(std::move(corner));
      crease_vertex_.push_back(std::move(on_crease));
      patch_surfaces_.push_back(std::move(pieces[p]));
      cutter_of_patch_.push_back(static_cast<int32_t>(c));
    }
    for (int32_t& l : label) l += first;
    patch_of_triangle_[c] = std::move(label);
  }
  // Built last: each query keeps a pointer to its surface, which no longer moves.
  queries_.reserve(patch_surfaces_.size());
  for (const TriSurface& patch : patch_surfaces_) queries_.emplace_back(patch);
}

bool ProjectionSurfaces::holds_crease(const NodeConstraint& c) const {
  for (int i = 0; i < c.num_surfaces; ++i)
    for (int j = i + 1; j < c.num_surfaces; ++j)
      if (cutter_of(c.surfaces[i]) == cutter_of(c.surfaces[j])) return true;
  return false;
}

bool ProjectionSurfaces::at_corner(int32_t patch, const SurfacePoint& point) const {
  const int v = feature_vertex(point.feature);
  return v >= 0 && corner_vertex_[patch][patch_surfaces_[patch].triangles[point.triangle][v]];
}

bool ProjectionSurfaces::on_crease(int32_t patch, const SurfacePoint& point) const {
  const std::array<int32_t, 3>& t = patch_surfaces_[patch].triangles[point.triangle];
  if (const int v = feature_vertex(point.feature); v >= 0) return crease_vertex_[patch][t[v]];
  const int e = feature_edge(point.feature);
  if (e < 0) return false;
  const int32_t u = t[e], w = t[(e + 1) % 3];
  return std::binary_search(crease_edges_[patch].begin(), crease_edges_[patch].end(),
                            std::array<int32_t, 2>{std::min(u, w), std::max(u, w)});
}

}  // namespace hexcut
