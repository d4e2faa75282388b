// What the smoother raises: the lower of the scaled Jacobian and the shape of a hex (the
// scaled Jacobian alone lets hexes flatten into slabs with right angles), cubed where it is
// positive: shape^3 needs no cube root, whose last bit differs between libms, and cubing keeps
// the order. Negative when some frame is inverted, so raising it also untangles.
//
// It is the minimum of one value per Jacobian frame (frame_quality), so that the smoother can
// keep the values of the corner frames a moved node does not enter and re-evaluate only the
// other five: cubing is monotonic in floating point too, so the minimum of the cubes is the
// cube of the minimum, bit for bit.
#pragma once

#include <algorithm>
#include <cmath>

#include "core/hex_mesh.h"

namespace hexcut {

// A quality F = s^3 (s > 0) that a caller only compares with values <= F (the Laplacian's
// floor): a frame certainly at least F may then take the value F itself, which a test without
// the square root and the divisions decides. Certainly: with a relative margin far above the
// rounding errors of the few operations involved, and only for products in the normal range.
struct QualityBound {
  explicit QualityBound(double s)
      : value(s * s * s),
        sj_squared(s * (1 + kMargin) * s * (1 + kMargin)),
        shape_cubed(value * (1 + kMargin)) {}
  static constexpr double kMargin = 1e-9;
  double value;        // F, computed as the smoother computes its floor
  double sj_squared;   // a frame with alpha^2 above this times |a|^2|b|^2|c|^2 has sj^3 >= F
  double shape_cubed;  // one with 27 alpha^2 above this times (|a|^2+|b|^2+|c|^2)^3 shape^3 >= F
};

inline bool in_normal_range(double x) { return x >= 1e-250 && x <= 1e250; }

// A frame's value: its scaled Jacobian where that is <= 0, else the lower of its cube and the
// frame's shape^3 = 27 alpha^2 / (|a|^2+|b|^2+|c|^2)^3 (the centre frame has no shape term);
// -infinity for a degenerate frame (a zero-length edge or axis). With a bound, bound->value
// where the frame's value is certainly at least that.
inline double frame_quality(const Vec3& a, const Vec3& b, const Vec3& c, bool with_shape,
                            const QualityBound* bound = nullptr) {
  const double la = a.squaredNorm(), lb = b.squaredNorm(), lc = c.squaredNorm();
  const double alpha = a.dot(b.cross(c));
  const double product = la * lb * lc;
  if (bound && alpha > 0 && in_normal_range(product) &&
      alpha * alpha >= bound->sj_squared * product) {
    if (!with_shape) return bound->value;
    const double sum = la + lb + lc, sum_cubed = sum * sum * sum;
    if (in_normal_range(sum_cubed) && 27 * alpha * alpha >= bound->shape_cubed * sum_cubed)
      return bound->value;
  }
  const double length = std::sqrt(product);
  if (!(length > 0)) return -INFINITY;
  const double sj = alpha / length;
  if (sj <= 0) return sj;
  const double sj_cubed = sj * sj * sj;
  if (!with_shape) return sj_cubed;
  const double sum = la + lb + lc;
  return std::min(sj_cubed, 27 * alpha * alpha / (sum * sum * sum));
}

// frame_quality's value of a frame with a positive determinant, and in `gradient` its
// derivatives with respect to a, b and c: those of the lower of sj^3 and shape^3 (of the
// minimum where it is differentiable). For the direction of the patch ascent.
inline double frame_quality_gradient(const Vec3& a, const Vec3& b, const Vec3& c, bool with_shape,
                                     Vec3 gradient[3]) {
  const Vec3* edge[3] = {&a, &b, &c};
  const Vec3 cofactor[3] = {b.cross(c), c.cross(a), a.cross(b)};
  const double squared[3] = {a.squaredNorm(), b.squaredNorm(), c.squaredNorm()};
  const double alpha = a.dot(cofactor[0]);
  const double length = std::sqrt(squared[0] * squared[1] * squared[2]);
  const double sj = alpha / length, sj_cubed = sj * sj * sj;
  const double sum = squared[0] + squared[1] + squared[2];
  const double shape_cubed = with_shape ? 27 * alpha * alpha / (sum * sum * sum) : INFINITY;
  if (sj_cubed <= shape_cubed) {
    // d sj / d e_i = cofactor_i / length - sj e_i / |e_i|^2.
    for (int i = 0; i < 3; ++i)
      gradient[i] = 3 * sj * sj * (cofactor[i] / length - (sj / squared[i]) * *edge[i]);
    return sj_cubed;
  }
  for (int i = 0; i < 3; ++i)
    gradient[i] = shape_cubed * ((2 / alpha) * cofactor[i] - (6 / sum) * *edge[i]);
  return shape_cubed;
}

inline double corner_quality(const HexCorners& p, int k, const QualityBound* bound = nullptr) {
  const int* n = kHexCornerNeighbors[k];
  return frame_quality(p[n[0]] - p[k], p[n[1]] - p[k], p[n[2]] - p[k], true, bound);
}

inline double centre_quality(const HexCorners& p, const QualityBound* bound = nullptr) {
  const auto [x1, x2, x3] = hex_principal_axes(p);
  return frame_quality(x1, x2, x3, false, bound);
}

// The hex's quality from the minimum of its frame values: -1 if a frame is degenerate.
inline double hex_quality_of(double worst_frame) {
  return worst_frame == -INFINITY ? -1 : worst_frame;
}

// The corners whose frames contain corner k: k itself and its three edge neighbours (bit j
// for corner j).
inline int frames_with_corner(int k) {
  const int* n = kHexCornerNeighbors[k];
  return (1 << k) | (1 << n[0]) | (1 << n[1]) | (1 << n[2]);
}

}  // namespace hexcut
