// Closest point on a triangle, with the feature (vertex, edge or face) that holds it.
#pragma once

#include "core/vec.h"

namespace hexcut {

// Which part of triangle (a, b, c) holds a closest point.
enum class TriFeature : int8_t { kVertexA, kVertexB, kVertexC, kEdgeAB, kEdgeBC, kEdgeCA, kFace };

// The corner (0, 1, 2 for a, b, c) that holds the point, or -1 for an edge or the face.
inline int feature_vertex(TriFeature f) {
  return f <= TriFeature::kVertexC ? static_cast<int>(f) : -1;
}

// The edge that holds the point, by its first corner (0: ab, 1: bc, 2: ca), or -1 for a vertex
// or the face.
inline int feature_edge(TriFeature f) {
  return f >= TriFeature::kEdgeAB && f <= TriFeature::kEdgeCA
             ? static_cast<int>(f) - static_cast<int>(TriFeature::kEdgeAB)
             : -1;
}

struct TriClosest {
  Vec3 point;
  TriFeature feature;
};

// Ericson, Real-Time Collision Detection, 5.1.5: Voronoi regions of the triangle.
TriClosest closest_point_on_triangle(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c);

}  // namespace hexcut
