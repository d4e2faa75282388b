// Node constraints keep nodes in the box: on the face, edge segment or corner they started on.
#include <catch2/catch.hpp>

#include "core/node_constraint.h"
#include "core/surface_query.h"

using namespace hexcut;

namespace {

const Box kUnit{Vec3::Zero(), Vec3::Ones()};
constexpr uint8_t kXLo = 1, kYLo = 4, kZLo = 16, kXHi = 2;

// The plane y = height, far wider than the box.
TriSurface y_plane(double height) {
  TriSurface s;
  s.name = "plane";
  s.vertices = {{-5, height, -5}, {5, height, -5}, {5, height, 5}, {-5, height, 5}};
  s.triangles = {{0, 2, 1}, {0, 3, 2}};
  return s;
}

bool near(const Vec3& a, const Vec3& b) { return (a - b).norm() < 1e-12; }

NodeConstraint on(uint8_t planes, int surface) {
  NodeConstraint c;
  c.planes = planes;
  c.add_surface(surface);
  return c;
}

}  // namespace

TEST_CASE("place_in_box: onto the constraint's faces, and into the box") {
  CHECK(place_in_box({0.3, 0.4, 0.7}, kZLo, kUnit) == Vec3(0.3, 0.4, 0));
  CHECK(place_in_box({1.3, -0.4, 0.7}, kZLo, kUnit) == Vec3(1, 0, 0));
  CHECK(place_in_box({0.5, 0.5, 0.5}, kXLo | kYLo, kUnit) == Vec3(0, 0, 0.5));
  CHECK(box_planes_of({0, 0.5, 1}, kUnit) == (kXLo | 32));
}

TEST_CASE("project_to_constraint: a surface that meets a box edge line or face plane outside") {
  const TriSurface below = y_plane(-0.25), inside = y_plane(0.25);
  const std::vector<SurfaceQuery> surfaces{SurfaceQuery(below), SurfaceQuery(inside)};
  // The edge x = z = 0 meets y = 0.25 at (0, 0.25, 0); y = -0.25 beyond its end (0, 0, 0).
  CHECK(near(project_to_constraint({0, 0.5, 0}, on(kXLo | kZLo, 1), surfaces, kUnit),
             Vec3(0, 0.25, 0)));
  CHECK(
      near(project_to_constraint({0, 0.5, 0}, on(kXLo | kZLo, 0), surfaces, kUnit), Vec3(0, 0, 0)));
  // On the face z = 0 the node goes to the face's side nearest the plane, not beyond it.
  CHECK(near(project_to_constraint({0.6, 0.5, 0}, on(kZLo, 0), surfaces, kUnit), Vec3(0.6, 0, 0)));
  // A free node whose closest surface point is outside stops on the box.
  CHECK(near(project_to_constraint({0.6, 0.1, 0.3}, on(0, 0), surfaces, kUnit), Vec3(0.6, 0, 0.3)));
}

TEST_CASE("step_within_box: along the node's faces, halfway to any face it would reach") {
  // On z = 0, stepping down and to the right past x = 1: no z, and x halfway to the side.
  CHECK(step_within_box({0.9, 0.5, 0}, {0.3, 0.1, -0.1}, kZLo, kUnit)
            .isApprox(Vec3(0.95, 0.5 + 0.1 / 6, 0)));
  // A short step is taken whole.
  CHECK(step_within_box({0.5, 0.5, 0}, {0.1, 0.1, 0}, kZLo, kUnit).isApprox(Vec3(0.6, 0.6, 0)));
  // A node on x = 1 without that plane in its constraint slides along the face.
  CHECK(step_within_box({1, 0.5, 0.5}, {0.2, 0.1, 0}, 0, kUnit).isApprox(Vec3(1, 0.6, 0.5)));
  CHECK(step_within_box({1, 0.5, 0.5}, {-0.2, 0, 0}, kXHi, kUnit) == Vec3(1, 0.5, 0.5));
}
