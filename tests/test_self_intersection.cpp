#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include "core/cutter_io.h"
#include "core/self_intersection.h"
#include "tests/cutter_bytes.h"
#include "tests/surface_builders.h"

using namespace hexcut;
using namespace hexcut::test;

namespace {

TriSurface surface(std::vector<Vec3> vertices, std::vector<std::array<int32_t, 3>> triangles) {
  TriSurface s;
  s.name = "test";
  s.vertices = std::move(vertices);
  s.triangles = std::move(triangles);
  return s;
}

// The icosphere with one vertex pulled through to the far side: its fan pierces the sphere.
TriSurface dented_sphere() {
  TriSurface s = icosphere(Vec3::Zero(), 0.35, 2);
  s.vertices[0] = -1.6 * s.vertices[0];
  return s;
}

}  // namespace

TEST_CASE("self-intersection: clean closed and open surfaces have none") {
  for (const TriSurface& s : {icosphere(Vec3(0.1, 0, 0), 0.35, 3), z_sheet(0.2, 0.7, 12)}) {
    const SelfIntersections found = find_self_intersections(s);
    CHECK(found.pairs == 0);
    CHECK(found.complete);
    CHECK(found.first.empty());
  }
}

TEST_CASE("self-intersection: two overlapping spheres as one surface cross along a circle") {
  const TriSurface a = icosphere(Vec3::Zero(), 0.35, 2);
  const TriSurface s = merged(a, icosphere(Vec3(0.3, 0, 0), 0.35, 2));
  const SelfIntersections found = find_self_intersections(s);
  CHECK(found.complete);
  CHECK(found.pairs > 20);  // a circle of radius ~0.3 through triangles ~0.09 across
  REQUIRE(found.first.size() == kMaxReportedPairs);
  const int32_t first_of_b = static_cast<int32_t>(a.triangles.size());
  for (const auto& pair : found.first) {  // always one triangle of each sphere
    CHECK(pair[0] < first_of_b);
    CHECK(pair[1] >= first_of_b);
  }
  // Apart, the same two spheres do not meet.
  CHECK(find_self_intersections(merged(a, icosphere(Vec3(0.71, 0, 0), 0.35, 2))).pairs == 0);
}

TEST_CASE("self-intersection: a vertex pulled through the far side of a sphere") {
  const SelfIntersections found = find_self_intersections(dented_sphere());
  CHECK(found.complete);
  CHECK(found.pairs >= 5);  // each of the 5 triangles of its fan pierces the far side
}

TEST_CASE("self-intersection: neighbours meet only along what they share") {
  const Vec3 o(0, 0, 0), x(1, 0, 0), y(0, 1, 0);
  SECTION("an edge, flat or bent, is no intersection; folded onto itself it is") {
    CHECK_FALSE(
        triangles_intersect(surface({o, x, y, Vec3(1, 1, 0)}, {{0, 1, 2}, {1, 3, 2}}), 0, 1));
    CHECK_FALSE(
        triangles_intersect(surface({o, x, y, Vec3(1, 1, 1)}, {{0, 1, 2}, {1, 3, 2}}), 0, 1));
    // (1, 0.5, 0) and (0.3, 0.3, 0) lie on the same side of the shared edge x-y: folded.
    CHECK(triangles_intersect(surface({o, x, y, Vec3(0.3, 0.3, 0)}, {{0, 1, 2}, {1, 3, 2}}), 0, 1));
  }
  SECTION("a vertex: crossing beyond it is an intersection") {
    // A fan-like neighbour beside the triangle, then one whose far edge pierces it.
    CHECK_FALSE(triangles_intersect(
        surface({o, x, y, Vec3(-1, 0, 0), Vec3(0, -1, 0.5)}, {{0, 1, 2}, {0, 3, 4}}), 0, 1));
    CHECK(triangles_intersect(
        surface({o, x, y, Vec3(0.3, 0.3, -1), Vec3(0.3, 0.3, 1)}, {{0, 1, 2}, {0, 3, 4}}), 0, 1));
  }
  SECTION("the same triangle twice, either way round") {
    CHECK(triangles_intersect(surface({o, x, y}, {{0, 1, 2}, {0, 2, 1}}), 0, 1));
  }
  SECTION("apart, touching at a point, crossing, coplanar overlapping") {
    const std::vector<std::array<int32_t, 3>> two = {{0, 1, 2}, {3, 4, 5}};
    const auto meet = [&](Vec3 a, Vec3 b, Vec3 c) {
      const bool ab = triangles_intersect(surface({o, x, y, a, b, c}, two), 0, 1);
      CHECK(ab == triangles_intersect(surface({o, x, y, a, b, c}, two), 1, 0));
      return ab;
    };
    CHECK_FALSE(meet(Vec3(0, 0, 0.1), Vec3(1, 0, 0.1), Vec3(0, 1, 0.1)));
    CHECK(meet(Vec3(0.2, 0.2, 0), Vec3(1, 1, 1), Vec3(1, 0, 1)));  // a corner on its face
    CHECK(meet(Vec3(0.2, 0.2, -1), Vec3(0.2, 0.2, 1), Vec3(2, 2, 0)));
    CHECK(meet(Vec3(0.1, 0.1, 0), Vec3(2, 0.1, 0), Vec3(0.1, 2, 0)));
    CHECK_FALSE(meet(Vec3(0.6, 0.6, 0), Vec3(2, 0.6, 0), Vec3(0.6, 2, 0)));
  }
}

TEST_CASE("self-intersection: a pile of overlapping triangles stops at the work budget") {
  // 1200 parallel tilted triangles 1e-4 apart: every box overlaps every other, none meet.
  TriSurface s;
  for (int i = 0; i < 1200; ++i) {
    const double z = 1e-4 * i;
    const int32_t v = static_cast<int32_t>(s.vertices.size());
    s.vertices.insert(s.vertices.end(), {Vec3(0, 0, z), Vec3(1, 0, z + 1), Vec3(0, 1, z)});
    s.triangles.push_back({v, v + 1, v + 2});
  }
  const SelfIntersections found = find_self_intersections(s);
  CHECK(found.pairs == 0);
  CHECK_FALSE(found.complete);
}

TEST_CASE("self-intersection: the loader reports it, in JSON and in text") {
  const TriSurface dented = dented_sphere();
  Triangles triangles;
  for (const auto& t : dented.triangles)
    triangles.push_back(
        {static_cast<uint32_t>(t[0]), static_cast<uint32_t>(t[1]), static_cast<uint32_t>(t[2])});
  const std::string stl = binary_stl(dented.vertices, triangles);
  Result<CutterSet> set =
      load_cutters_from_memory(reinterpret_cast<const uint8_t*>(stl.data()), stl.size(), "d.stl");
  REQUIRE(set.ok());
  REQUIRE(set->reports.size() == 1);
  const SurfaceReport& r = set->reports[0];
  CHECK(r.closed);  // closed and consistently wound, and still no valid solid
  CHECK(r.self_intersecting_pairs == find_self_intersections(set->surfaces[0]).pairs);
  CHECK(r.self_intersecting_pairs >= 5);
  const nlohmann::json part = to_json(set.value())["parts"][0];
  CHECK(part["self_intersecting_pairs"] == r.self_intersecting_pairs);
  const std::string phrase =
      "self-intersecting: " + std::to_string(r.self_intersecting_pairs) + " triangle pairs";
  CHECK(part["problems"].dump().find(phrase) != std::string::npos);
  CHECK(format_inspect_report(set.value()).find(phrase) != std::string::npos);
  REQUIRE(set->warnings.size() == 1);
  CHECK(set->warnings[0] ==
        "d.stl: part 'd': self-intersecting: " + std::to_string(r.self_intersecting_pairs) +
            " triangle pairs cross or touch; its inside is ambiguous");
  // A clean file has no such problem.
  const std::string cube = binary_stl(cube_corners(), cube_triangles());
  Result<CutterSet> clean =
      load_cutters_from_memory(reinterpret_cast<const uint8_t*>(cube.data()), cube.size(), "c.stl");
  REQUIRE(clean.ok());
  CHECK(clean->reports[0].self_intersecting_pairs == 0);
  CHECK(to_json(clean.value())["parts"][0]["problems"].empty());
  CHECK(clean->warnings.empty());
}
