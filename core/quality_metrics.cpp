#include "core/quality_metrics.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/portable_math.h"

namespace hexcut {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
// An edge shorter than this times the longest edge has collapsed: no usable hex is that thin,
// and up to 500 cells along the box it takes in the nodes that the mesh check calls
// coincident (within 1e-9 of the box diagonal).
constexpr double kCollapsedEdge = 1e-6;

}  // namespace

const std::vector<MetricInfo>& metric_table() {
  // Acceptable ranges: the paper's for shape and scaled Jacobian; Verdict's for the others
  // (condition [1, 8] as Verdict/CUBIT document for the hex condition number). Verdict gives
  // no acceptable range for the hex edge ratio, so its full range stands in.
  static const std::vector<MetricInfo> table = {
      {Metric::kShape, "shape", "Shape", "Shape", 0.3, 1, 0, 1, true},
      {Metric::kScaledJacobian, "scaled_jacobian", "Scaled Jacobian", "Scaled Jac.", 0.5, 1, -1, 1,
       true},
      {Metric::kJacobian, "jacobian", "Jacobian", "Jacobian", 0, kInf, -kInf, kInf, true},
      {Metric::kCondition, "condition", "Condition (max aspect Frobenius)", "Condition", 1, 8, 1,
       kInf, false},
      {Metric::kSkew, "skew", "Skew", "Skew", 0, 0.5, 0, 1, false},
      {Metric::kEdgeRatio, "edge_ratio", "Edge ratio", "Edge ratio", 1, kInf, 1, kInf, false},
      {Metric::kVolume, "volume", "Volume", "Volume", 0, kInf, -kInf, kInf, true},
  };
  return table;
}

const MetricInfo& metric_info(Metric metric) {
  const auto& table = metric_table();
  return *std::find_if(table.begin(), table.end(),
                       [metric](const MetricInfo& info) { return info.metric == metric; });
}

double HexQuality::value(Metric metric) const {
  switch (metric) {
    case Metric::kScaledJacobian:
      return scaled_jacobian;
    case Metric::kShape:
      return shape;
    case Metric::kJacobian:
      return jacobian;
    case Metric::kCondition:
      return condition;
    case Metric::kSkew:
      return skew;
    case Metric::kEdgeRatio:
      return edge_ratio;
    case Metric::kVolume:
      return volume;
  }
  return 0;
}

namespace {

// min over the corners of 3·α^(2/3)/F (F = |a|²+|b|²+|c|², every α > 0), bit for bit as that
// expression evaluates, with few cube roots: shape³ = 27·α²/F³ orders the corners without
// one, and only corners within round-off of the smallest r = α²/F³ can hold the minimum
// (their r differ by ~10 ulp at most when their shapes tie; 1e-9 is far above that). Among
// those, corners with the same α² share a cube root, and the largest F gives their smallest
// quotient. Without normal numbers throughout, every corner is evaluated.
double min_corner_shape(const double (&alpha2)[8], const double (&frobenius2)[8]) {
  double r[8];
  bool normal = true;
  for (int k = 0; k < 8; ++k) {
    const double f3 = frobenius2[k] * frobenius2[k] * frobenius2[k];
    r[k] = alpha2[k] / f3;
    normal &= std::isnormal(alpha2[k]) && std::isnormal(f3) && std::isnormal(r[k]);
  }
  double min_shape = kInf;
  if (!normal) {
    for (int k = 0; k < 8; ++k)
      min_shape = std::min(min_shape, 3 * portable_cbrt(alpha2[k]) / frobenius2[k]);
    return min_shape;
  }
  const double cutoff = *std::min_element(r, r + 8) * (1 + 1e-9);
  bool done[8] = {};
  for (int k = 0; k < 8; ++k) {
    if (done[k] || r[k] > cutoff) continue;
    double f = frobenius2[k];
    for (int j = k + 1; j < 8; ++j) {
      if (r[j] <= cutoff && alpha2[j] == alpha2[k]) {
        f = std::max(f, frobenius2[j]);
        done[j] = true;
      }
    }
    min_shape = std::min(min_shape, 3 * portable_cbrt(alpha2[k]) / f);
  }
  return min_shape;
}

// The frames of one hex. kAllMetrics = false evaluates only what decides degenerate and
// inverted (no shape, condition, skew or edge ratio).
template <bool kAllMetrics>
HexQuality evaluate_hex(const HexCorners& p, double flat_frame) {
  HexQuality q;
  bool degenerate = false;
  for (const Vec3& c : p) degenerate |= !c.allFinite();

  double min_sj = kInf, min_alpha = kInf, max_condition = 0;
  double min_len2 = kInf, max_len2 = 0;
  double alpha2[8], frobenius2[8];
  bool flat_or_inverted_corner = false;
  for (int k = 0; k < 8; ++k) {
    const int* nb = kHexCornerNeighbors[k];
    const Vec3 a = p[nb[0]] - p[k], b = p[nb[1]] - p[k], c = p[nb[2]] - p[k];
    const Vec3 bc = b.cross(c);
    const double alpha = a.dot(bc);
    const double la2 = a.squaredNorm(), lb2 = b.squaredNorm(), lc2 = c.squaredNorm();
    // Every edge is in two corner frames; the lengths of all 12 pass through here.
    min_len2 = std::min({min_len2, la2, lb2, lc2});
    max_len2 = std::max({max_len2, la2, lb2, lc2});
    const double lengths = std::sqrt(la2 * lb2 * lc2);
    const double sj = lengths > 0 ? alpha / lengths : 0;
    degenerate |= std::abs(sj) <= flat_frame;
    min_sj = std::min(min_sj, sj);
    min_alpha = std::min(min_alpha, alpha);
    if constexpr (kAllMetrics) {
      frobenius2[k] = la2 + lb2 + lc2;
      alpha2[k] = alpha * alpha;
      if (alpha > 0) {
        const Vec3 ca = c.cross(a), ab = a.cross(b);
        const double adjugate2 = bc.squaredNorm() + ca.squaredNorm() + ab.squaredNorm();
        max_condition = std::max(max_condition, std::sqrt(frobenius2[k] * adjugate2) / (3 * alpha));
      } else {
        flat_or_inverted_corner = true;
        max_condition = kHugeMetric;
      }
    }
  }
  degenerate |= !(min_len2 > kCollapsedEdge * kCollapsedEdge * max_len2);

  const auto [x1, x2, x3] = hex_principal_axes(p);
  const double n1 = x1.norm(), n2 = x2.norm(), n3 = x3.norm();
  const double alpha8 = x1.dot(x2.cross(x3));
  const double max_axis = std::max({n1, n2, n3});
  degenerate |= !(std::min({n1, n2, n3}) > kCollapsedEdge * max_axis);
  if (!degenerate) {
    const double sj_centre = alpha8 / (n1 * n2 * n3);
    degenerate |= std::abs(sj_centre) <= flat_frame;
    min_sj = std::min(min_sj, sj_centre);
  }

  q.jacobian = std::min(min_alpha, alpha8 / 64);
  q.volume = alpha8 / 64;
  q.degenerate = degenerate;
  if (degenerate) {
    q.scaled_jacobian = -1;
    q.shape = 0;
    q.condition = kHugeMetric;
    q.skew = 1;
    q.edge_ratio = kHugeMetric;
    return q;
  }
  // Clamped to their mathematical ranges, so round-off never makes a perfect hex "outside".
  q.scaled_jacobian = std::clamp(min_sj, -1.0, 1.0);
  if constexpr (kAllMetrics) {
    q.shape = flat_or_inverted_corner ? 0 : std::min(min_corner_shape(alpha2, frobenius2), 1.0);
    q.condition = std::max(max_condition, 1.0);
    const Vec3 u1 = x1 / n1, u2 = x2 / n2, u3 = x3 / n3;
    q.skew =
        std::min(1.0, std::max({std::abs(u1.dot(u2)), std::abs(u1.dot(u3)), std::abs(u2.dot(u3))}));
    q.edge_ratio = std::sqrt(max_len2 / min_len2);
  }
  return q;
}

}  // namespace

HexQuality hex_quality(const HexCorners& p) { return evaluate_hex<true>(p, kFlatFrame); }

HexValidity hex_validity(const HexCorners& p, double flat_frame) {
  const HexQuality q = evaluate_hex<false>(p, flat_frame);
  return {q.degenerate, q.inverted()};
}

double hex_metric(Metric metric, const HexCorners& corners) {
  return hex_quality(corners).value(metric);
}

double hex_scaled_jacobian(const HexCorners& c) { return hex_quality(c).scaled_jacobian; }
double hex_shape(const HexCorners& c) { return hex_quality(c).shape; }
double hex_jacobian(const HexCorners& c) { return hex_quality(c).jacobian; }
double hex_condition(const HexCorners& c) { return hex_quality(c).condition; }
double hex_skew(const HexCorners& c) { return hex_quality(c).skew; }
double hex_edge_ratio(const HexCorners& c) { return hex_quality(c).edge_ratio; }
double hex_volume(const HexCorners& c) { return hex_quality(c).volume; }

}  // namespace hexcut
