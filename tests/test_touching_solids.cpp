// Closed cutters that touch along faces they share are cut as one solid (core/touching_solids).
#include <catch2/catch.hpp>

#include "core/cut.h"
#include "core/mesh_volume.h"
#include "core/touching_solids.h"
#include "surface_builders.h"

using namespace hexcut;
using Approx = Catch::Detail::Approx;

namespace {

CutResult cut_at_24(const std::vector<TriSurface>& cutters) {
  CutOptions options;
  options.box = Box{Vec3::Constant(-0.5), Vec3::Constant(0.5)};
  options.cells = 24;
  options.keep = Keep::kInside;
  Result<CutResult> r = cut(cutters, options);
  REQUIRE(r.ok());
  return std::move(r.value());
}

}  // namespace

TEST_CASE("touching solids: two boxes sharing a face are cut as the box they make") {
  TriSurface left = test::axis_box(Vec3(-0.3, -0.2, -0.2), Vec3(0, 0.2, 0.2));
  TriSurface right = test::axis_box(Vec3(0, -0.2, -0.2), Vec3(0.3, 0.2, 0.2));
  left.name = "left";
  right.name = "right";
  const CutResult pair = cut_at_24({left, right});
  const CutResult whole = cut_at_24({test::axis_box(Vec3(-0.3, -0.2, -0.2), Vec3(0.3, 0.2, 0.2))});
  CHECK(pair.check.valid());
  REQUIRE(pair.warnings.size() == 1);
  CHECK(pair.warnings[0] ==
        "cutters 'left', 'right' touch along faces they share (4 triangles): cut as one solid, "
        "their union");
  CHECK(pair.mesh.num_hexes() == whole.mesh.num_hexes());
  CHECK(mesh_volume(pair.mesh) == Approx(mesh_volume(whole.mesh)).epsilon(1e-3));
  CHECK(mesh_volume(pair.mesh) == Approx(0.096).epsilon(0.03));  // its edges rounded: 2.6 % short
}

TEST_CASE("touching solids: cutters that share no triangle stay apart") {
  // Touching along part of a face only: the shared region is triangulated differently.
  std::vector<TriSurface> cutters{test::axis_box(Vec3(-0.3, -0.2, -0.2), Vec3(0, 0.2, 0.2)),
                                  test::axis_box(Vec3(0, -0.1, -0.1), Vec3(0.3, 0.1, 0.1)),
                                  test::icosphere(Vec3(0, 0, 0.3), 0.1, 2)};
  std::vector<int32_t> source{0, 1, 2};
  std::vector<std::string> warnings;
  merge_touching_solids(cutters, source, warnings);
  CHECK(cutters.size() == 3);
  CHECK(warnings.empty());
  CHECK(source == std::vector<int32_t>{0, 1, 2});
}
