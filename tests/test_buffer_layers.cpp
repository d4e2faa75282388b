// The buffer layers on one cell with faces on two planes: the sheets of core/buffer_layers.h.
#include <algorithm>
#include <catch2/catch.hpp>

#include "core/buffer_layers.h"
#include "core/grid.h"
#include "core/mesh_check.h"
#include "core/mesh_volume.h"
#include "core/quality_metrics.h"
#include "surface_builders.h"

using namespace hexcut;
using Approx = Catch::Detail::Approx;

namespace {

// How many hexes use the node.
int hexes_with(const HexMesh& mesh, int32_t node) {
  const auto& v = mesh.hex_verts;
  return static_cast<int>(std::count(v.begin(), v.end(), node));
}

double min_scaled_jacobian(const HexMesh& mesh) {
  double worst = INFINITY;
  for (int32_t h = 0; h < mesh.num_hexes(); ++h)
    worst = std::min(worst, hex_scaled_jacobian(mesh.corners(h)));
  return worst;
}

// The unit cube [0, 1]^3 as one hex, its bottom face on the plane z = 0 (patch 0) and its
// face x = 1 on the plane x = 1 (patch 1); the two nodes of the edge where they meet are on
// both. The box leaves every node off its faces.
struct CubeCut {
  HexMesh mesh;
  std::vector<NodeConstraint> constraints;
  std::vector<TriSurface> planes;
  std::vector<SurfaceQuery> surfaces;
  std::vector<RegionBoundary> regions;

  CubeCut() {
    const Vec3 corners[8] = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0},
                             {0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}};
    for (const Vec3& p : corners) mesh.add_node(p);
    mesh.hex_verts = {0, 1, 2, 3, 4, 5, 6, 7};
    mesh.hex_region = {0};
    constraints.resize(8);
    planes.push_back(test::z_sheet(0, 4, 2));
    planes.push_back(test::z_sheet(0, 4, 2));
    for (Vec3& p : planes[1].vertices) p = Vec3(1, p.y(), p.x());  // x = 1
    for (const TriSurface& plane : planes) surfaces.emplace_back(plane);
    RegionBoundary region{0, {}};
    for (const auto& [face, patch] : {std::pair{0, 0}, std::pair{3, 1}}) {
      BoundaryQuad quad;
      for (int v = 0; v < 4; ++v) {
        quad.nodes[v] = kHexFaces[face][v];
        constraints[quad.nodes[v]].add_surface(patch);
      }
      quad.patch = patch;
      region.quads.push_back(quad);
    }
    regions.push_back(region);
  }

  int64_t insert(std::vector<int32_t> sheet_of_patch) {
    // One region: no copies to share.
    const BufferOptions options{0.3, Box{Vec3::Constant(-1), Vec3::Constant(2)},
                                std::move(sheet_of_patch), std::vector<uint8_t>(2, 0)};
    return insert_buffer_layers(mesh, constraints, regions, surfaces, options);
  }
};

}  // namespace

TEST_CASE("buffer layers: a sheet per plane turns the edge where they meet in one hex") {
  CubeCut cube;
  // The bottom's sheet: a hex under it and its copies 0.3 up; its side face on the edge
  // (x = 1, z = 0) lies on x = 1, so x = 1's sheet pillows that face with the cube's own.
  CHECK(cube.insert({0, 1}) == 3);
  REQUIRE(cube.mesh.num_hexes() == 4);
  CHECK(cube.mesh.num_nodes() == 8 + 4 + 6);
  CHECK(check_mesh(cube.mesh).valid());
  // Four boxes: [0, 0.7] x [0, 1] x [0.3, 1] (the cell), its buffer below, the buffer beside
  // it and the corner hex [0.7, 1] x [0, 1] x [0, 0.3].
  CHECK(min_scaled_jacobian(cube.mesh) == Approx(1));
  CHECK(mesh_volume(cube.mesh) == Approx(1));
  // The edge's nodes stay on both planes, in the corner hex alone.
  for (int32_t node : {1, 2}) {
    CHECK(hexes_with(cube.mesh, node) == 1);
    CHECK(cube.constraints[node].num_surfaces == 2);
  }
  // The copies along the edge: on the other plane, as each sheet ends on it.
  int on_bottom = 0, on_side = 0;
  for (int32_t n = 8; n < cube.mesh.num_nodes(); ++n) {
    const NodeConstraint& c = cube.constraints[n];
    REQUIRE(c.num_surfaces <= 1);
    if (c.num_surfaces == 0) continue;
    const Vec3 p = cube.mesh.node(n);
    if (c.surfaces[0] == 0) {
      ++on_bottom;
      CHECK(p.z() == Approx(0).margin(1e-12));
    } else {
      ++on_side;
      CHECK(p.x() == Approx(1));
    }
  }
  CHECK(on_bottom == 2);
  CHECK(on_side == 2);
}

TEST_CASE("buffer layers: one sheet for both planes splits the edge's right angle") {
  CubeCut cube;
  CHECK(cube.insert({0, 0}) == 2);
  CHECK(cube.mesh.num_nodes() == 8 + 6);
  CHECK(check_mesh(cube.mesh).valid());
  // The edge's copies move 0.3 along the diagonal: the buffer hexes there take 45 degrees each.
  CHECK(min_scaled_jacobian(cube.mesh) < 0.8);
  CHECK(mesh_volume(cube.mesh) == Approx(1));
  for (int32_t n = 8; n < cube.mesh.num_nodes(); ++n) CHECK_FALSE(cube.constraints[n].on_surface());
  for (int32_t node : {1, 2}) CHECK(hexes_with(cube.mesh, node) == 2);
}

TEST_CASE("buffer layers: regions on one side of a sheet share its copies across another") {
  // Two cells either side of the plane x = 1 (patch 1) on the plane z = 0 (patch 0), the
  // regions' codes with bit 1 for above z = 0 and bit 2 for beyond x = 1, a sheet per plane.
  // Both regions lie above z = 0: their bottom sheets end on x = 1 in the same copies of the
  // nodes of the edge where the planes meet, so the layer runs on across x = 1 and the
  // regions share their faces there (copies of their own left a crack along the edge).
  std::vector<TriSurface> planes{test::z_sheet(0, 4, 2), test::z_sheet(0, 4, 2)};
  for (Vec3& p : planes[1].vertices) p = Vec3(1, p.y(), p.x());  // x = 1
  const std::vector<SurfaceQuery> surfaces(planes.begin(), planes.end());
  auto spec = grid_spec(Box{Vec3(0, 0, 0), Vec3(2, 1, 1)}, 2, 1, 1);
  REQUIRE(spec.ok());
  HexMesh mesh = make_grid_mesh(spec.value());
  const int32_t grid_nodes = mesh.num_nodes();
  std::vector<NodeConstraint> constraints(grid_nodes);
  mesh.hex_region = {1, 3};
  std::vector<RegionBoundary> regions;
  for (int32_t h = 0; h < 2; ++h) {
    RegionBoundary region{mesh.hex_region[h], {}};
    for (int face = 0; face < 6; ++face) {
      BoundaryQuad quad;
      Vec3 centre = Vec3::Zero();
      for (int v = 0; v < 4; ++v) {
        quad.nodes[v] = mesh.hex(h)[kHexFaces[face][v]];
        centre += mesh.node(quad.nodes[v]) / 4;
      }
      quad.patch = centre.z() == 0 ? 0 : centre.x() == 1 ? 1 : -1;
      if (quad.patch < 0) continue;
      for (int32_t n : quad.nodes) constraints[n].add_surface(quad.patch);
      region.quads.push_back(quad);
    }
    regions.push_back(region);
  }
  const Box box{Vec3::Constant(-1), Vec3::Constant(3)};

  // Told that the regions lie on different sides of both planes, each pillows with copies of
  // its own: the check finds the crack.
  HexMesh apart = mesh;
  std::vector<NodeConstraint> apart_constraints = constraints;
  insert_buffer_layers(apart, apart_constraints, regions, surfaces, {0.3, box, {1, 2}, {0, 3, 3}});
  CHECK(check_mesh(apart).find("regions_not_conformal"));

  // Each region: its bottom's hex, then its face on x = 1 and the bottom hex's side face there.
  CHECK(insert_buffer_layers(mesh, constraints, regions, surfaces, {0.3, box, {1, 2}, {0, 1, 2}}) ==
        6);
  const CheckReport r = check_mesh(mesh);
  INFO(format_check_report(r));
  CHECK(r.valid());
  CHECK(mesh_volume(mesh) == Approx(2));
  // Copies: the first region's 4 bottom and 6 side ones; the second's 2 bottom ones beyond
  // the edge (the two on it are the first region's) and its 6 side ones.
  CHECK(mesh.num_nodes() == grid_nodes + 4 + 6 + 2 + 6);
  CHECK(apart.num_nodes() == mesh.num_nodes() + 2);
  for (int32_t n = 0; n < grid_nodes; ++n) {
    if (constraints[n].num_surfaces < 2) continue;
    // On the edge: in the two corner hexes, one on each side of x = 1.
    CHECK(hexes_with(mesh, n) == 2);
  }
  CHECK(min_scaled_jacobian(mesh) == Approx(1));
}
