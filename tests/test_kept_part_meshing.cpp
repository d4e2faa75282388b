// Meshing the kept part of a cut again where the smoother left it with bad hexes
// (core/kept_part_meshing).
#include <algorithm>
#include <catch2/catch.hpp>

#include "core/cutter_io.h"
#include "core/kept_part_meshing.h"
#include "core/mesh_check.h"
#include "core/mesh_volume.h"
#include "core/quality_metrics.h"
#include "core/surface_query.h"
#include "surface_builders.h"

using namespace hexcut;
using Approx = Catch::Detail::Approx;

namespace {

// What the meshings of a cut work from, as cut() sets it up for closed cutters (one union).
struct Meshing {
  Meshing(std::vector<TriSurface> surfaces, const CutOptions& cut_options)
      : cutters(std::move(surfaces)),
        options(cut_options),
        grid(grid_spec_from_cells(*options.box, options.cells).value()),
        queries(cutters.begin(), cutters.end()),
        sides{SideField{union_of_all(cutters)}},
        projection(cutters, options.crease_degrees),
        unions(sides, queries, projection, 1e-6 * grid.spacing().minCoeff()) {}

  static std::vector<int32_t> union_of_all(const std::vector<TriSurface>& cutters) {
    std::vector<int32_t> all(cutters.size());
    for (size_t c = 0; c < cutters.size(); ++c) all[c] = static_cast<int32_t>(c);
    return all;
  }
  std::vector<GridField> classify() const {
    std::vector<GridField> fields;
    for (const SurfaceQuery& q : queries)
      fields.push_back(compute_grid_field(grid, q, 1.05 * grid.spacing().norm()));
    return fields;
  }
  // The first way, as mesh_best_way meshes it without the other.
  KeptPart mesh() {
    std::vector<GridField> fields = classify();
    return mesh_best_way(in, false, fields, so_far, meshings);
  }

  const std::vector<TriSurface> cutters;
  const CutOptions options;
  const GridSpec grid;
  const std::vector<SurfaceQuery> queries;
  const std::vector<SideField> sides;
  const ProjectionSurfaces projection;
  const UnionBoundary unions;
  std::vector<StageTiming> timings;
  StageClock clock{timings};
  const bool cancelled = false;
  const ProgressFn report = [](const std::string&, double) { return true; };
  const MeshingInputs in{grid,    sides,  queries,   unions, projection,
                         options, report, cancelled, clock};
  const std::function<std::vector<GridField>()> classify_again = [this] { return classify(); };
  const CutResult so_far;
  int64_t meshings = 0;
};

// Corner 0 of hex 0 mirrored through corner 6: hex 0 is inverted, as the smoother left such
// parts (no cut of the shared models leaves one now).
void invert_first_hex(KeptPart& kept) {
  HexMesh& mesh = kept.fitted.mesh;
  const int32_t* corner = mesh.hex(0);
  mesh.set_node(corner[0], 2 * mesh.node(corner[6]) - mesh.node(corner[0]));
  REQUIRE_FALSE(check_mesh(mesh).valid());
  kept.had_bad_hexes = true;
}

bool has_warning_starting(const KeptPart& kept, const std::string& start, const std::string& end) {
  return std::any_of(kept.warnings.begin(), kept.warnings.end(), [&](const std::string& w) {
    return w.find(start) == 0 && w.size() >= end.size() &&
           w.compare(w.size() - end.size(), end.size(), end) == 0;
  });
}

CutOptions block_options(double lo, double side, int64_t cells, Keep keep) {
  CutOptions options;
  options.box = Box{Vec3::Constant(lo), Vec3::Constant(lo + side)};
  options.cells = cells;
  options.keep = keep;
  return options;
}

}  // namespace

TEST_CASE("kept part: a part left with an inverted or nearly flat hex is meshed again") {
  // The two cylinders in the paper's block at 19 cells, both sides kept, were a part left with
  // an inverted hex (20 Laplacian sweeps left flat hexes at a notch that the cell labels cut
  // along the curve where they meet) until the labels of unions were mended; the wavy sheet
  // through the sphere at 24 cells, inside both, one left valid with a hex at 0.020 (0.167
  // with 10 sweeps).
  auto set = load_cutters(std::string(HEXCUT_MODELS_DIR) + "/two_cylinders.glb");
  REQUIRE(set.ok());
  Meshing m(set->surfaces, block_options(-0.5, 1, 19, Keep::kAll));
  KeptPart kept = m.mesh();
  REQUIRE(m.meshings == 1);
  REQUIRE(check_mesh(kept.fitted.mesh).valid());
  REQUIRE_FALSE(kept.had_bad_hexes);
  REQUIRE_FALSE(kept.nearly_flat);
  // Untouched, a part without bad hexes is left as it is.
  REQUIRE(mesh_again_if_poor(m.in, false, m.classify_again, m.so_far, kept, m.meshings));
  CHECK(m.meshings == 1);

  const std::string note =
      "smoothing with 20 Laplacian sweeps left inverted or flat hexes (in the end ";
  std::string start;  // of the warning
  SECTION("inverted") {
    invert_first_hex(kept);
    start = note + "INVALID); meshed again with 30: worst scaled Jacobian 0.";
  }
  SECTION("nearly flat") {
    // The box corner pushed almost onto the plane of its three edge neighbours: the only hex
    // of that node nearly flat, still valid.
    HexMesh& mesh = kept.fitted.mesh;
    int32_t h = 0;
    while (h < mesh.num_hexes() && mesh.node(mesh.hex(h)[0]) != Vec3::Constant(-0.5)) ++h;
    REQUIRE(h < mesh.num_hexes());
    const int32_t* hex = mesh.hex(h);
    const Vec3 across = (mesh.node(hex[1]) + mesh.node(hex[3]) + mesh.node(hex[4])) / 3;
    mesh.set_node(hex[0], across + 0.05 * (mesh.node(hex[0]) - across));
    const HexQuality flat = hex_quality(mesh.corners(h));
    REQUIRE(check_mesh(mesh).valid());
    REQUIRE(flat.scaled_jacobian > 0);
    REQUIRE(flat.scaled_jacobian < kNearlyFlat);
    kept.nearly_flat = true;
    start = note + "worst scaled Jacobian 0.0";
  }
  REQUIRE(mesh_again_if_poor(m.in, false, m.classify_again, m.so_far, kept, m.meshings));
  // Meshed again with 30 sweeps, above kMeshAgainBelow: the one with 10 is not tried.
  CHECK(m.meshings == 2);
  CHECK(check_mesh(kept.fitted.mesh).valid());
  CHECK(has_warning_starting(kept, start, ", kept"));
}

TEST_CASE("kept part: a part left invalid is meshed again with crease capture at sharp edges") {
  // A turned cube inside: without crease capture its edges and corners are rounded off, the
  // volume short.
  Meshing m({test::turned_cube(0.3)}, block_options(-0.55, 1.1, 17, Keep::kInside));
  KeptPart kept = m.mesh();
  REQUIRE(check_mesh(kept.fitted.mesh).valid());
  const double rounded = mesh_volume(kept.fitted.mesh);
  CHECK(rounded < 0.216 * 0.97);
  // A valid part is left as it is.
  REQUIRE(
      mesh_with_creases_if_invalid(m.in, m.cutters, m.classify_again, m.so_far, kept, m.meshings));
  CHECK(m.meshings == 1);
  CHECK(mesh_volume(kept.fitted.mesh) == rounded);

  invert_first_hex(kept);
  REQUIRE(
      mesh_with_creases_if_invalid(m.in, m.cutters, m.classify_again, m.so_far, kept, m.meshings));
  CHECK(m.meshings == 2);
  CHECK(check_mesh(kept.fitted.mesh).valid());
  // With its edges and corners: the volume within 1 %.
  CHECK(mesh_volume(kept.fitted.mesh) == Approx(0.216).epsilon(0.01));
  CHECK(has_warning_starting(kept,
                             "without crease capture the mesh stayed INVALID; meshed again with "
                             "crease capture at 35 degrees: worst scaled Jacobian 0.",
                             ", kept"));
}

TEST_CASE("kept part: a part without sharp edges is not meshed with crease capture") {
  Meshing m({test::icosphere(Vec3::Zero(), 0.35, 3)}, block_options(-0.5, 1, 16, Keep::kInside));
  KeptPart kept = m.mesh();
  invert_first_hex(kept);
  REQUIRE(
      mesh_with_creases_if_invalid(m.in, m.cutters, m.classify_again, m.so_far, kept, m.meshings));
  CHECK(m.meshings == 1);
  CHECK_FALSE(check_mesh(kept.fitted.mesh).valid());
  CHECK(kept.warnings.empty());
}

TEST_CASE("kept part: a part whose labels stay non-manifold is not meshed again") {
  // Its boundary is not manifold where the labels are not, whatever the smoothing does, and
  // meshing again labels the cells the same way. The turned cube of the test above, which
  // both ways would mesh again.
  Meshing m({test::turned_cube(0.3)}, block_options(-0.55, 1.1, 17, Keep::kInside));
  KeptPart kept = m.mesh();
  invert_first_hex(kept);
  kept.stats.nonmanifold_vertices = 1;
  REQUIRE_FALSE(kept.can_be_valid());
  REQUIRE(mesh_again_if_poor(m.in, false, m.classify_again, m.so_far, kept, m.meshings));
  REQUIRE(
      mesh_with_creases_if_invalid(m.in, m.cutters, m.classify_again, m.so_far, kept, m.meshings));
  CHECK(m.meshings == 1);
  CHECK_FALSE(check_mesh(kept.fitted.mesh).valid());
  CHECK(kept.warnings.empty());
}
