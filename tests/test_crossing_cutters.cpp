// Cutters that cross each other: four regions meet along the curve where they cross.
#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <initializer_list>
#include <utility>
#include <vector>

#include "core/cut.h"
#include "core/cutter_io.h"
#include "core/mesh_check.h"
#include "core/mesh_topology.h"
#include "core/mesh_volume.h"
#include "core/node_constraint.h"
#include "segment_distance.h"
#include "surface_builders.h"

using namespace hexcut;
using Approx = Catch::Detail::Approx;

namespace {

// The plane {p : normal . p = offset}.
struct Plane {
  Vec3 normal;
  double offset;
  double distance(const Vec3& p) const { return std::abs(normal.dot(p) - offset) / normal.norm(); }
};

// Every part of each of the shared models `files`, in order.
std::vector<TriSurface> shared_models(std::initializer_list<const char*> files) {
  std::vector<TriSurface> surfaces;
  for (const char* file : files) {
    auto set = load_cutters(std::string(HEXCUT_MODELS_DIR) + "/" + file);
    REQUIRE(set.ok());
    surfaces.insert(surfaces.end(), set->surfaces.begin(), set->surfaces.end());
  }
  return surfaces;
}

// A cut of the paper's block at `cells`, all four regions kept.
CutOptions block_keeping_all(int64_t cells) {
  CutOptions options;
  options.box = Box{Vec3::Constant(-0.5), Vec3::Constant(0.5)};
  options.cells = cells;
  options.keep = Keep::kAll;
  return options;
}

// The mesh edges with both ends where `on_both` holds (on both surfaces of a crossing).
template <class OnBoth>
std::vector<std::pair<Vec3, Vec3>> edges_on_both(const CutResult& r, OnBoth&& on_both) {
  std::vector<std::pair<Vec3, Vec3>> edges;
  for (int32_t h = 0; h < r.mesh.num_hexes(); ++h)
    for (const auto& e : kHexEdges) {
      const Vec3 p = r.mesh.node(r.mesh.hex(h)[e[0]]), q = r.mesh.node(r.mesh.hex(h)[e[1]]);
      if (on_both(p) && on_both(q)) edges.emplace_back(p, q);
    }
  return edges;
}

}  // namespace

TEST_CASE("crossing cutters: two tilted planes, all four regions kept") {
  // Sheet a: z = 0.05 + 0.2 x + 0.1 y (normal up, behind it below); sheet b: x = -0.03 +
  // 0.25 z - 0.15 y (normal +x, behind it x less). Both stay inside the block [-0.5, 0.5]^3,
  // so the part below a has the volume 0.5 + 0.05 (its mean height) and the part behind b
  // 0.5 - 0.03. Above a and in front of b, the block's clipped polytope has the volume
  // 0.181586 (VTK's vtkClipClosedSurface and vtkMassProperties); the other three follow.
  TriSurface a = test::z_sheet(0.05, 0.8, 8), b = test::z_sheet(0, 0.8, 8);
  for (Vec3& p : a.vertices) p.z() += 0.2 * p.x() + 0.1 * p.y();
  for (Vec3& p : b.vertices) p = Vec3(-0.03 + 0.25 * p.y() - 0.15 * p.x(), p.x(), p.y());
  a.name = "a";
  b.name = "b";
  const double neither = 0.181586, behind_b_only = 0.45 - neither;
  const double behind_both = 0.47 - behind_b_only, behind_a_only = 0.55 - behind_both;
  CutOptions options = block_keeping_all(24);
  Result<CutResult> result = cut({a, b}, options);
  REQUIRE(result.ok());
  const CutResult& r = result.value();
  // Where the two staircases of cell faces touched, a face lay on both planes and folded flat
  // onto their crossing line: INVALID after three meshings (0.30 at 12 to 20 cells) until the
  // labels kept regions that differ on both sides from sharing a face. With one buffer sheet
  // per region, the line ran across the diagonals of buffer quads where it crosses the grid
  // (0.376); with a sheet per plane each region turns its corner in one hex (0.666).
  CHECK(r.check.valid());
  CHECK(r.stats.meshings == 1);
  CHECK(r.quality[Metric::kScaledJacobian].min >= 0.65);
  // Mesh edges run along the whole crossing line: y = t, x = (-0.0175 - 0.125 t) / 0.95,
  // z = 0.05 + 0.2 x + 0.1 t, inside the block for every t in [-0.5, 0.5].
  const Plane plane_a{Vec3(-0.2, -0.1, 1), 0.05}, plane_b{Vec3(1, 0.15, -0.25), -0.03};
  // The mesh edges with both ends on both planes (within a millionth of a cell).
  const auto line = edges_on_both(r, [&](const Vec3& p) {
    return plane_a.distance(p) < 1e-6 * r.stats.cell_size &&
           plane_b.distance(p) < 1e-6 * r.stats.cell_size;
  });
  REQUIRE_FALSE(line.empty());
  double farthest = 0;
  for (double t = -0.5; t <= 0.5; t += 0.002) {
    const double x = (-0.0175 - 0.125 * t) / 0.95;
    const Vec3 p(x, t, 0.05 + 0.2 * x + 0.1 * t);
    REQUIRE(plane_a.distance(p) < 1e-12);
    REQUIRE(plane_b.distance(p) < 1e-12);
    farthest = std::max(farthest, test::distance_to_segments(p, line));
  }
  CHECK(farthest <= 0.1 * r.stats.cell_size);
  const auto volumes = region_volumes(r.mesh);
  REQUIRE(volumes.size() == 4);
  CHECK(volumes.at(0) == Approx(neither).epsilon(5e-3));
  CHECK(volumes.at(1) == Approx(behind_a_only).epsilon(5e-3));
  CHECK(volumes.at(2) == Approx(behind_b_only).epsilon(5e-3));
  CHECK(volumes.at(3) == Approx(behind_both).epsilon(5e-3));
  // One sheet per region, the way a part left poor is meshed again: valid, but two buffer
  // hexes share each wedge, folded along the line where it crosses the grid.
  options.sheet_per_crossing_cutter = false;
  Result<CutResult> one_sheet = cut({a, b}, options);
  REQUIRE(one_sheet.ok());
  CHECK(one_sheet->check.valid());
  CHECK(one_sheet->quality[Metric::kScaledJacobian].min < 0.45);
}

TEST_CASE("crossing cutters: a sheet through a solid at a shallow angle is labelled manifold") {
  // The wavy sheet through the tilted torus, both sides kept: where the sheet meets the tube
  // at a shallow angle the wedge between them is thinner than a cell, and flipping each cell
  // once left grid vertices non-manifold (6 at 20 cells, 128 at 24, 314 at 40), so a region's
  // boundary was not manifold there whatever the smoothing did. Unsmoothed, the mesh has
  // the hexes that snapping inverts, but no face in three hexes and no non-manifold edge.
  const std::vector<TriSurface> cutters = shared_models({"wavy_sheet.glb", "torus.glb"});
  for (const int64_t cells : {20, 24, 40}) {
    CAPTURE(cells);
    CutOptions options = block_keeping_all(cells);
    options.smooth_iterations = 0;
    Result<CutResult> result = cut(cutters, options);
    REQUIRE(result.ok());
    const CutResult& r = result.value();
    CHECK(r.stats.nonmanifold_vertices == 0);
    CHECK(r.check.regions == 4);
    for (const char* kind : {"face_in_more_than_two_hexes", "nonmanifold_boundary_edge",
                             "nonmanifold_boundary_vertex", "open_boundary_edge"})
      CHECK_FALSE(r.check.find(kind));
  }
}

TEST_CASE("crossing cutters: mesh edges follow the curve where the wavy sheet crosses the sphere") {
  // The sheet z = 0.1 sin(2 pi x) cos(2 pi y) through the sphere of radius 0.35 at the origin:
  // odd in x, it halves the block and the sphere. With one buffer sheet per region the curve
  // ran across buffer quads' diagonals and left gaps in the chain of edges on both surfaces
  // (3.9 cells from the curve at 20 cells, 6.3 at 40; min scaled Jacobian 0.15 / 0.14); with a
  // sheet per cutter 0.025 / 0.024 cells and 0.68 / 0.67.
  Result<CutResult> result =
      cut(shared_models({"wavy_sheet.glb", "sphere.glb"}), block_keeping_all(20));
  REQUIRE(result.ok());
  const CutResult& r = result.value();
  CHECK(r.check.valid());
  CHECK(r.stats.meshings == 1);
  CHECK(r.quality[Metric::kScaledJacobian].min >= 0.6);
  // Codes: bit 0 inside the sphere (mesh volume 0.1792063), bit 1 below the sheet.
  const auto volumes = region_volumes(r.mesh);
  REQUIRE(volumes.size() == 4);
  for (int32_t code : {0, 2}) CHECK(volumes.at(code) == Approx((1 - 0.1792063) / 2).epsilon(5e-3));
  for (int32_t code : {1, 3}) CHECK(volumes.at(code) == Approx(0.1792063 / 2).epsilon(1.5e-2));
  // The chain: mesh edges with both ends on both (faceted) surfaces, within 0.02 cells.
  auto wave = [](double x, double y) {
    return 0.1 * std::sin(2 * M_PI * x) * std::cos(2 * M_PI * y);
  };
  const double h = r.stats.cell_size;
  auto on_both = [&](const Vec3& p) {
    return std::abs(p.norm() - 0.35) < 0.02 * h && std::abs(p.z() - wave(p.x(), p.y())) < 0.02 * h;
  };
  const auto chain = edges_on_both(r, on_both);
  REQUIRE_FALSE(chain.empty());
  // The curve, a point per half degree of azimuth: on the sphere's meridian, where it meets
  // the sheet (bisection of the height above the sheet, positive at the top).
  double farthest = 0;
  for (int step = 0; step < 720; ++step) {
    const double phi = step * M_PI / 360;
    auto point = [&](double theta) -> Vec3 {
      return 0.35 * Vec3(std::sin(theta) * std::cos(phi), std::sin(theta) * std::sin(phi),
                         std::cos(theta));
    };
    double above = 0.05, below = M_PI - 0.05;
    for (int i = 0; i < 60; ++i) {
      const double mid = (above + below) / 2;
      const Vec3 p = point(mid);
      (p.z() > wave(p.x(), p.y()) ? above : below) = mid;
    }
    farthest = std::max(farthest, test::distance_to_segments(point(above), chain));
  }
  CHECK(farthest <= 0.1 * h);
}

TEST_CASE("crossing cutters: the regions share their faces where a sheet crosses a union") {
  // The wavy sheet through the two cylinders at 16 cells, both sides kept: each region was
  // pillowed with copies of its own, so the four regions met at the curves where the sheet
  // crosses the cylinders without sharing their faces (each region valid on its own; the
  // hexes there nearly flat, 0.006, and meshed again with one sheet per region, 0.33).
  // Regions on one side of the sheet now share its copies on the cylinders, and those on one
  // side of the cylinders theirs on the sheet: the mesh's boundary is the block's.
  const CutOptions options = block_keeping_all(16);
  Result<CutResult> result = cut(shared_models({"wavy_sheet.glb", "two_cylinders.glb"}), options);
  REQUIRE(result.ok());
  const CutResult& r = result.value();
  INFO(format_check_report(r.check));
  CHECK(r.check.valid());
  CHECK(r.stats.meshings == 1);
  CHECK(r.quality[Metric::kScaledJacobian].min >= 0.5);
  const BoundaryQuads boundary = boundary_quads(r.mesh);
  int64_t off_block = 0;
  for (int32_t q = 0; q < boundary.size(); ++q) {
    uint8_t common_faces = 0xff;  // of the block, under all four nodes
    for (int v = 0; v < 4; ++v)
      common_faces &= box_planes_of(r.mesh.node(boundary.nodes[4 * q + v]), *options.box);
    off_block += common_faces == 0;
  }
  CHECK(off_block == 0);
}

TEST_CASE("crossing cutters: a part left invalid with a sheet per cutter is meshed with one",
          "[slow]") {
  // The wavy sheet through the tilted torus at 20 cells, both sides kept: where the sheet
  // grazes the tube its wedge is thinner than a cell, and a sheet per cutter leaves inverted
  // hexes there; one sheet per region gives a valid mesh (0.207).
  Result<CutResult> result =
      cut(shared_models({"wavy_sheet.glb", "torus.glb"}), block_keeping_all(20));
  REQUIRE(result.ok());
  const CutResult& r = result.value();
  CHECK(r.check.valid());
  CHECK(r.quality[Metric::kScaledJacobian].min >= 0.2);
  CHECK(r.stats.meshings == 2);  // a sheet per cutter, then one sheet per region
  const auto again = std::find_if(r.warnings.begin(), r.warnings.end(), [](const std::string& w) {
    return w.find("meshed again with one sheet per region") != std::string::npos;
  });
  REQUIRE(again != r.warnings.end());
  CHECK(again->find(", kept") != std::string::npos);
}
