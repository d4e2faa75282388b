#include <catch2/catch.hpp>

#include "core/grid.h"
#include "core/mesh_check.h"

using namespace hexcut;

namespace {

HexMesh grid(int nx, int ny, int nz) {
  auto spec = grid_spec(Box{Vec3(0, 0, 0), Vec3(nx, ny, nz)}, nx, ny, nz);
  REQUIRE(spec.ok());
  return make_grid_mesh(spec.value());
}

// Adds an axis-aligned unit-cube hex at `origin` with new nodes; returns its id.
int32_t add_cube(HexMesh& mesh, const Vec3& origin, int32_t region = 0) {
  static const int kCorner[8][3] = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0},
                                    {0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}};
  for (const auto& c : kCorner) {
    mesh.hex_verts.push_back(mesh.add_node(origin + Vec3(c[0], c[1], c[2])));
  }
  mesh.hex_region.push_back(region);
  return mesh.num_hexes() - 1;
}

// Replaces node `from` by node `to` in every hex (welds two nodes).
void merge_node(HexMesh& mesh, int32_t from, int32_t to) {
  for (int32_t& n : mesh.hex_verts) {
    if (n == from) n = to;
  }
}

// Welds the nodes of `mesh` that sit at the same position as an earlier node.
void weld(HexMesh& mesh) {
  for (int32_t i = 0; i < mesh.num_nodes(); ++i)
    for (int32_t j = 0; j < i; ++j)
      if (mesh.node(i) == mesh.node(j)) {
        merge_node(mesh, i, j);
        break;
      }
}

const CheckFinding& finding(const CheckReport& r, const std::string& kind) {
  const CheckFinding* f = r.find(kind);
  INFO(format_check_report(r));
  REQUIRE(f != nullptr);
  return *f;
}

}  // namespace

TEST_CASE("check: a 3x3x3 grid is valid") {
  const CheckReport r = check_mesh(grid(3, 3, 3));
  INFO(format_check_report(r));
  CHECK(r.valid());
  CHECK(r.findings.empty());
  CHECK(r.hexes == 27);
  CHECK(r.nodes == 64);
  CHECK(r.regions == 1);
  CHECK(r.boundary_quads == 54);
  CHECK(r.interior_faces == 54);
  CHECK(r.inverted_hexes == 0);
  CHECK(r.degenerate_hexes == 0);
}

TEST_CASE("check: an inverted hex") {
  HexMesh mesh = grid(3, 1, 1);
  // Mirror the middle hex (swap its bottom and top faces).
  std::swap_ranges(mesh.hex_verts.begin() + 8, mesh.hex_verts.begin() + 12,
                   mesh.hex_verts.begin() + 12);
  const CheckReport r = check_mesh(mesh);
  CHECK_FALSE(r.valid());
  CHECK(r.inverted_hexes == 1);
  CHECK(finding(r, "inverted_hex").ids == std::vector<int64_t>{1});
  // Its two interior faces are now run the same way round by both neighbours.
  CHECK(finding(r, "misoriented_interior_face").count == 2);
}

TEST_CASE("check: a degenerate hex is invalid") {
  HexMesh mesh = grid(2, 1, 1);
  // Collapse the edge 0-1 of hex 0 by moving node 1 onto node 0 (coincident, not welded).
  mesh.set_node(1, mesh.node(0));
  const CheckReport r = check_mesh(mesh);
  CHECK_FALSE(r.valid());
  CHECK(r.degenerate_hexes == 1);
  CHECK(r.inverted_hexes == 0);
  CHECK(finding(r, "degenerate_hex").ids == std::vector<int64_t>{0});
  CHECK(finding(r, "coincident_nodes").ids == std::vector<int64_t>{1, 0});
}

TEST_CASE("check: a repeated node id in a hex") {
  HexMesh mesh = grid(1, 1, 1);
  mesh.hex_verts[1] = mesh.hex_verts[0];
  const CheckReport r = check_mesh(mesh);
  CHECK_FALSE(r.valid());
  CHECK(finding(r, "repeated_node_in_hex").ids == std::vector<int64_t>{0});
  CHECK(r.degenerate_hexes == 1);
  const CheckFinding& unused = finding(r, "unused_nodes");
  CHECK(unused.severity == Severity::kWarning);
  CHECK(unused.ids == std::vector<int64_t>{1});
}

TEST_CASE("check: a face in three hexes, and the open boundary it leaves") {
  HexMesh mesh;
  const int32_t a = add_cube(mesh, Vec3(0, 0, -1));
  const int32_t b = add_cube(mesh, Vec3(0, 0, 0));
  const int32_t c = add_cube(mesh, Vec3(0, 0, 0));
  weld(mesh);  // b and c are now the same hex, both on top of a
  // Give c its own top corners at x = 1, so that b and c share the bottom face and the x = 0
  // side, but are not duplicates.
  for (int k : {5, 6}) {
    mesh.hex_verts[8 * c + k] = mesh.add_node(mesh.node(mesh.hex(c)[k]) + Vec3(0, 0, 1));
  }
  const CheckReport r = check_mesh(mesh);
  CHECK_FALSE(r.valid());
  const CheckFinding& overused = finding(r, "face_in_more_than_two_hexes");
  CHECK(overused.count == 1);
  CHECK(overused.ids == std::vector<int64_t>{a, b, c});
  // The edge (0,0,0)-(0,1,0) is now only in a's x = 0 side quad.
  const CheckFinding& open = finding(r, "open_boundary_edge");
  CHECK(open.count == 1);
  const int32_t p = mesh.hex(b)[0], q = mesh.hex(b)[3];
  CHECK(open.ids == std::vector<int64_t>{std::min(p, q), std::max(p, q)});
  CHECK(r.find("nonmanifold_boundary_edge") != nullptr);
  CHECK(r.find("duplicate_hex") == nullptr);
}

TEST_CASE("check: two cubes sharing only an edge") {
  HexMesh mesh;
  add_cube(mesh, Vec3(0, 0, 0));
  add_cube(mesh, Vec3(1, 1, 0));
  weld(mesh);
  const CheckReport r = check_mesh(mesh);
  CHECK_FALSE(r.valid());
  const CheckFinding& f = finding(r, "nonmanifold_boundary_edge");
  CHECK(f.count == 1);
  REQUIRE(f.ids.size() == 2);
  CHECK(mesh.node(f.ids[0]) == Vec3(1, 1, 0));
  CHECK(mesh.node(f.ids[1]) == Vec3(1, 1, 1));
  CHECK(r.find("open_boundary_edge") == nullptr);
  CHECK(r.boundary_quads == 12);
}

TEST_CASE("check: two cubes sharing only a corner") {
  HexMesh mesh;
  add_cube(mesh, Vec3(0, 0, 0));
  add_cube(mesh, Vec3(1, 1, 1));
  weld(mesh);
  const CheckReport r = check_mesh(mesh);
  CHECK_FALSE(r.valid());
  const CheckFinding& f = finding(r, "nonmanifold_boundary_vertex");
  CHECK(f.count == 1);
  REQUIRE(f.ids.size() == 1);
  CHECK(mesh.node(f.ids[0]) == Vec3(1, 1, 1));
  CHECK(r.find("nonmanifold_boundary_edge") == nullptr);
  CHECK(r.find("open_boundary_edge") == nullptr);
}

TEST_CASE("check: duplicate hexes") {
  HexMesh mesh = grid(2, 1, 1);
  mesh.hex_verts.insert(mesh.hex_verts.end(), mesh.hex(1), mesh.hex(1) + 8);
  mesh.hex_region.push_back(0);
  const CheckReport r = check_mesh(mesh);
  CHECK_FALSE(r.valid());
  CHECK(finding(r, "duplicate_hex").ids == std::vector<int64_t>{2});
}

TEST_CASE("check: coincident nodes, within the relative tolerance") {
  HexMesh mesh;
  add_cube(mesh, Vec3(0, 0, 0));
  add_cube(mesh, Vec3(1, 0, 0));  // its x = 0 face duplicates the first cube's x = 1 face
  const CheckReport r = check_mesh(mesh);
  CHECK_FALSE(r.valid());
  CHECK(finding(r, "coincident_nodes").count == 4);
  CHECK(r.boundary_quads == 12);

  // Nudged apart by 1e-12 of the diagonal: still coincident; by 1e-6: distinct.
  HexMesh apart = grid(1, 1, 1);
  const double diagonal = std::sqrt(3.0);
  apart.hex_verts.insert(apart.hex_verts.end(), apart.hex_verts.begin(), apart.hex_verts.end());
  for (int k = 0; k < 8; ++k) apart.hex_verts[8 + k] = apart.add_node(apart.node(k));
  apart.hex_region.push_back(1);
  for (int k = 0; k < 8; ++k) apart.set_node(8 + k, apart.node(k) + Vec3(1e-12 * diagonal, 0, 0));
  CHECK(finding(check_mesh(apart), "coincident_nodes").count == 8);
  for (int k = 0; k < 8; ++k) apart.set_node(8 + k, apart.node(k) + Vec3(1e-6 * diagonal, 0, 0));
  CHECK(check_mesh(apart).find("coincident_nodes") == nullptr);
}

TEST_CASE("check: a folded mesh has a mis-oriented interior face") {
  HexMesh mesh;
  add_cube(mesh, Vec3(0, 0, 0));
  const int32_t b = add_cube(mesh, Vec3(0, 0, 0));
  // b shares a's bottom face but is squashed to half height: both lie above the face.
  for (int k = 0; k < 4; ++k) merge_node(mesh, mesh.hex(b)[k], mesh.hex(0)[k]);
  for (int k = 4; k < 8; ++k) {
    const int32_t n = mesh.hex(b)[k];
    mesh.set_node(n, mesh.node(n) - Vec3(0, 0, 0.5));
  }
  const CheckReport r = check_mesh(mesh);
  CHECK_FALSE(r.valid());
  CHECK(r.inverted_hexes == 0);
  CHECK(finding(r, "misoriented_interior_face").ids == std::vector<int64_t>{0, 1});
}

TEST_CASE("check: regions are checked one by one") {
  HexMesh mesh = grid(2, 2, 1);
  // Region 1 is the diagonal pair of cells (0,0) and (1,1): they share only an edge.
  mesh.hex_region = {1, 0, 0, 1};
  const CheckReport per_region = check_mesh(mesh);
  CHECK(per_region.regions == 2);
  CHECK_FALSE(per_region.valid());
  CHECK(finding(per_region, "nonmanifold_boundary_edge").count == 2);  // one per region
  CHECK(per_region.boundary_quads == 16);

  CheckOptions whole;
  whole.per_region = false;
  CHECK(check_mesh(mesh, whole).valid());

  // Two layers as two regions: each is a box, so the mesh is valid.
  HexMesh layers = grid(2, 2, 2);
  for (int32_t h = 4; h < 8; ++h) layers.hex_region[h] = 7;
  const CheckReport r = check_mesh(layers);
  INFO(format_check_report(r));
  CHECK(r.valid());
  CHECK(r.regions == 2);
}

TEST_CASE("check: regions that meet at an edge without sharing their faces") {
  // Four cells around the edge x = y = 1, a region each, sharing that edge's nodes only: each
  // cell has its own copies (nudged towards its centre) of its other nodes on the faces
  // towards its neighbours, as pillowing each region on its own left where cutters cross.
  // Every region is a closed box; the mesh has a crack along each interface.
  HexMesh mesh = grid(2, 2, 1);
  mesh.hex_region = {0, 1, 2, 3};
  const int32_t grid_nodes = mesh.num_nodes();
  for (int32_t h = 0; h < 4; ++h) {
    Vec3 centre = Vec3::Zero();
    for (int k = 0; k < 8; ++k) centre += mesh.node(mesh.hex(h)[k]) / 8;
    for (int k = 0; k < 8; ++k) {
      int32_t& n = mesh.hex_verts[8 * h + k];
      const Vec3 p = mesh.node(n);
      if ((p.x() == 1) != (p.y() == 1)) n = mesh.add_node(p + 0.05 * (centre - p));
    }
  }
  const CheckReport r = check_mesh(mesh);
  INFO(format_check_report(r));
  CHECK_FALSE(r.valid());
  // The edge is in two unshared faces of each region.
  const CheckFinding& f = finding(r, "regions_not_conformal");
  CHECK(f.count == 1);
  REQUIRE(f.ids.size() == 2);
  for (int64_t id : f.ids) {
    CHECK(id < grid_nodes);
    CHECK(mesh.node(static_cast<int32_t>(id)).head<2>() == Eigen::Vector2d(1, 1));
  }
  // Each region on its own is valid (the grid nodes replaced by copies are unused).
  for (const CheckFinding& other : r.findings)
    CHECK((other.kind == "regions_not_conformal" || other.severity == Severity::kWarning));

  // Sharing their faces, the same regions are valid.
  HexMesh regions = grid(2, 2, 1);
  regions.hex_region = {0, 1, 2, 3};
  CHECK(check_mesh(regions).valid());
}

TEST_CASE("check: unused nodes are a warning only") {
  HexMesh mesh = grid(2, 2, 2);
  mesh.add_node(Vec3(10, 10, 10));
  const CheckReport r = check_mesh(mesh);
  CHECK(r.valid());
  const CheckFinding& f = finding(r, "unused_nodes");
  CHECK(f.severity == Severity::kWarning);
  CHECK(f.ids == std::vector<int64_t>{27});
}

TEST_CASE("check: broken input is reported, not crashed on") {
  HexMesh bad_ids = grid(2, 1, 1);
  bad_ids.hex_verts[3] = 1000;
  bad_ids.hex_verts[12] = -1;
  CheckReport r = check_mesh(bad_ids);
  CHECK_FALSE(r.valid());
  CHECK(finding(r, "node_id_out_of_range").ids == std::vector<int64_t>{0, 1});

  HexMesh nan_node = grid(1, 1, 1);
  nan_node.positions[5] = std::nan("");
  r = check_mesh(nan_node);
  CHECK(finding(r, "non_finite_node").ids == std::vector<int64_t>{1});
  CHECK(r.degenerate_hexes == 1);

  HexMesh empty;
  CHECK(finding(check_mesh(empty), "no_hexes").severity == Severity::kError);

  HexMesh ragged = grid(1, 1, 1);
  ragged.hex_verts.pop_back();
  CHECK(check_mesh(ragged).find("malformed_arrays") != nullptr);

  HexMesh no_regions = grid(2, 1, 1);
  no_regions.hex_region.clear();
  r = check_mesh(no_regions);
  CHECK(r.valid());
  CHECK(finding(r, "region_count_mismatch").severity == Severity::kWarning);
}

TEST_CASE("check: JSON and text report") {
  HexMesh mesh = grid(2, 1, 1);
  mesh.add_node(Vec3(5, 5, 5));
  const CheckReport r = check_mesh(mesh);
  const nlohmann::json j = to_json(r);
  CHECK(j["valid"] == true);
  CHECK(j["hexes"] == 2);
  CHECK(j["boundary_quads"] == 10);
  REQUIRE(j["findings"].size() == 1);
  CHECK(j["findings"][0]["kind"] == "unused_nodes");
  CHECK(j["findings"][0]["severity"] == "warning");
  CHECK(j["findings"][0]["ids"] == nlohmann::json::array({12}));
  const std::string text = format_check_report(r);
  CHECK(text.find("valid (2 hexes") != std::string::npos);
  CHECK(text.find("warning unused_nodes: 1 nodes used by no hex") != std::string::npos);
}

TEST_CASE("check: ids are capped at 20 but every offender is counted") {
  HexMesh mesh = grid(5, 5, 1);
  for (int32_t h = 0; h < mesh.num_hexes(); ++h) {
    std::swap_ranges(mesh.hex_verts.begin() + 8 * h, mesh.hex_verts.begin() + 8 * h + 4,
                     mesh.hex_verts.begin() + 8 * h + 4);
  }
  const CheckReport r = check_mesh(mesh);
  const CheckFinding& f = finding(r, "inverted_hex");
  CHECK(f.count == 25);
  CHECK(f.ids.size() == kMaxFindingIds);
  CHECK(r.inverted_hexes == 25);
}
