// Meshing the kept part of a cut again where the smoother left it with bad hexes
// (core/kept_part_meshing).
#include <algorithm>
#include <catch2/catch.hpp>

#include "core/cutter_io.h"
#include "core/kept_part_meshing.h"
#include "core/mesh_check.h"
#include "core/surface_query.h"

using namespace hexcut;

TEST_CASE("kept part: a part left with an inverted hex is meshed again with more sweeps") {
  // The two cylinders in the paper's block at 19 cells, both sides kept, were such a part (20
  // Laplacian sweeps left flat hexes at a notch that the cell labels cut along the curve where
  // they meet) until the labels of unions were mended; no cut of the shared models leaves one
  // now. So a well meshed part gets an inverted hex by hand, as the smoother left those.
  auto set = load_cutters(std::string(HEXCUT_MODELS_DIR) + "/two_cylinders.glb");
  REQUIRE(set.ok());
  const std::vector<TriSurface>& cutters = set->surfaces;
  CutOptions options;
  options.box = Box{Vec3::Constant(-0.5), Vec3::Constant(0.5)};
  options.cells = 19;
  options.keep = Keep::kAll;
  const GridSpec grid = grid_spec_from_cells(*options.box, options.cells).value();
  std::vector<SurfaceQuery> queries;
  for (const TriSurface& c : cutters) queries.emplace_back(c);
  auto classify = [&] {
    std::vector<GridField> fields;
    for (const SurfaceQuery& q : queries)
      fields.push_back(compute_grid_field(grid, q, 1.05 * grid.spacing().norm()));
    return fields;
  };
  const std::vector<SideField> sides = {{{0, 1}}};
  const ProjectionSurfaces projection(cutters, options.crease_degrees);
  const UnionBoundary unions(sides, queries, projection, 1e-6 * grid.spacing().minCoeff());
  std::vector<StageTiming> timings;
  StageClock clock(timings);
  const bool cancelled = false;
  const ProgressFn report = [](const std::string&, double) { return true; };
  const MeshingInputs in{grid,    sides,  queries,   unions, projection,
                         options, report, cancelled, clock};
  const CutResult so_far;
  std::vector<GridField> fields = classify();
  int64_t meshings = 0;
  KeptPart kept = mesh_best_way(in, false, fields, so_far, meshings);
  REQUIRE(meshings == 1);
  REQUIRE(check_mesh(kept.fitted.mesh).valid());
  REQUIRE_FALSE(kept.had_bad_hexes);
  // Untouched, a part without bad hexes is left as it is.
  REQUIRE(mesh_again_if_poor(in, false, classify, so_far, kept, meshings));
  CHECK(meshings == 1);

  // Corner 0 of hex 0 mirrored through corner 6: hex 0 is inverted.
  HexMesh& mesh = kept.fitted.mesh;
  const int32_t* corner = mesh.hex(0);
  mesh.set_node(corner[0], 2 * mesh.node(corner[6]) - mesh.node(corner[0]));
  REQUIRE_FALSE(check_mesh(mesh).valid());
  kept.had_bad_hexes = true;
  REQUIRE(mesh_again_if_poor(in, false, classify, so_far, kept, meshings));
  // Meshed again with 30 sweeps, which is valid: the one with 10 is not tried.
  CHECK(meshings == 2);
  CHECK(check_mesh(kept.fitted.mesh).valid());
  CHECK(std::any_of(kept.warnings.begin(), kept.warnings.end(), [](const std::string& w) {
    return w.find(
               "smoothing with 20 Laplacian sweeps left inverted or flat hexes (in the end "
               "INVALID); meshed again with 30: worst scaled Jacobian 0.") == 0 &&
           w.find(", kept") != std::string::npos;
  }));
}
