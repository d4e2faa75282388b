// A node on one cutter of a union that lies inside another goes onto the union's boundary:
// onto the other cutter, or onto the curve where the two meet.
#include <catch2/catch.hpp>
#include <cmath>

#include "core/union_boundary.h"
#include "tests/surface_builders.h"

using namespace hexcut;
using namespace hexcut::test;

namespace {

const Box kFar{Vec3::Constant(-10), Vec3::Constant(10)};

// Cutters 0 and 1 as one union, each a single patch (no creases).
struct Union {
  std::vector<TriSurface> cutters;
  std::vector<SurfaceQuery> queries;
  ProjectionSurfaces projection;
  std::vector<SideField> sides{{{0, 1}}};
  UnionBoundary boundary;
  explicit Union(std::vector<TriSurface> c)
      : cutters(std::move(c)),
        queries{SurfaceQuery(cutters[0]), SurfaceQuery(cutters[1])},
        projection(cutters, 180),
        boundary(sides, queries, projection, 1e-9) {}
};

NodeConstraint on_surface(int32_t patch) {
  NodeConstraint c;
  c.add_surface(patch);
  return c;
}

}  // namespace

TEST_CASE("union boundary: a node inside the other cutter moves onto it or onto the curve") {
  SECTION("onto the other cutter where that point is on the boundary") {
    // A face x = 1 of the cube [-1, 1]^3, crossed by the bar [0.5, 2] x [-0.5, 0.5]^2.
    Union u({axis_box(Vec3::Constant(-1), Vec3::Constant(1)),
             axis_box(Vec3(0.5, -0.5, -0.5), Vec3(2, 0.5, 0.5))});
    NodeConstraint c = on_surface(0);
    Vec3 p(1, 0.3, 0);  // on the cube, inside the bar
    CHECK(u.boundary.cutter_containing(p, c) == 1);
    REQUIRE(u.boundary.move_onto_boundary(c, p, kFar));
    CHECK(c.num_surfaces == 1);
    CHECK(c.surfaces[0] == 1);
    CHECK((p - Vec3(1, 0.5, 0)).norm() < 1e-12);  // the bar's side y = 0.5, in the cube's face
    // Outside the bar, or already on both, the node stays.
    NodeConstraint outside = on_surface(0);
    Vec3 q(1, 0.7, 0);
    CHECK_FALSE(u.boundary.move_onto_boundary(outside, q, kFar));
    CHECK(q == Vec3(1, 0.7, 0));
    NodeConstraint both = on_surface(0);
    both.add_surface(1);
    CHECK_FALSE(u.boundary.move_onto_boundary(both, p, kFar));
  }
  SECTION("onto the curve where the other cutter's point is inside the first") {
    // Unit sphere and a sphere of radius 0.6 at (1.2, 0, 0): they meet in the circle
    // x = 13/15, radius sqrt(1 - (13/15)^2), in planes through the x axis.
    Union u({icosphere(Vec3::Zero(), 1, 5), icosphere(Vec3(1.2, 0, 0), 0.6, 5)});
    NodeConstraint c = on_surface(0);
    const double a = 10 * M_PI / 180;
    Vec3 p = u.queries[0].closest(Vec3(std::cos(a), std::sin(a), 0)).point;
    REQUIRE(u.boundary.move_onto_boundary(c, p, kFar));
    CHECK(c.num_surfaces == 2);
    INFO(p.transpose());
    const double x = 13.0 / 15, r = std::sqrt(1 - x * x);
    CHECK((p - Vec3(x, r, 0)).norm() < 0.005);
  }
}
