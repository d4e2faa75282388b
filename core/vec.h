// Small geometric vocabulary shared by the core.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <cmath>
#include <cstdint>
#include <vector>

namespace hexcut {

using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;

struct Box {
  Vec3 lo = Vec3::Zero();
  Vec3 hi = Vec3::Zero();
  Vec3 size() const { return hi - lo; }
  bool contains(const Vec3& p) const {
    return (p.array() >= lo.array()).all() && (p.array() <= hi.array()).all();
  }
  // The empty box, which include() grows.
  static Box empty() { return {Vec3::Constant(INFINITY), Vec3::Constant(-INFINITY)}; }
  void include(const Vec3& p) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
};

// The bounding box of the points (empty for none).
inline Box bounds_of(const std::vector<Vec3>& points) {
  Box box = Box::empty();
  for (const Vec3& p : points) box.include(p);
  return box;
}

}  // namespace hexcut
