// Per-hex quality metrics with Verdict's definitions (DESIGN.md §4), and the one metric table
// (key, label, ranges, direction) that drives every report, histogram and colour map.
//
// Frames: corner k has A_k = [a b c], the edges to kHexCornerNeighbors[k], α_k = a·(b×c).
// The centre frame is X1 = (P1−P0)+(P2−P3)+(P5−P4)+(P6−P7), X2, X3 likewise, α_8 = X1·(X2×X3).
//   scaled Jacobian  min over the 9 frames of α/(|a||b||c|)
//   shape            min over the 8 corners of 3·α^(2/3)/(|a|²+|b|²+|c|²); 0 if any α ≤ 0
//   jacobian         min(α_0..α_7, α_8/64)
//   condition        max over the 8 corners of |A|_F·|A⁻¹|_F/3 (Verdict's max aspect Frobenius)
//   skew             max |X̂i·X̂j| over the three pairs of centre axes
//   edge ratio       longest / shortest of the 12 edges
//   volume           α_8/64, the Jacobian at the centre (what Verdict and vtkMeshQuality report;
//                    exact for parallelepipeds, an approximation for other hexes)
//
// Degenerate hexes (a zero-length edge or centre axis, a flat corner or centre frame, or a
// non-finite corner): Verdict returns 1e30 for the scaled Jacobian there, which reads as better
// than perfect. We report the worst value instead: scaled Jacobian −1, shape 0, skew 1,
// condition and edge ratio kHugeMetric. Jacobian and volume keep their computed value (≈ 0, and
// ≤ 0 for a collapsed corner): they are dimensional, and a sentinel would wreck their averages.
// An inverted (not degenerate) hex gets condition kHugeMetric too, as in Verdict.
#pragma once

#include <array>
#include <cstddef>
#include <vector>

#include "core/hex_mesh.h"

namespace hexcut {

enum class Metric { kScaledJacobian, kShape, kJacobian, kCondition, kSkew, kEdgeRatio, kVolume };
inline constexpr int kNumMetrics = 7;

// Verdict's VERDICT_DBL_MAX: the value of an unbounded metric where it is undefined.
inline constexpr double kHugeMetric = 1e30;

struct MetricInfo {
  Metric metric;
  const char* key;          // JSON and CLI name, e.g. "scaled_jacobian"
  const char* label;        // e.g. "Scaled Jacobian"
  const char* short_label;  // row name of the paper-style table, e.g. "Scaled Jac."
  double acceptable_min, acceptable_max;
  double full_min, full_max;  // ±infinity where unbounded
  bool higher_is_better;
};

// In report order (the paper's: shape, scaled Jacobian, then the others).
const std::vector<MetricInfo>& metric_table();
const MetricInfo& metric_info(Metric metric);

// All metrics of one hex, computed from one evaluation of its frames.
struct HexQuality {
  double scaled_jacobian = 0, shape = 0, jacobian = 0, condition = 0, skew = 0, edge_ratio = 0,
         volume = 0;
  bool degenerate = false;
  // Not degenerate, but some corner or the centre has α ≤ 0.
  bool inverted() const { return !degenerate && jacobian <= 0; }
  double value(Metric metric) const;
};

// A hex with a frame whose |α|/(|a||b||c|) is at most this is degenerate (flat): its edges
// are coplanar within a millionth of a radian. Not the round-off of the determinant (1e-16) but
// that of the nodes' constraints: the fit and the smoother put a node on the straight line
// where two planar faces meet to within 1e-12 of the box, so a quad with three nodes on it has
// a corner of scaled Jacobian 1e-12 to 1e-8, which a bound of 1e-12 passed as valid (two
// cubes' union, inside at 17 cells: min 3e-12).
inline constexpr double kFlatFrame = 1e-6;

HexQuality hex_quality(const HexCorners& corners);

// What decides a hex's validity, exactly as hex_quality decides it, without the other metrics
// (several times cheaper: for checking every hex of a mesh).
struct HexValidity {
  bool degenerate = false;
  bool inverted = false;  // HexQuality::inverted()
};
// `flat_frame`: another bound for flat frames (the fit's, which leaves nearly flat cells to the
// smoother).
HexValidity hex_validity(const HexCorners& corners, double flat_frame = kFlatFrame);

double hex_metric(Metric metric, const HexCorners& corners);

double hex_scaled_jacobian(const HexCorners& corners);
double hex_shape(const HexCorners& corners);
double hex_jacobian(const HexCorners& corners);
double hex_condition(const HexCorners& corners);
double hex_skew(const HexCorners& corners);
double hex_edge_ratio(const HexCorners& corners);
double hex_volume(const HexCorners& corners);

}  // namespace hexcut
