// Cutters that cross each other: four regions meet along the curve where they cross.
#include <catch2/catch.hpp>

#include "core/cut.h"
#include "core/cutter_io.h"
#include "core/mesh_volume.h"
#include "surface_builders.h"

using namespace hexcut;
using Approx = Catch::Detail::Approx;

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
  CutOptions options;
  options.box = Box{Vec3::Constant(-0.5), Vec3::Constant(0.5)};
  options.cells = 24;
  options.keep = Keep::kAll;
  Result<CutResult> result = cut({a, b}, options);
  REQUIRE(result.ok());
  const CutResult& r = result.value();
  // Where the two staircases of cell faces touched, a face lay on both planes and folded flat
  // onto their crossing line: INVALID after three meshings (0.30 at 12 to 20 cells) until the
  // labels kept regions that differ on both sides from sharing a face.
  CHECK(r.check.valid());
  CHECK(r.stats.meshings == 1);
  CHECK(r.quality[Metric::kScaledJacobian].min >= 0.35);
  const auto volumes = region_volumes(r.mesh);
  REQUIRE(volumes.size() == 4);
  CHECK(volumes.at(0) == Approx(neither).epsilon(5e-3));
  CHECK(volumes.at(1) == Approx(behind_a_only).epsilon(5e-3));
  CHECK(volumes.at(2) == Approx(behind_b_only).epsilon(5e-3));
  CHECK(volumes.at(3) == Approx(behind_both).epsilon(5e-3));
}

TEST_CASE("crossing cutters: a sheet through a solid at a shallow angle is labelled manifold") {
  // The wavy sheet through the tilted torus, both sides kept: where the sheet meets the tube
  // at a shallow angle the wedge between them is thinner than a cell, and flipping each cell
  // once left grid vertices non-manifold (6 at 20 cells, 128 at 24, 314 at 40), so a region's
  // boundary was not manifold there whatever the smoothing did. Unsmoothed, the mesh has
  // the hexes that snapping inverts, but no face in three hexes and no non-manifold edge.
  auto sheet = load_cutters(std::string(HEXCUT_MODELS_DIR) + "/wavy_sheet.glb");
  auto torus = load_cutters(std::string(HEXCUT_MODELS_DIR) + "/torus.glb");
  REQUIRE(sheet.ok());
  REQUIRE(torus.ok());
  for (const int64_t cells : {20, 24, 40}) {
    CAPTURE(cells);
    CutOptions options;
    options.box = Box{Vec3::Constant(-0.5), Vec3::Constant(0.5)};
    options.cells = cells;
    options.keep = Keep::kAll;
    options.smooth_iterations = 0;
    Result<CutResult> result = cut({sheet->surfaces[0], torus->surfaces[0]}, options);
    REQUIRE(result.ok());
    const CutResult& r = result.value();
    CHECK(r.stats.nonmanifold_vertices == 0);
    CHECK(r.check.regions == 4);
    for (const char* kind : {"face_in_more_than_two_hexes", "nonmanifold_boundary_edge",
                             "nonmanifold_boundary_vertex", "open_boundary_edge"})
      CHECK_FALSE(r.check.find(kind));
  }
}
