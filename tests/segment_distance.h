// Distance from a point to a segment, for tests that measure how near mesh edges run to a curve.
#pragma once

#include <algorithm>

#include "core/vec.h"

namespace hexcut::test {

inline double segment_distance(const Vec3& p, const Vec3& a, const Vec3& b) {
  const Vec3 d = b - a;
  const double t = std::clamp((p - a).dot(d) / d.squaredNorm(), 0.0, 1.0);
  return (a + t * d - p).norm();
}

}  // namespace hexcut::test
