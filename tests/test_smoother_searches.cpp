// The smoother's pattern searches halve their steps down to a fraction of a local length: where
// that length is zero (two nodes at one point, as a buffer copy with no inward direction is
// left), they must end at once instead of halving forever.
#include <catch2/catch.hpp>

#include "core/grid.h"
#include "core/smoother.h"
#include "surface_builders.h"

using namespace hexcut;

TEST_CASE("smoother: the edge search ends at an edge of length zero") {
  // Two cells side by side over the sheet z = 0, their bottom nodes on it.
  const Box box{Vec3::Zero(), Vec3(2, 1, 1)};
  HexMesh mesh = make_grid_mesh(grid_spec_from_cells(box, 2).value());
  REQUIRE(mesh.num_hexes() == 2);
  const ProjectionSurfaces projection({test::z_sheet(0, 3, 2)}, 180);
  std::vector<NodeConstraint> constraints(mesh.num_nodes());
  int32_t a = -1, b = -1;
  for (int32_t n = 0; n < mesh.num_nodes(); ++n) {
    const Vec3 p = mesh.node(n);
    if (p.z() == 0) constraints[n].add_surface(0);
    if (p == Vec3(1, 0, 1)) a = n;
    if (p == Vec3(1, 1, 1)) b = n;
  }
  REQUIRE(a >= 0);
  REQUIRE(b >= 0);
  mesh.set_node(b, mesh.node(a));  // both hexes lose an edge: degenerate
  smoothing::Smoother smoother(mesh, constraints, projection, box, 1);
  REQUIRE(smoother.worst_quality() < 0);
  CHECK_FALSE(smoother.optimise_edge(a, b));
  CHECK(mesh.node(b) == mesh.node(a));
}
