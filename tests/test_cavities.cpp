// Hollow solids (core/cavities): a closed surface wound inward inside a closed outward one is a
// cavity of it, in the loader, the orientation of the cutters and the cut.
#include <catch2/catch.hpp>

#include "core/cavities.h"
#include "core/cut.h"
#include "core/cutter_io.h"
#include "core/mesh_volume.h"
#include "cutter_bytes.h"
#include "surface_builders.h"

using namespace hexcut;
using Approx = Catch::Detail::Approx;

namespace {

TriSurface inside_out(TriSurface s) {
  reverse_winding(s.triangles);
  return s;
}

double volume_of(const TriSurface& s) { return signed_volume(s.vertices, s.triangles); }

// A sphere of radius 0.4 with a spherical cavity of radius 0.2 about the same centre.
const TriSurface kOuter = test::icosphere(Vec3::Zero(), 0.4, 3);
const TriSurface kCavity = inside_out(test::icosphere(Vec3::Zero(), 0.2, 3));

CutResult cut_at_24(const std::vector<TriSurface>& cutters, Keep keep) {
  CutOptions options;
  options.box = Box{Vec3::Constant(-0.5), Vec3::Constant(0.5)};
  options.cells = 24;
  options.keep = keep;
  Result<CutResult> r = cut(cutters, options);
  REQUIRE(r.ok());
  return std::move(r.value());
}

std::string binary_stl_of(const std::vector<TriSurface>& parts) {
  std::vector<Vec3> corners;
  test::Triangles triangles;
  for (const TriSurface& s : parts) {
    const uint32_t offset = static_cast<uint32_t>(corners.size());
    corners.insert(corners.end(), s.vertices.begin(), s.vertices.end());
    for (const auto& t : s.triangles)
      triangles.push_back({t[0] + offset, t[1] + offset, t[2] + offset});
  }
  return test::binary_stl(corners, triangles);
}

Result<CutterSet> load_stl(const std::vector<TriSurface>& parts, const std::string& name) {
  const std::string bytes = binary_stl_of(parts);
  return load_cutters_from_memory(reinterpret_cast<const uint8_t*>(bytes.data()), bytes.size(),
                                  name);
}

}  // namespace

TEST_CASE("cavities: an inward surface inside an outward one is its cavity, the innermost's") {
  const TriSurface inner_solid = test::icosphere(Vec3::Zero(), 0.1, 2);
  const TriSurface astray = inside_out(test::icosphere(Vec3(2, 0, 0), 0.2, 2));
  const TriSurface middle = test::icosphere(Vec3::Zero(), 0.3, 2);
  const std::vector<SurfaceWinding> w =
      surface_windings({&kOuter, &kCavity, &inner_solid, &astray, &middle});
  CHECK_FALSE(w[0].inward);
  CHECK(w[1].inward);
  CHECK(w[1].host == 4);  // inside the outer sphere and the middle one, whose cavity it is
  CHECK_FALSE(w[2].inward);
  CHECK(w[3].inward);
  CHECK(w[3].host == -1);
  CHECK(w[0].host == -1);
  CHECK(volume_of(kCavity) < 0);
}

TEST_CASE("cavities: a hollow sphere is meshed as the shell, given as one surface or as two") {
  const double shell = volume_of(kOuter) + volume_of(kCavity);
  const CutResult one = cut_at_24({test::merged(kOuter, kCavity)}, Keep::kInside);
  const CutResult two = cut_at_24({kOuter, kCavity}, Keep::kInside);
  for (const CutResult* r : {&one, &two}) {
    CHECK(r->check.valid());
    CHECK(mesh_volume(r->mesh) == Approx(shell).epsilon(0.01));
    CHECK(r->warnings.empty());
  }
  CHECK(one.mesh.num_hexes() == two.mesh.num_hexes());
  // The outside holds the cavity: the box less the shell.
  const CutResult outside = cut_at_24({kOuter, kCavity}, Keep::kOutside);
  CHECK(outside.check.valid());
  CHECK(mesh_volume(outside.mesh) == Approx(1.0 - shell).epsilon(0.01));
}

TEST_CASE("cavities: a closed cutter wound inward inside no other is turned outward") {
  const CutResult r = cut_at_24({inside_out(kOuter)}, Keep::kInside);
  CHECK(r.check.valid());
  CHECK(mesh_volume(r.mesh) == Approx(volume_of(kOuter)).epsilon(0.01));
  REQUIRE(r.warnings.size() == 1);
  CHECK(r.warnings[0].find("wound inward inside no other closed cutter; turned outward") !=
        std::string::npos);
}

TEST_CASE("cavities: the loader keeps a cavity's winding and turns a lone inward part outward") {
  Result<CutterSet> hollow = load_stl({kOuter, kCavity}, "hollow.stl");
  REQUIRE(hollow.ok());
  REQUIRE(hollow->reports.size() == 2);
  const SurfaceReport& cavity = hollow->reports[1];
  CHECK_FALSE(cavity.flipped);
  CHECK(cavity.cavity_of == "hollow#1");
  CHECK(cavity.signed_volume == Approx(volume_of(kCavity)).epsilon(1e-5));
  CHECK(surface_orientation(cavity) == "inward, a cavity of 'hollow#1'");
  CHECK(volume_of(hollow->surfaces[1]) < 0);
  REQUIRE(hollow->warnings.size() == 1);
  CHECK(hollow->warnings[0] ==
        "hollow.stl: part 'hollow#2': closed surface wound inward inside part 'hollow#1': a "
        "cavity of it");

  // Apart from the sphere, the same inward part is a solid given inside out.
  TriSurface apart = kCavity;
  for (Vec3& v : apart.vertices) v.x() += 2;
  Result<CutterSet> two = load_stl({kOuter, apart}, "two.stl");
  REQUIRE(two.ok());
  CHECK(two->reports[1].flipped);
  CHECK(two->reports[1].cavity_of.empty());
  CHECK(volume_of(two->surfaces[1]) > 0);
}

TEST_CASE("cavities: cavities that cross each other are refused, naming both") {
  TriSurface left = inside_out(test::icosphere(Vec3(-0.05, 0, 0), 0.15, 2));
  TriSurface right = inside_out(test::icosphere(Vec3(0.05, 0, 0), 0.15, 2));
  left.name = "left";
  right.name = "right";
  CutOptions options;
  options.cells = 16;
  options.keep = Keep::kInside;
  const Result<CutResult> r = cut({kOuter, left, right}, options);
  REQUIRE_FALSE(r.ok());
  INFO(r.message());
  CHECK(r.message().rfind("cutters 'left' and 'right' (walls of one hollow solid) intersect: ",
                          0) == 0);
}
