// The real models of examples/models/real (see its README): closed surfaces of the genus the
// README states, and the mechanical one (OpenFOAM's flange) cut with keep inside into a valid
// mesh of its volume.
#include <catch2/catch.hpp>
#include <set>
#include <utility>

#include "core/cut.h"
#include "core/cutter_io.h"
#include "core/mesh_volume.h"

using namespace hexcut;
using Approx = Catch::Detail::Approx;

namespace {

const std::string kRealModels = HEXCUT_REAL_MODELS_DIR;

// Genus of a closed connected surface from its Euler characteristic V - E + F = 2 - 2g.
int64_t genus(const TriSurface& s) {
  std::set<std::pair<int32_t, int32_t>> edges;
  for (const auto& t : s.triangles) {
    for (int i = 0; i < 3; ++i) {
      edges.insert(std::minmax(t[i], t[(i + 1) % 3]));
    }
  }
  const int64_t euler = static_cast<int64_t>(s.vertices.size()) -
                        static_cast<int64_t>(edges.size()) +
                        static_cast<int64_t>(s.triangles.size());
  return (2 - euler) / 2;
}

// The flange cut with keep inside at 40 cells (default box), creases beyond `crease_degrees`.
CutResult flange_at_40_cells(double crease_degrees) {
  auto set = load_cutters(kRealModels + "/flange.glb");
  REQUIRE(set.ok());
  CutOptions options;
  options.cells = 40;
  options.keep = Keep::kInside;
  options.crease_degrees = crease_degrees;
  auto result = cut(set->surfaces, options);
  REQUIRE(result.ok());
  return std::move(result.value());
}

}  // namespace

TEST_CASE("real models: closed, one part each, of the stated genus and volume") {
  // Volumes: divergence theorem over the .glb triangles (measure.py, numpy, float64).
  struct Model {
    const char* file;
    size_t triangles;
    int64_t genus;
    double volume;
  };
  const Model models[] = {
      {"flange.glb", 6468, 4, 1.562310365893753e-05},
      {"elephant.glb", 5558, 3, 0.04620123478735497},
      {"eight.glb", 634, 2, 0.040172905297388206},
  };
  for (const Model& m : models) {
    INFO(m.file);
    auto set = load_cutters(kRealModels + "/" + m.file);
    REQUIRE(set.ok());
    REQUIRE(set->surfaces.size() == 1);
    const SurfaceReport& report = set->reports[0];
    CHECK(report.closed);
    CHECK_FALSE(report.flipped);
    CHECK(report.self_intersecting_pairs == 0);
    CHECK(report.self_intersection_complete);
    CHECK(set->surfaces[0].triangles.size() == m.triangles);
    CHECK(genus(set->surfaces[0]) == m.genus);
    CHECK(report.signed_volume == Approx(m.volume).epsilon(1e-9));
  }
}

TEST_CASE("real models: the flange cut with keep inside at 40 cells") {
  const CutResult r = flange_at_40_cells(180);
  CHECK(r.check.valid());
  CHECK(r.check.inverted_hexes == 0);
  CHECK(r.check.degenerate_hexes == 0);
  CHECK(r.mesh.num_hexes() > 5000);  // 9454 at the time of writing
  CHECK(mesh_volume(r.mesh) == Approx(1.562310365893753e-05).epsilon(0.01));
}

TEST_CASE("real models: the flange's sharp edges captured at 40 cells") {
  const CutResult r = flange_at_40_cells(35);
  // Valid as fitted: no crease node had to let go of its crease.
  CHECK(r.check.valid());
  for (const std::string& w : r.warnings) CHECK(w.find("let go") == std::string::npos);
  // Rounded off, the edges lose 0.85 % of the volume; captured, it is within 0.3 %.
  CHECK(mesh_volume(r.mesh) == Approx(1.562310365893753e-05).epsilon(0.003));
}
