// The paper's cases at 20 cells on the shared models: valid, conformal, close to the target
// volume and surface, and at least the paper's quality.
#include <catch2/catch.hpp>
#include <fstream>
#include <nlohmann/json.hpp>

#include "core/cut.h"
#include "core/cutter_io.h"
#include "core/mesh_topology.h"
#include "core/mesh_volume.h"
#include "core/node_constraint.h"
#include "core/quality_metrics.h"
#include "core/surface_query.h"
#include "core/tri_surface_components.h"

using namespace hexcut;
using Approx = Catch::Detail::Approx;

namespace {

const std::string kModels = HEXCUT_MODELS_DIR;

double model_value(const std::string& model, const std::string& key) {
  std::ifstream in(kModels + "/models.json");
  const nlohmann::json j = nlohmann::json::parse(in);
  if (key == "mesh_volume") return j[model]["parts"][0]["signed_volume_mesh"].get<double>();
  return j[model]["volumes"][key].get<double>();
}

struct Case {
  std::string model;
  Keep keep;
  double target_volume;  // of the kept part of the block
  // The paper's floor is 0.3 (0.42 for the two cylinders); these sit a few hundredths below
  // what the smoother reaches at 2f1c6e8, so that a change losing quality is noticed.
  double min_scaled_jacobian;
};

// Largest distance from a node of the cut surface (boundary nodes not on the box) to the
// nearest cutter, in cell sizes.
double surface_distance_in_cells(const CutResult& r, const std::vector<TriSurface>& cutters) {
  std::vector<SurfaceQuery> queries;
  for (const TriSurface& s : cutters) queries.emplace_back(s);
  const BoundaryQuads quads = boundary_quads(r.mesh, FaceScope::kPerRegion);
  double worst = 0;
  for (int32_t n : quads.nodes) {
    const Vec3 p = r.mesh.node(n);
    if (box_planes_of(p, r.stats.box) != 0) continue;
    double d = INFINITY;
    for (const SurfaceQuery& q : queries) d = std::min(d, q.closest(p).distance);
    worst = std::max(worst, d / r.stats.cell_size);
  }
  return worst;
}

}  // namespace

TEST_CASE("cut models: the paper's cases at 20 cells") {
  const double block_minus_sphere = 1.0 - model_value("sphere", "mesh_volume");
  const Case cases[] = {
      {"cylinder", Keep::kOutside, model_value("cylinder", "block_minus_cylinder_faceted"), 0.68},
      {"two_cylinders", Keep::kOutside, model_value("two_cylinders", "block_minus_union_analytic"),
       0.62},
      {"torus", Keep::kOutside, 1.0 - model_value("torus", "mesh_volume"), 0.53},
      {"sphere", Keep::kInside, model_value("sphere", "mesh_volume"), 0.70},
      {"sphere", Keep::kOutside, block_minus_sphere, 0.64},
      {"wavy_sheet", Keep::kAll, 1.0, 0.68},
  };
  for (const Case& c : cases) {
    SECTION(c.model + " keep " + std::to_string(static_cast<int>(c.keep))) {
      auto set = load_cutters(kModels + "/" + c.model + ".glb");
      REQUIRE(set.ok());
      CutOptions options;
      options.box = Box{Vec3::Constant(-0.5), Vec3::Constant(0.5)};
      options.cells = 20;
      options.keep = c.keep;
      auto result = cut(set->surfaces, options);
      REQUIRE(result.ok());
      const CutResult& r = result.value();
      INFO(c.model);
      CHECK(r.check.valid());
      CHECK(r.check.inverted_hexes == 0);
      CHECK(r.stats.buffer_hexes > 0);
      CHECK(mesh_volume(r.mesh) == Approx(c.target_volume).epsilon(0.01));
      CHECK(surface_distance_in_cells(r, set->surfaces) <= 0.3);
      const MetricStats& sj = r.quality[Metric::kScaledJacobian];
      CHECK(sj.min >= c.min_scaled_jacobian);
      if (c.model == "two_cylinders") {
        CHECK(sj.average >= 0.90);
        CHECK(r.quality[Metric::kShape].min >= 0.51);
      }
      if (c.keep == Keep::kAll) {
        const auto volumes = region_volumes(r.mesh);
        REQUIRE(volumes.size() == 2);
        for (const auto& [region, volume] : volumes) CHECK(volume == Approx(0.5).epsilon(0.01));
      }
    }
  }
}

TEST_CASE("cut models: overlapping cutters subtract their union, not their sum") {
  // The same two cylinders as one mesh of two primitives and as an STL soup.
  for (const char* file : {"two_cylinders_one_mesh.glb", "two_cylinders.stl"}) {
    auto set = load_cutters(kModels + "/" + file);
    REQUIRE(set.ok());
    CutOptions options;
    options.box = Box{Vec3::Constant(-0.5), Vec3::Constant(0.5)};
    options.cells = 20;
    auto result = cut(set->surfaces, options);
    REQUIRE(result.ok());
    CHECK(result->check.valid());
    CHECK(mesh_volume(result->mesh) ==
          Approx(model_value("two_cylinders", "block_minus_union_analytic")).epsilon(0.01));
  }
}

TEST_CASE("cut models: two cylinders at 19 cells, their axes between grid planes") {
  // There whole quads fell onto the curve where the cylinders meet (min scaled Jacobian 0.02):
  // a quad with four curve nodes keeps only a diagonal pair on the curve.
  auto set = load_cutters(kModels + "/two_cylinders.glb");
  REQUIRE(set.ok());
  CutOptions options;
  options.box = Box{Vec3::Constant(-0.5), Vec3::Constant(0.5)};
  options.cells = 19;
  auto result = cut(set->surfaces, options);
  REQUIRE(result.ok());
  CHECK(result->check.valid());
  CHECK(result->quality[Metric::kScaledJacobian].min >= 0.45);
}

TEST_CASE("cut models: cylinder rims as feature curves") {
  auto set = load_cutters(kModels + "/cylinder.glb");
  REQUIRE(set.ok());
  std::vector<int32_t> patch;
  CHECK(crease_patches(set->surfaces[0], 35.0, patch) == 3);  // the side and two caps
  CHECK(crease_patches(set->surfaces[0], 180.0, patch) == 1);
  CutOptions options;
  options.cells = 20;
  options.keep = Keep::kInside;
  options.crease_degrees = 35.0;
  auto result = cut(set->surfaces, options);
  REQUIRE(result.ok());
  CHECK(result->check.valid());
  // Nodes on both rims: on the cap planes and on the side at once.
  int rim_nodes = 0;
  for (int32_t n = 0; n < result->mesh.num_nodes(); ++n) {
    const Vec3 p = result->mesh.node(n);
    rim_nodes +=
        std::abs(std::abs(p.z()) - 0.8) < 1e-6 && std::abs(p.head<2>().norm() - 0.25) < 1e-3;
  }
  CHECK(rim_nodes >= 2 * 12);
  CHECK(mesh_volume(result->mesh) == Approx(0.3140331).epsilon(0.03));
}
