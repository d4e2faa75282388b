// Geometric queries on one cutting surface: closest point, inside/outside sign from the
// angle-weighted pseudonormal (Baerentzen & Aanaes 2005), winding number.
#pragma once

#include <cstdint>
#include <vector>

#include "core/tri_surface.h"
#include "core/triangle_geometry.h"
#include "core/vec.h"

namespace hexcut {

struct SurfacePoint {
  Vec3 point;           // closest point on the surface
  Vec3 normal;          // unit pseudonormal of the feature holding it (outward)
  double distance = 0;  // unsigned distance
  int32_t triangle = -1;
  TriFeature feature = TriFeature::kFace;
  // Signed distance: positive on the side the normals point to (outside).
  double signed_distance(const Vec3& p) const {
    return (p - point).dot(normal) >= 0 ? distance : -distance;
  }
};

// Generalized winding number of `surface` at p (sum of signed solid angles / 4 pi): 1 inside a
// closed outward surface, 0 outside.
double winding_number(const TriSurface& surface, const Vec3& p);

class SurfaceQuery {
 public:
  explicit SurfaceQuery(const TriSurface& surface);

  const TriSurface& surface() const { return *surface_; }
  Box bounds() const { return nodes_.empty() ? Box{} : nodes_[0].box; }

  // Closest point of the whole surface (BVH, nearest-first).
  SurfacePoint closest(const Vec3& p) const;
  // Closest point on one triangle, with the pseudonormal of the feature holding it.
  SurfacePoint closest_on_triangle(const Vec3& p, int32_t triangle) const;
  double winding_number(const Vec3& p) const { return hexcut::winding_number(*surface_, p); }
  // Unit normal of a triangle.
  const Vec3& face_normal(int32_t triangle) const { return face_normals_[triangle]; }

 private:
  struct BvhNode {
    Box box;
    int32_t first = 0;  // leaf: first triangle in order_; inner: index of the left child
    int32_t count = 0;  // leaf: number of triangles; inner: 0 (right child = first + 1)
  };
  void build_bvh();
  void build_pseudonormals();
  Vec3 feature_normal(int32_t triangle, TriFeature feature) const;

  const TriSurface* surface_;
  std::vector<BvhNode> nodes_;
  std::vector<int32_t> order_;  // triangle ids in leaf order
  std::vector<Vec3> face_normals_;
  std::vector<Vec3> vertex_normals_;
  std::vector<std::array<int32_t, 3>> triangle_edges_;  // edge id of AB, BC, CA
  std::vector<Vec3> edge_normals_;
};

}  // namespace hexcut
