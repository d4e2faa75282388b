#include <catch2/catch.hpp>
#include <cmath>
#include <limits>
#include <string>

#include "core/grid.h"
#include "core/quality.h"

using namespace hexcut;

namespace {

HexCorners unit_cube() {
  return {Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(1, 1, 0), Vec3(0, 1, 0),
          Vec3(0, 0, 1), Vec3(1, 0, 1), Vec3(1, 1, 1), Vec3(0, 1, 1)};
}

// The reference hex of DESIGN.md §4 (Verdict's test hex).
HexCorners reference_hex() {
  return {Vec3(-.2, -.7, -.3), Vec3(-.7, .4, -.6), Vec3(-.5, .5, .3), Vec3(-.3, -.5, .5),
          Vec3(.5, -.8, -.2),  Vec3(.4, .4, -.6),  Vec3(.2, .5, .2),  Vec3(.5, -.3, .8)};
}

HexMesh mesh_of(const std::vector<HexCorners>& hexes) {
  HexMesh mesh;
  for (const HexCorners& c : hexes) {
    for (const Vec3& p : c) mesh.hex_verts.push_back(mesh.add_node(p));
    mesh.hex_region.push_back(0);
  }
  return mesh;
}

}  // namespace

TEST_CASE("quality: unit cube is perfect") {
  const HexQuality q = hex_quality(unit_cube());
  CHECK_FALSE(q.degenerate);
  CHECK(q.scaled_jacobian == Approx(1).margin(1e-12));
  CHECK(q.shape == Approx(1).margin(1e-12));
  CHECK(q.jacobian == Approx(1).margin(1e-12));
  CHECK(q.condition == Approx(1).margin(1e-12));
  CHECK(q.skew == Approx(0).margin(1e-12));
  CHECK(q.edge_ratio == Approx(1).margin(1e-12));
  CHECK(q.volume == Approx(1).margin(1e-12));
}

TEST_CASE("quality: Verdict reference hex") {
  const HexCorners c = reference_hex();
  CHECK(hex_scaled_jacobian(c) == Approx(0.77784951012).margin(1e-9));
  CHECK(hex_shape(c) == Approx(0.78978528102).margin(1e-9));
  CHECK(hex_skew(c) == Approx(0.24588970374).margin(1e-9));
  CHECK(hex_condition(c) == Approx(1.2730598257).margin(1e-9));
  CHECK(hex_jacobian(c) == Approx(0.477).margin(1e-9));
  // vtkMeshQuality 9.1 (python3-vtk9) on the same hex: edge ratio and the centre-Jacobian volume.
  CHECK(hex_edge_ratio(c) == Approx(1.7944358444926363).margin(1e-9));
  CHECK(hex_volume(c) == Approx(0.8130625).margin(1e-12));
  CHECK(hex_metric(Metric::kShape, c) == hex_shape(c));
}

TEST_CASE("quality: inside-out cube") {
  HexCorners c = unit_cube();
  // Swapping the bottom and top faces mirrors every frame.
  std::swap_ranges(c.begin(), c.begin() + 4, c.begin() + 4);
  const HexQuality q = hex_quality(c);
  CHECK_FALSE(q.degenerate);
  CHECK(q.inverted());
  CHECK(q.scaled_jacobian == Approx(-1).margin(1e-12));
  CHECK(q.shape == 0);
  CHECK(q.jacobian == Approx(-1).margin(1e-12));
  CHECK(q.volume == Approx(-1).margin(1e-12));
  CHECK(q.condition == kHugeMetric);
}

TEST_CASE("quality: a degenerate hex gets the worst value of each metric") {
  HexCorners collapsed = unit_cube();
  collapsed[1] = collapsed[0];  // zero-length edge: Verdict would report SJ 1e30
  HexCorners flat = unit_cube();
  for (int k = 4; k < 8; ++k) flat[k].z() = 0;
  HexCorners nan_corner = unit_cube();
  nan_corner[6].x() = std::nan("");
  for (const HexCorners& c : {collapsed, flat, nan_corner}) {
    const HexQuality q = hex_quality(c);
    CHECK(q.degenerate);
    CHECK_FALSE(q.inverted());
    CHECK(q.scaled_jacobian == -1);
    CHECK(q.shape == 0);
    CHECK(q.skew == 1);
    CHECK(q.condition == kHugeMetric);
    CHECK(q.edge_ratio == kHugeMetric);
  }
  // The dimensional metrics keep their value: the collapsed corner has a zero Jacobian.
  CHECK(hex_jacobian(collapsed) == 0);
  CHECK(hex_volume(flat) == 0);
}

TEST_CASE("quality: a corner flat to within 1e-6 is degenerate, not a tiny positive value") {
  // Corner 0 between corners 3 and 1 on a straight line, but for `bend`: a quad with three
  // nodes on the line where two planar faces meet, as the fit left them. Its frame has scaled
  // Jacobian `bend` (to first order): 1e-8 is the constraints' round-off, not a hex.
  auto bent_at_corner_0 = [](double bend) {
    HexCorners c = unit_cube();
    c[3] = Vec3(-1, bend, 0);
    return c;
  };
  const HexQuality flat = hex_quality(bent_at_corner_0(1e-8));
  CHECK(flat.degenerate);
  CHECK(flat.scaled_jacobian == -1);
  CHECK(hex_validity(bent_at_corner_0(1e-8)).degenerate);
  const HexQuality poor = hex_quality(bent_at_corner_0(1e-5));
  CHECK_FALSE(poor.degenerate);
  CHECK_FALSE(poor.inverted());
  CHECK(poor.scaled_jacobian == Approx(1e-5).epsilon(1e-3));
}

TEST_CASE("quality: an edge a millionth of its hex's longest has collapsed") {
  // Such a hex is degenerate, so that the smoothing's repairs see it: Newton sweeps that slid
  // two curve nodes together left hexes valid by their corners' Jacobians, with nodes that the
  // mesh check called coincident.
  auto shortened = [](double length) {
    HexCorners c = unit_cube();
    c[1] = c[0] + Vec3(length, 0, 0);
    return c;
  };
  CHECK(hex_validity(shortened(1e-7)).degenerate);
  const HexQuality poor = hex_quality(shortened(1e-5));
  CHECK_FALSE(poor.degenerate);
  CHECK_FALSE(poor.inverted());
}

TEST_CASE("quality: scaled and rotated cubes keep scaled Jacobian 1") {
  const Eigen::Matrix3d rotation =
      (Eigen::AngleAxisd(0.7, Vec3(1, 2, 3).normalized())).toRotationMatrix();
  HexCorners c = unit_cube();
  for (Vec3& p : c) p = rotation * (p * 3.5) + Vec3(10, -4, 2);
  const HexQuality q = hex_quality(c);
  CHECK(q.scaled_jacobian == Approx(1).margin(1e-12));
  CHECK(q.shape == Approx(1).margin(1e-12));
  CHECK(q.condition == Approx(1).margin(1e-12));
  CHECK(q.volume == Approx(3.5 * 3.5 * 3.5).epsilon(1e-12));
  CHECK(q.jacobian == Approx(3.5 * 3.5 * 3.5).epsilon(1e-12));
}

TEST_CASE("quality: a box has SJ 1 but shape and edge ratio see its aspect") {
  HexCorners c = unit_cube();
  for (Vec3& p : c) p.x() *= 4;
  const HexQuality q = hex_quality(c);
  CHECK(q.scaled_jacobian == Approx(1).margin(1e-12));
  CHECK(q.edge_ratio == Approx(4).margin(1e-12));
  // Corner frame diag(4,1,1): shape = 3·16^(1/3)/18, condition = sqrt(18·(1+16+16))/(3·4).
  CHECK(q.shape == Approx(3 * std::cbrt(16.0) / 18).margin(1e-12));
  CHECK(q.condition == Approx(std::sqrt(18.0 * 33.0) / 12).margin(1e-12));
}

TEST_CASE("quality: the metric table") {
  const auto& table = metric_table();
  REQUIRE(table.size() == size_t(kNumMetrics));
  CHECK(std::string(table[0].key) == "shape");
  CHECK(std::string(table[1].short_label) == "Scaled Jac.");
  const MetricInfo& sj = metric_info(Metric::kScaledJacobian);
  CHECK(sj.acceptable_min == 0.5);
  CHECK(sj.acceptable_max == 1);
  CHECK(sj.higher_is_better);
  CHECK(metric_info(Metric::kShape).acceptable_min == 0.3);
  CHECK_FALSE(metric_info(Metric::kSkew).higher_is_better);
  for (const MetricInfo& info : table) CHECK(&metric_info(info.metric) == &info);
}

TEST_CASE("quality: stats are the sample mean and standard deviation") {
  const MetricInfo& sj = metric_info(Metric::kScaledJacobian);
  const MetricStats s = metric_stats({0.2, 0.6, 0.8, 1.0}, sj);
  CHECK(s.count == 4);
  CHECK(s.average == Approx(0.65).margin(1e-15));
  // Deviations -0.45, -0.05, 0.15, 0.35: squares sum to 0.35; /(n-1) = 0.35/3.
  CHECK(s.std_dev == Approx(std::sqrt(0.35 / 3)).margin(1e-15));
  CHECK(s.min == 0.2);
  CHECK(s.max == 1.0);
  CHECK(s.outside_acceptable == 1);

  const MetricStats one = metric_stats({0.7}, sj);
  CHECK(one.std_dev == 0);
  CHECK(one.average == 0.7);
  const MetricStats none = metric_stats({}, sj);
  CHECK(none.count == 0);
  CHECK(none.average == 0);
  const MetricStats with_nan = metric_stats({0.9, std::nan(""), 0.7}, sj);
  CHECK(with_nan.count == 3);
  CHECK(with_nan.outside_acceptable == 1);
  CHECK(with_nan.average == Approx(0.8).margin(1e-15));
}

TEST_CASE("quality: histogram bins, clamping and NaN") {
  const double inf = std::numeric_limits<double>::infinity();
  const Histogram h =
      histogram({-5, -1, -0.99, 0, 0.49, 0.5, 0.999, 1, 7, inf, -inf, std::nan("")}, -1, 1, 4);
  REQUIRE(h.counts.size() == 4);
  // Bins [-1,-.5) [-.5,0) [0,.5) [.5,1]; outside values clamp to the end bins; NaN dropped.
  CHECK(h.counts[0] == 4);  // -5, -1, -0.99, -inf
  CHECK(h.counts[1] == 0);
  CHECK(h.counts[2] == 2);  // 0, 0.49
  CHECK(h.counts[3] == 5);  // 0.5, 0.999, 1, 7, inf
  CHECK(histogram({1, 2}, 0, 1, 0).counts.empty());
  CHECK(histogram({1, 2}, 1, 1, 3).counts[0] == 2);
}

TEST_CASE("quality: report over a mesh, JSON and table") {
  HexCorners box = unit_cube();
  for (Vec3& p : box) p.x() *= 4;
  HexCorners inverted = unit_cube();
  std::swap_ranges(inverted.begin(), inverted.begin() + 4, inverted.begin() + 4);
  const HexMesh mesh = mesh_of({unit_cube(), reference_hex(), box, inverted});

  const std::vector<double> sj = mesh_metric(mesh, Metric::kScaledJacobian);
  REQUIRE(sj.size() == 4);
  CHECK(sj[1] == Approx(0.77784951012).margin(1e-9));
  CHECK(sj[3] == Approx(-1).margin(1e-12));

  const QualityReport r = quality_report(mesh);
  CHECK(r.hexes == 4);
  const MetricStats& s = r[Metric::kScaledJacobian];
  const MetricStats expected = metric_stats(sj, metric_info(Metric::kScaledJacobian));
  CHECK(s.average == Approx(expected.average).margin(1e-15));
  CHECK(s.std_dev == Approx(expected.std_dev).margin(1e-15));
  CHECK(s.average == Approx((1 + 0.77784951012 + 1 - 1) / 4).margin(1e-9));
  CHECK(s.min == Approx(-1).margin(1e-12));
  CHECK(s.outside_acceptable == 1);
  CHECK(r[Metric::kEdgeRatio].max == Approx(4).margin(1e-12));
  CHECK(r[Metric::kVolume].count == 4);
  // SJ histogram on [-1, 1] in 20 bins: -1 → bin 0; 0.778 → bin 17; 1, 1 → bin 19.
  REQUIRE(r.scaled_jacobian_histogram.counts.size() == 20);
  CHECK(r.scaled_jacobian_histogram.counts[0] == 1);
  CHECK(r.scaled_jacobian_histogram.counts[17] == 1);
  CHECK(r.scaled_jacobian_histogram.counts[19] == 2);
  CHECK(r.shape_histogram.counts[0] == 1);  // the inverted hex has shape 0

  const nlohmann::json j = to_json(r);
  CHECK(j["hexes"] == 4);
  CHECK(j["metrics"]["scaled_jacobian"]["outside_acceptable"] == 1);
  CHECK(j["metrics"]["scaled_jacobian"]["acceptable"][0] == 0.5);
  CHECK(j["metrics"]["jacobian"]["acceptable"][1].is_null());
  CHECK(j["metrics"]["shape"]["min"] == 0.0);
  CHECK(j["histograms"]["shape"]["counts"].size() == 20);

  const std::string table = format_quality_table(r);
  const auto shape_row = table.find("Shape");
  const auto sj_row = table.find("Scaled Jac.");
  REQUIRE(shape_row != std::string::npos);
  REQUIRE(sj_row != std::string::npos);
  CHECK(shape_row < sj_row);
  CHECK(table.find("Std. Dev.") != std::string::npos);
  CHECK(table.find("-1.000") != std::string::npos);  // the SJ minimum
}

TEST_CASE("quality: a structured grid is perfect everywhere") {
  auto spec = grid_spec(Box{Vec3(0, 0, 0), Vec3(3, 3, 3)}, 3, 3, 3);
  REQUIRE(spec.ok());
  const QualityReport r = quality_report(make_grid_mesh(spec.value()));
  CHECK(r.hexes == 27);
  CHECK(r[Metric::kScaledJacobian].min == Approx(1).margin(1e-12));
  CHECK(r[Metric::kScaledJacobian].std_dev == Approx(0).margin(1e-12));
  CHECK(r[Metric::kVolume].average == Approx(1).margin(1e-12));
  for (const MetricInfo& info : metric_table()) CHECK(r[info.metric].outside_acceptable == 0);
}
