// The paper's cases at 20 cells on the shared models: valid, conformal, close to the target
// volume and surface, and at least the paper's quality.
#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>

#include "core/cut.h"
#include "core/cutter_io.h"
#include "core/mesh_topology.h"
#include "core/mesh_volume.h"
#include "core/node_constraint.h"
#include "core/quality_metrics.h"
#include "core/surface_query.h"
#include "core/tri_surface_components.h"
#include "segment_distance.h"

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

// The mesh's chain along the curve where the box plane z = `z` meets the cutter: the
// boundary edges between a quad on that plane and a quad on the cutter (its four nodes within
// 0.02 cells of it). Returns the largest distance, in cells, from a point of `curve` to the
// chain and from a chain edge's midpoint to `curve` (both infinite without a chain).
double chain_distance_in_cells(const CutResult& r, const TriSurface& cutter, double z,
                               const std::vector<Vec3>& curve) {
  const SurfaceQuery query(cutter);
  const BoundaryQuads quads = boundary_quads(r.mesh);
  std::map<std::pair<int32_t, int32_t>, int> sides;  // edge -> 1: plane quad, 2: cutter quad
  for (int32_t q = 0; q < quads.size(); ++q) {
    bool on_plane = true, on_cutter = true;
    for (int k = 0; k < 4; ++k) {
      const Vec3 p = r.mesh.node(quads.nodes[4 * q + k]);
      on_plane = on_plane && p.z() == z;
      on_cutter = on_cutter && query.closest(p).distance < 0.02 * r.stats.cell_size;
    }
    if (on_plane == on_cutter) continue;
    for (int k = 0; k < 4; ++k) {
      const int32_t a = quads.nodes[4 * q + k], b = quads.nodes[4 * q + (k + 1) % 4];
      sides[{std::min(a, b), std::max(a, b)}] |= on_plane ? 1 : 2;
    }
  }
  std::vector<std::pair<Vec3, Vec3>> chain;
  for (const auto& [edge, side] : sides)
    if (side == 3) chain.emplace_back(r.mesh.node(edge.first), r.mesh.node(edge.second));
  double worst = chain.empty() ? INFINITY : 0;
  for (const Vec3& p : curve) worst = std::max(worst, test::distance_to_segments(p, chain));
  for (const auto& [a, b] : chain) {
    double d = INFINITY;
    for (const Vec3& p : curve) d = std::min(d, ((a + b) / 2 - p).norm());
    worst = std::max(worst, d);
  }
  return worst / r.stats.cell_size;
}

// A shared model cut (keep outside) on the paper's block [-0.5, 0.5]^3, checked valid.
CutResult valid_block_cut(const std::string& file, int64_t cells) {
  auto set = load_cutters(kModels + "/" + file);
  REQUIRE(set.ok());
  CutOptions options;
  options.box = Box{Vec3::Constant(-0.5), Vec3::Constant(0.5)};
  options.cells = cells;
  auto result = cut(set->surfaces, options);
  REQUIRE(result.ok());
  CHECK(result->check.valid());
  return std::move(result.value());
}

// The two cylinders cut in `box` (none: their bounding box with the default margin).
CutResult two_cylinders_cut(std::optional<Box> box, int64_t cells, Keep keep) {
  auto set = load_cutters(kModels + "/two_cylinders.glb");
  REQUIRE(set.ok());
  CutOptions options;
  options.box = box;
  options.cells = cells;
  options.keep = keep;
  auto result = cut(set->surfaces, options);
  REQUIRE(result.ok());
  return std::move(result.value());
}

}  // namespace

TEST_CASE("cut models: the paper's cases at 20 cells") {
  const double block_minus_sphere = 1.0 - model_value("sphere", "mesh_volume");
  const Case cases[] = {
      {"cylinder", Keep::kOutside, model_value("cylinder", "block_minus_cylinder_faceted"), 0.68},
      {"two_cylinders", Keep::kOutside, model_value("two_cylinders", "block_minus_union_analytic"),
       0.62},
      {"torus", Keep::kOutside, 1.0 - model_value("torus", "mesh_volume"), 0.59},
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
      CHECK(r.stats.smoothing_passes == 1);  // no hex below 0.5: smoothed once
      CHECK(r.stats.meshings == 1);          // no sharp edge in the block: one way only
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

TEST_CASE("cut models: mesh edges follow the rims where the cylinder meets the block") {
  auto set = load_cutters(kModels + "/cylinder.glb");
  REQUIRE(set.ok());
  for (int64_t cells : {20, 40}) {
    INFO(cells << " cells");
    const CutResult r = valid_block_cut("cylinder.glb", cells);
    for (double z : {-0.5, 0.5}) {
      // The rim of the faceted cylinder (128 sides, radius 0.25), 16 points per side.
      std::vector<Vec3> rim;
      for (int i = 0; i < 128; ++i)
        for (int j = 0; j < 16; ++j) {
          const double t0 = 2 * M_PI * i / 128, t1 = 2 * M_PI * (i + 1) / 128, s = j / 16.0;
          rim.push_back(0.25 * ((1 - s) * Vec3(std::cos(t0), std::sin(t0), 0) +
                                s * Vec3(std::cos(t1), std::sin(t1), 0)) +
                        Vec3(0, 0, z));
        }
      CHECK(chain_distance_in_cells(r, set->surfaces[0], z, rim) <= 0.1);
    }
  }
}

TEST_CASE("cut models: overlapping cutters subtract their union, not their sum") {
  // The same two cylinders as one mesh of two primitives and as an STL soup.
  for (const char* file : {"two_cylinders_one_mesh.glb", "two_cylinders.stl"}) {
    INFO(file);
    const CutResult r = valid_block_cut(file, 20);
    CHECK(mesh_volume(r.mesh) ==
          Approx(model_value("two_cylinders", "block_minus_union_analytic")).epsilon(0.01));
  }
}

TEST_CASE("cut models: two cylinders at 19 cells, their axes between grid planes") {
  // There whole quads fell onto the curve where the cylinders meet (min scaled Jacobian 0.02):
  // a quad with four curve nodes keeps only a diagonal pair on the curve.
  const CutResult r = valid_block_cut("two_cylinders.glb", 19);
  CHECK(r.quality[Metric::kScaledJacobian].min >= 0.45);
}

// The two cylinders with --keep inside (their curve re-entrant in the part), checked: one
// region of the union's volume inside the block.
CutResult inside_of_two_cylinders(int64_t cells) {
  CutResult r =
      two_cylinders_cut(Box{Vec3::Constant(-0.5), Vec3::Constant(0.5)}, cells, Keep::kInside);
  CHECK(region_volumes(r.mesh).size() == 1);
  CHECK(mesh_volume(r.mesh) ==
        Approx(model_value("two_cylinders", "union_inside_block_analytic")).epsilon(0.01));
  CHECK(r.stats.buffer_hexes > 0);
  CHECK(r.stats.final_hexes + r.stats.removed_hexes - r.stats.buffer_hexes == r.stats.grid_hexes);
  return r;
}

TEST_CASE("cut models: the inside of the two cylinders, their curve re-entrant in the part") {
  // Meshed alone, the inside folded its boundary quads into fins along the curve: inverted
  // hexes at 19 and 31 cells (min scaled Jacobian 0.20 and 0.15 at 25 and 28); 46 cells kept
  // a flat hex until the Newton sweeps' line search lengthened full steps.
  for (int64_t cells : {25, 31, 46}) {
    INFO(cells << " cells");
    const CutResult r = inside_of_two_cylinders(cells);
    CHECK(r.check.valid());
    CHECK(r.quality[Metric::kScaledJacobian].min >= 0.4);
    CHECK(r.stats.smoothing_passes == 1);
  }
}

TEST_CASE("cut models: no notch along the curve where the two cylinders meet") {
  // At 29 cells the cell at (0.21, 0, 0.21), outside both cylinders, was labelled inside (the
  // least of their distances averaged over its corners is negative there): min scaled Jacobian
  // 0.45 after two smoothings.
  const CutResult r = valid_block_cut("two_cylinders.glb", 29);
  CHECK(r.quality[Metric::kScaledJacobian].min >= 0.6);
  CHECK(r.stats.smoothing_passes == 1);
}

TEST_CASE("cut models: a smoothing that leaves a poor or flat hex is redone with plain steps") {
  // The two cylinders in a block off their axes at 24 cells: a hex below 0.5 where a boundary
  // quad straddles the curve where they meet.
  const CutResult r =
      two_cylinders_cut(Box{Vec3(-0.47, -0.43, -0.41), Vec3(0.53, 0.57, 0.59)}, 24, Keep::kOutside);
  CHECK(r.check.valid());
  CHECK(r.stats.smoothing_passes == 2);
  CHECK(r.quality[Metric::kScaledJacobian].min >= 0.45);
  CHECK(r.stats.released_nodes == 0);
}

TEST_CASE("cut models: the nodes of hexes left invalid let go of the surface") {
  // Both sides of the two cylinders in a block off their axes at 27 cells: a hex where a
  // boundary quad straddles the curve where they meet stays flat with its nodes held on the
  // surfaces (in their own bounding box at 19 cells too, until the cell labels took the exact
  // side of centres near the surface), smoothed from the fitted mesh with 20 sweeps both ways
  // and with 30 and 10. Let go, smoothed once more and brought back as far as the hexes allow:
  const CutResult r =
      two_cylinders_cut(Box{Vec3(-0.52, -0.56, -0.45), Vec3(0.48, 0.44, 0.55)}, 27, Keep::kAll);
  CHECK(r.check.valid());
  CHECK(r.stats.smoothing_passes == 5);
  CHECK(r.quality[Metric::kScaledJacobian].min >= 0.3);
  CHECK(r.stats.released_nodes > 0);
  CHECK(r.stats.released_nodes <= 8);  // the nodes of the flat hex's neighbourhood only
  CHECK(r.stats.released_departure_cells > 0);
  CHECK(r.stats.released_departure_cells < 0.2);
  // Every other node of the cut surface is on it: the reported departure bounds them all.
  auto set = load_cutters(kModels + "/two_cylinders.glb");
  REQUIRE(set.ok());
  CHECK(surface_distance_in_cells(r, set->surfaces) <= r.stats.released_departure_cells + 1e-6);
  CHECK(std::any_of(r.warnings.begin(), r.warnings.end(), [](const std::string& w) {
    return w.find("let go of the cutting surface") != std::string::npos;
  }));
}

TEST_CASE("cut models: the two cylinders at 19 cells, inside and both sides") {
  // With the notch that the cell labels cut along their curve, 20 Laplacian sweeps left flat
  // hexes there that stayed flat with their nodes let go of the surfaces: both sides kept were
  // valid only when meshed again with 30 sweeps (0.40), the inside meshed alone 0.048 (again
  // with 30: 0.41). Without it, one meshing gives 0.64 either way.
  const CutResult inside = inside_of_two_cylinders(19);
  CHECK(inside.check.valid());
  CHECK(inside.stats.meshings == 1);
  CHECK(inside.quality[Metric::kScaledJacobian].min >= 0.6);
  const CutResult r =
      two_cylinders_cut(Box{Vec3::Constant(-0.5), Vec3::Constant(0.5)}, 19, Keep::kAll);
  CHECK(r.check.valid());
  CHECK(r.stats.meshings == 1);
  CHECK(r.quality[Metric::kScaledJacobian].min >= 0.6);
  CHECK(region_volumes(r.mesh).size() == 2);
  CHECK(mesh_volume(r.mesh) == Approx(1.0).epsilon(1e-9));
}

TEST_CASE("cut models: the outside of the cylinder in its bounding box, around its rims") {
  // Re-entrant in the kept part, the rims were bevelled by the cell labels while they took the
  // trilinear distance at every centre (16 cells along them, their centres inside, labelled
  // outside): meshed alone the outside's boundary quads folded there (min scaled Jacobian
  // 0.32), and it was meshed with the inside while smoothing (0.64, two meshings). With the
  // exact side of the centres near the surface, one meshing does:
  auto set = load_cutters(kModels + "/cylinder.glb");
  REQUIRE(set.ok());
  CutOptions options;
  options.cells = 40;
  auto result = cut(set->surfaces, options);
  REQUIRE(result.ok());
  const CutResult& r = result.value();
  CHECK(r.check.valid());
  CHECK(r.quality[Metric::kScaledJacobian].min >= 0.6);
  CHECK(r.stats.meshings == 1);
  CHECK(region_volumes(r.mesh).size() == 1);
  const Vec3 size = r.stats.box.size();
  CHECK(mesh_volume(r.mesh) ==
        Approx(size.prod() - model_value("cylinder", "mesh_volume")).epsilon(0.01));
  CHECK(surface_distance_in_cells(r, set->surfaces) < 0.3);
  // The two cylinders in theirs at 40 cells, their rims there too: the outside alone (0.67)
  // is kept.
  auto two = load_cutters(kModels + "/two_cylinders.glb");
  REQUIRE(two.ok());
  auto outside = cut(two->surfaces, options);
  REQUIRE(outside.ok());
  CHECK(outside->check.valid());
  CHECK(outside->stats.meshings == 1);
  CHECK(outside->quality[Metric::kScaledJacobian].min >= 0.6);
}

TEST_CASE(
    "cut models: the inside of overlapping cutters meshed with the outside where alone is poor") {
  // The two cylinders in a block off their axes at 19 cells: meshed alone their inside is
  // below 0.45, with the outside while smoothing 0.56.
  const CutResult r =
      two_cylinders_cut(Box{Vec3(-0.47, -0.43, -0.41), Vec3(0.53, 0.57, 0.59)}, 19, Keep::kInside);
  CHECK(r.check.valid());
  CHECK(r.stats.meshings == 2);
  CHECK(r.quality[Metric::kScaledJacobian].min >= 0.55);
  CHECK(region_volumes(r.mesh).size() == 1);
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
