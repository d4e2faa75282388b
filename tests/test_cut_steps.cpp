// The steps of the cutting pipeline on tiny cases whose answers can be worked out by hand.
#include <catch2/catch.hpp>
#include <cmath>

#include "core/cell_labels.h"
#include "core/cut.h"
#include "core/fit_mesh.h"
#include "core/grid_field.h"
#include "core/mesh_check.h"
#include "core/mesh_volume.h"
#include "core/quality_metrics.h"
#include "core/surface_query.h"
#include "core/tri_surface_components.h"
#include "tests/surface_builders.h"

using namespace hexcut;
using Approx = Catch::Detail::Approx;

namespace {

GridSpec unit_grid(int n) {
  return grid_spec_from_cells(Box{Vec3(0, 0, 0), Vec3(1, 1, 1)}, n).value();
}

// A field whose cell averages give the wanted labels: value -8 / +8 at the nodes that belong
// to one cell only (the grid's corners of a 2x2xN block), 0 elsewhere.
GridField field_from_corner_values(const GridSpec& grid, const std::vector<double>& node_values) {
  GridField field;
  field.band = 10;
  field.sdf = node_values;
  (void)grid;
  return field;
}

// A field of the given values at the grid's nodes (a linear one: exact cell-centre averages).
template <class Value>
GridField field_at_nodes(const GridSpec& grid, Value value) {
  std::vector<double> values(grid.num_nodes());
  for (int32_t k = 0; k <= grid.nz; ++k)
    for (int32_t j = 0; j <= grid.ny; ++j)
      for (int32_t i = 0; i <= grid.nx; ++i)
        values[grid.node_id(i, j, k)] = value(grid.node_position(i, j, k));
  return field_from_corner_values(grid, values);
}

}  // namespace

TEST_CASE("cut steps: icosphere test surface is closed and outward") {
  const TriSurface s = test::icosphere(Vec3::Zero(), 1.0, 2);
  CHECK(is_closed_and_oriented(s));
  const SurfaceQuery q(s);
  CHECK(q.winding_number(Vec3::Zero()) == Approx(1.0).margin(1e-9));
  CHECK(q.winding_number(Vec3(3, 0, 0)) == Approx(0.0).margin(1e-9));
}

TEST_CASE("cut steps: sharp convex and concave edges of a closed surface in a box") {
  const TriSurface cube = test::axis_box(Vec3::Constant(-1), Vec3::Constant(1));
  const Box around{Vec3::Constant(-2), Vec3::Constant(2)};
  // Its twelve edges turn the normals by 90 degrees; the diagonals of its faces by 0.
  CHECK(has_crease_in(cube, around, 85.0, CreaseBend::kConvex));
  CHECK_FALSE(has_crease_in(cube, around, 95.0, CreaseBend::kConvex));
  CHECK_FALSE(has_crease_in(cube, around, 45.0, CreaseBend::kConcave));
  // The edges' midpoints, such as (0, 1, 1), lie outside a box half its size.
  const Box inner{Vec3::Constant(-0.5), Vec3::Constant(0.5)};
  CHECK_FALSE(has_crease_in(cube, inner, 45.0, CreaseBend::kConvex));
  // Wound inwards (the outside of a cubic cavity), the same edges are concave.
  TriSurface inward = cube;
  reverse_winding(inward.triangles);
  CHECK_FALSE(has_crease_in(inward, around, 45.0, CreaseBend::kConvex));
  CHECK(has_crease_in(inward, around, 85.0, CreaseBend::kConcave));
  // Either bend: the cube's edges whichever way it is wound.
  CHECK(has_crease_in(cube, around, 85.0, CreaseBend::kEither));
  CHECK(has_crease_in(inward, around, 85.0, CreaseBend::kEither));
  CHECK_FALSE(has_crease_in(inward, around, 95.0, CreaseBend::kEither));
  // The icosphere's neighbouring faces turn by more than 10 but less than 45 degrees.
  const TriSurface sphere = test::icosphere(Vec3::Zero(), 1.0, 2);
  CHECK_FALSE(has_crease_in(sphere, around, 45.0, CreaseBend::kConvex));
  CHECK(has_crease_in(sphere, around, 10.0, CreaseBend::kConvex));
  CHECK_FALSE(has_crease_in(sphere, around, 10.0, CreaseBend::kConcave));
}

TEST_CASE("cut steps: the nodes of one hex cut by a plane get their exact signed distances") {
  const GridSpec grid = unit_grid(1);
  const TriSurface plane = test::z_sheet(0.3, 2.0, 4);
  const SurfaceQuery q(plane);
  const GridField f = compute_grid_field(grid, q, 1.05 * grid.spacing().norm());
  for (int k = 0; k <= 1; ++k)
    for (int j = 0; j <= 1; ++j)
      for (int i = 0; i <= 1; ++i)
        CHECK(f.sdf[grid.node_id(i, j, k)] == Approx(k - 0.3).margin(1e-12));
}

TEST_CASE("cut steps: signs far from the surface come from the flood, not from queries") {
  const GridSpec grid = grid_spec_from_cells(Box{Vec3(-1, -1, -1), Vec3(1, 1, 1)}, 20).value();
  const TriSurface sphere = test::icosphere(Vec3::Zero(), 0.5, 3);
  const SurfaceQuery q(sphere);
  const double band = 1.05 * grid.spacing().norm();
  const GridField f = compute_grid_field(grid, q, band);
  int64_t inside = 0;
  for (int32_t k = 0; k <= grid.nz; ++k)
    for (int32_t j = 0; j <= grid.ny; ++j)
      for (int32_t i = 0; i <= grid.nx; ++i) {
        const Vec3 p = grid.node_position(i, j, k);
        const double d = f.sdf[grid.node_id(i, j, k)];
        const double exact = q.closest(p).signed_distance(p);
        if (std::abs(exact) < band)
          CHECK(d == Approx(exact).margin(1e-12));
        else
          CHECK(d == (exact < 0 ? -band : band));
        inside += d < 0;
      }
  CHECK(inside > 0);
}

TEST_CASE("cut steps: a union's cells are inside when inside one of its cutters") {
  // Two half-spaces, x < 0.6 and z < 0.6, meet at a 90 degree edge. The cells of spacing
  // 0.25 whose centres have x and z of 0.625 or more are outside both. The least distance,
  // averaged over the corners of the cell (0.5..0.75)^2, is (-0.1 - 0.1 - 0.1 + 0.15) / 4 < 0:
  // that rule would cut a notch along the edge; each cutter's own average is +0.025.
  const GridSpec grid = grid_spec(Box{Vec3(0, 0, 0), Vec3(1, 0.25, 1)}, 4, 1, 4).value();
  const std::vector<GridField> fields = {
      field_at_nodes(grid, [](const Vec3& p) { return p.x() - 0.6; }),
      field_at_nodes(grid, [](const Vec3& p) { return p.z() - 0.6; })};
  const std::vector<SideField> sides = {{{0, 1}}};
  const CellLabels labels = label_cells(grid, fields, sides, Keep::kOutside);
  CHECK(labels.relabelled == 0);
  for (int k = 0; k < 4; ++k)
    for (int i = 0; i < 4; ++i) {
      INFO("cell " << i << ", " << k);
      CHECK(code_is_kept(labels.code[grid.cell_id(i, 0, k)], Keep::kOutside) == (i >= 2 && k >= 2));
    }
}

TEST_CASE("cut steps: a cell whose centre is inside a convex edge is inside") {
  // A box cutter's edge along y at x = z = 1.7 crosses the cell (1..2, 0..1, 1..2), whose centre
  // is 0.2 inside both faces. Its corners' distances average (-0.7 + 0.3 + 0.3 + 0.18^0.5) / 4
  // = +0.081: by the trilinear value alone it is outside, and the edge would be bevelled.
  const GridSpec grid = grid_spec(Box{Vec3(0, 0, 0), Vec3(3, 1, 3)}, 3, 1, 3).value();
  const std::vector<TriSurface> cutters = {test::axis_box(Vec3(-1, -1, -1), Vec3(1.7, 2, 1.7))};
  std::vector<SurfaceQuery> queries;
  queries.emplace_back(cutters[0]);
  const std::vector<GridField> fields = {
      compute_grid_field(grid, queries[0], 1.05 * grid.spacing().norm())};
  const std::vector<SideField> sides = {{{0}}};
  const int32_t edge_cell = grid.cell_id(1, 0, 1);
  CHECK(cell_centre_value(fields[0], grid.node_id(1, 0, 1), grid.cell_corner_offsets()) ==
        Approx((-0.7 + 0.6 + std::sqrt(0.18)) / 4));
  CHECK(label_cells(grid, fields, sides, Keep::kOutside).code[edge_cell] == 0);
  const CellLabels labels = label_cells(grid, fields, sides, Keep::kOutside, &queries);
  CHECK(labels.relabelled == 0);
  for (int k = 0; k < 3; ++k)
    for (int i = 0; i < 3; ++i) {
      INFO("cell " << i << ", " << k);
      CHECK(labels.code[grid.cell_id(i, 0, k)] == (i <= 1 && k <= 1));
    }
}

TEST_CASE("cut steps: an edge checkerboard is repaired") {
  // 2x2x1 cells; cells (0,0) and (1,1) inside, (1,0) and (0,1) outside: the middle edge is
  // shared by two inside cells that touch only along it.
  const GridSpec grid = grid_spec(Box{Vec3(0, 0, 0), Vec3(2, 2, 1)}, 2, 2, 1).value();
  std::vector<double> values(grid.num_nodes(), 0.0);
  for (int k = 0; k <= 1; ++k) {
    values[grid.node_id(0, 0, k)] = -8;
    values[grid.node_id(2, 2, k)] = -8;
    values[grid.node_id(2, 0, k)] = 8;
    values[grid.node_id(0, 2, k)] = 8;
  }
  const std::vector<GridField> fields = {field_from_corner_values(grid, values)};
  const std::vector<SideField> sides = {{{0}}};
  for (Keep keep : {Keep::kOutside, Keep::kInside, Keep::kAll}) {
    const CellLabels labels = label_cells(grid, fields, sides, keep);
    CHECK(labels.unresolved == 0);
    CHECK(labels.relabelled >= 1);
    const auto& c = labels.code;
    const bool checkerboard = c[grid.cell_id(0, 0, 0)] == c[grid.cell_id(1, 1, 0)] &&
                              c[grid.cell_id(1, 0, 0)] == c[grid.cell_id(0, 1, 0)] &&
                              c[grid.cell_id(0, 0, 0)] != c[grid.cell_id(1, 0, 0)];
    CHECK_FALSE(checkerboard);
  }
}

TEST_CASE("cut steps: a non-manifold vertex is repaired") {
  // 2x2x2 cells; only the opposite cells (0,0,0) and (1,1,1) inside: they share one vertex.
  const GridSpec grid = grid_spec(Box{Vec3(0, 0, 0), Vec3(2, 2, 2)}, 2, 2, 2).value();
  std::vector<double> values(grid.num_nodes(), 0.0);
  for (int o = 0; o < 8; ++o) {
    const int i = 2 * (o & 1), j = 2 * ((o >> 1) & 1), k = 2 * (o >> 2);
    values[grid.node_id(i, j, k)] = (o == 0 || o == 7) ? -8 : 8;
  }
  const std::vector<GridField> fields = {field_from_corner_values(grid, values)};
  const std::vector<SideField> sides = {{{0}}};
  CellLabels before;
  for (Keep keep : {Keep::kOutside, Keep::kInside}) {
    const CellLabels labels = label_cells(grid, fields, sides, keep);
    CHECK(labels.unresolved == 0);
    CHECK(labels.relabelled >= 1);
    // The kept cells are now face-connected around the middle vertex.
    int kept = 0;
    for (uint8_t code : labels.code) kept += code_is_kept(code, keep);
    CHECK(kept > 0);
    CHECK(kept < 8);
  }
}

TEST_CASE("cut steps: cells on opposite sides of two crossing sheets share no face") {
  // Sheet a: z = 2 + 1.5 (x - 2), behind it a < 0; sheet b: x = 2, behind it x < 2. They cross
  // at x = z = 2. By their centres the cells (1, 2) and (2, 2) (x, z) are behind b only and
  // behind a only, and so are (1, 1) and (2, 1): each pair shares a face that would lie on
  // both sheets. Of the moves that undo a pair, the one across the sheet nearest a centre:
  // sheet a is 0.25 (in value) from the centres of (2, 2) and (1, 1), b is 0.5 from all.
  const GridSpec grid = grid_spec(Box{Vec3(0, 0, 0), Vec3(4, 1, 4)}, 4, 1, 4).value();
  const std::vector<GridField> fields = {
      field_at_nodes(grid, [](const Vec3& p) { return p.z() - 2 - 1.5 * (p.x() - 2); }),
      field_at_nodes(grid, [](const Vec3& p) { return p.x() - 2; })};
  const std::vector<SideField> sides = {{{0}}, {{1}}};
  const uint8_t behind_a = 1, behind_b = 2;
  auto code_at = [&](const CellLabels& labels, int i, int k) {
    return labels.code[grid.cell_id(i, 0, k)];
  };
  // With one sheet at a time the labels are the centres' sides, left as they are.
  const CellLabels only_b = label_cells(grid, fields, {{{1}}}, Keep::kAll);
  CHECK(only_b.relabelled == 0);
  const CellLabels labels = label_cells(grid, fields, sides, Keep::kAll);
  CHECK(labels.unresolved == 0);
  CHECK(labels.relabelled == 2);
  CHECK(code_at(labels, 2, 2) == 0);                      // was behind a only
  CHECK(code_at(labels, 1, 1) == (behind_a | behind_b));  // was behind b only
  for (int k = 0; k < 4; ++k)
    for (int i = 0; i < 4; ++i) {
      INFO("cell " << i << ", " << k);
      if (i + 1 < 4) {
        const uint8_t differ = code_at(labels, i, k) ^ code_at(labels, i + 1, k);
        CHECK(differ != (behind_a | behind_b));
      }
      if (k + 1 < 4) {
        const uint8_t differ = code_at(labels, i, k) ^ code_at(labels, i, k + 1);
        CHECK(differ != (behind_a | behind_b));
      }
    }
}

TEST_CASE("cut steps: a buffer layer over a 2x2 patch") {
  // A plane at z = 0.4 splits a 2x2x2 grid of the unit cube; the nodes at z = 0.5 snap down.
  const GridSpec grid = unit_grid(2);
  const std::vector<TriSurface> cutters = {test::z_sheet(0.4, 2.0, 4)};
  std::vector<SurfaceQuery> queries;
  queries.emplace_back(cutters[0]);
  const std::vector<GridField> fields = {
      compute_grid_field(grid, queries[0], 1.05 * grid.spacing().norm())};
  const std::vector<SideField> sides = {{{0}}};
  const CellLabels labels = label_cells(grid, fields, sides, Keep::kAll);
  REQUIRE(labels.relabelled == 0);
  FitOptions options;
  options.keep = Keep::kAll;
  const ProjectionSurfaces projection(cutters, 35.0);
  const UnionBoundary unions(sides, queries, projection, 1e-9);
  const FittedMesh fitted =
      fit_mesh(grid, labels, fields, sides, unions, projection, options, [] {});
  CHECK(fitted.moved_nodes == 9);
  CHECK(fitted.buffer_hexes == 8);  // 4 interface quads, one new hex on each side
  CHECK(fitted.mesh.num_hexes() == 16);
  CHECK(fitted.mesh.num_nodes() == 27 + 18);  // 9 surface nodes get a copy on each side
  const auto volumes = region_volumes(fitted.mesh);
  CHECK(volumes.at(1) == Approx(0.4).epsilon(1e-12));  // behind the sheet (below)
  CHECK(volumes.at(0) == Approx(0.6).epsilon(1e-12));
  CHECK(check_mesh(fitted.mesh).valid());
  // No doublets: every hex has at most one face on the interface z = 0.4.
  for (int32_t h = 0; h < fitted.mesh.num_hexes(); ++h) {
    int on_surface = 0;
    for (const auto& face : kHexFaces) {
      bool all = true;
      for (int v : face)
        all = all && std::abs(fitted.mesh.node(fitted.mesh.hex(h)[v]).z() - 0.4) < 1e-12;
      on_surface += all;
    }
    CHECK(on_surface <= 1);
  }
}

TEST_CASE("cut steps: a pillowed sphere on a 4x4x4 grid") {
  const std::vector<TriSurface> cutters = {test::icosphere(Vec3::Zero(), 0.75, 4)};
  CutOptions options;
  options.box = Box{Vec3(-1, -1, -1), Vec3(1, 1, 1)};
  options.cells = 4;
  options.keep = Keep::kInside;
  const Result<CutResult> result = cut(cutters, options);
  REQUIRE(result.ok());
  CHECK(result->mesh.num_hexes() == 8 + 24);  // 2x2x2 inner cells + a buffer hex per face
  CHECK(result->check.valid());
  // Its 26 surface nodes lie on the sphere; 24 bilinear faces cut off about a quarter of it.
  const double sphere = 4.0 / 3.0 * M_PI * 0.75 * 0.75 * 0.75;
  const double volume = mesh_volume(result->mesh);
  CHECK(volume < sphere);
  CHECK(volume > 0.7 * sphere);
  int on_sphere = 0;
  for (int32_t n = 0; n < result->mesh.num_nodes(); ++n)
    on_sphere += std::abs(result->mesh.node(n).norm() - 0.75) < 2e-3;
  CHECK(on_sphere == 26);
  double min_sj = 1;
  for (int32_t h = 0; h < result->mesh.num_hexes(); ++h)
    min_sj = std::min(min_sj, hex_scaled_jacobian(result->mesh.corners(h)));
  CHECK(min_sj > 0.3);
}
