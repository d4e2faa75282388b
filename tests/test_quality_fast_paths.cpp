// The shortcuts taken for speed give exactly the values of the plain definitions: the shape
// with few cube roots, hex_validity without the other metrics, the per-hex fields in one pass.
#include <catch2/catch.hpp>
#include <cmath>
#include <cstring>
#include <limits>
#include <random>

#include "core/grid.h"
#include "core/portable_math.h"
#include "core/quality.h"
#include "core/quality_fields.h"

using namespace hexcut;

namespace {

HexCorners cube(double scale) {
  HexCorners c;
  for (int k = 0; k < 8; ++k)
    c[k] = scale * Vec3((k == 1 || k == 2 || k == 5 || k == 6) ? 1 : 0,
                        (k == 2 || k == 3 || k == 6 || k == 7) ? 1 : 0, k >= 4 ? 1 : 0);
  return c;
}

// Cubes of many scales with every corner moved by up to `jitter` (relative): tiny jitters give
// corners whose shapes tie to the last bits, large ones give inverted and flat hexes.
std::vector<HexCorners> jittered_hexes(int count, double jitter, uint32_t seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1, 1);
  std::uniform_int_distribution<int> exponent(-300, 300);
  std::vector<HexCorners> out;
  for (int i = 0; i < count; ++i) {
    const double scale = std::ldexp(1.0, i % 4 == 0 ? exponent(rng) : 0);
    HexCorners c = cube(scale);
    for (Vec3& p : c) p += scale * jitter * Vec3(u(rng), u(rng), u(rng));
    out.push_back(c);
  }
  return out;
}

// Verdict's shape, straight from its definition (DESIGN.md §4).
double plain_shape(const HexCorners& p) {
  double shape = std::numeric_limits<double>::infinity();
  for (int k = 0; k < 8; ++k) {
    const int* nb = kHexCornerNeighbors[k];
    const Vec3 a = p[nb[0]] - p[k], b = p[nb[1]] - p[k], c = p[nb[2]] - p[k];
    const double alpha = a.dot(b.cross(c));
    if (!(alpha > 0)) return 0;
    const double f = a.squaredNorm() + b.squaredNorm() + c.squaredNorm();
    shape = std::min(shape, 3 * portable_cbrt(alpha * alpha) / f);
  }
  return std::min(shape, 1.0);
}

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

}  // namespace

TEST_CASE("quality fast paths: the shape equals its definition bit for bit") {
  int64_t checked = 0, mismatches = 0;
  for (double jitter : {0.0, 1e-15, 1e-12, 1e-9, 1e-3, 0.3}) {
    for (const HexCorners& c : jittered_hexes(4000, jitter, 11)) {
      const HexQuality q = hex_quality(c);
      if (q.degenerate) continue;
      ++checked;
      if (!same_bits(q.shape, plain_shape(c))) ++mismatches;
    }
  }
  CHECK(checked > 20000);
  CHECK(mismatches == 0);
}

TEST_CASE("quality fast paths: hex_validity decides as hex_quality does") {
  std::vector<HexCorners> hexes = jittered_hexes(20000, 0.45, 5);
  HexCorners inverted = cube(1);
  std::swap(inverted[0], inverted[4]);
  HexCorners collapsed = cube(1);
  collapsed[1] = collapsed[0];
  HexCorners non_finite = cube(1);
  non_finite[6].x() = std::numeric_limits<double>::quiet_NaN();
  hexes.insert(hexes.end(), {inverted, collapsed, non_finite});
  int64_t degenerate = 0, invalid = 0, mismatches = 0;
  for (const HexCorners& c : hexes) {
    const HexQuality q = hex_quality(c);
    const HexValidity v = hex_validity(c);
    if (v.degenerate != q.degenerate || v.inverted != q.inverted()) ++mismatches;
    degenerate += q.degenerate;
    invalid += q.degenerate || q.inverted();
  }
  CHECK(mismatches == 0);
  CHECK(degenerate >= 2);       // the collapsed and the non-finite hex at least
  CHECK(invalid > degenerate);  // jitter 0.45 inverts some hexes
  CHECK(invalid < 20000);       // and leaves most valid
  CHECK(hex_validity(inverted).inverted);
  CHECK_FALSE(hex_validity(cube(1)).inverted);
  CHECK_FALSE(hex_validity(cube(1)).degenerate);
}

TEST_CASE("quality fast paths: the cell fields are the per-metric arrays") {
  HexMesh mesh = make_grid_mesh(grid_spec(Box{Vec3(0, 0, 0), Vec3(1, 1, 1)}, 4, 3, 2).value());
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-0.15, 0.15);
  for (double& x : mesh.positions) x += u(rng);
  mesh.hex_verts[8 * 5 + 2] = mesh.num_nodes() + 4;  // hex 5: a node out of range, NaN
  const std::vector<CellField> fields = quality_cell_fields(mesh);
  REQUIRE(fields.size() == metric_table().size());
  for (size_t m = 0; m < fields.size(); ++m) {
    const MetricInfo& info = metric_table()[m];
    CAPTURE(info.key);
    CHECK(fields[m].name == info.key);
    CHECK_FALSE(fields[m].integer);
    const std::vector<double> expected = mesh_metric(mesh, info.metric);
    REQUIRE(fields[m].values.size() == expected.size());
    CHECK(std::isnan(fields[m].values[5]));
    for (size_t h = 0; h < expected.size(); ++h)
      if (h != 5) CHECK(same_bits(fields[m].values[h], expected[h]));
  }
}
