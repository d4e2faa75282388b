// Distance from a point to a segment, or to the nearest of some segments, for tests that
// measure how near mesh edges run to a curve.
#pragma once

#include <algorithm>
#include <cmath>
#include <utility>
#include <vector>

#include "core/vec.h"

namespace hexcut::test {

inline double segment_distance(const Vec3& p, const Vec3& a, const Vec3& b) {
  const Vec3 d = b - a;
  const double t = std::clamp((p - a).dot(d) / d.squaredNorm(), 0.0, 1.0);
  return (a + t * d - p).norm();
}

// Infinite without segments.
inline double distance_to_segments(const Vec3& p,
                                   const std::vector<std::pair<Vec3, Vec3>>& segments) {
  double d = INFINITY;
  for (const auto& [a, b] : segments) d = std::min(d, segment_distance(p, a, b));
  return d;
}

}  // namespace hexcut::test
