#include <algorithm>
#include <catch2/catch.hpp>
#include <numeric>

#include "core/grid.h"
#include "core/mesh_topology.h"

using namespace hexcut;

namespace {

HexMesh grid(int n) {
  auto spec = grid_spec(Box{Vec3(0, 0, 0), Vec3(n, n, n)}, n, n, n);
  REQUIRE(spec.ok());
  return make_grid_mesh(spec.value());
}

Vec3 centroid(const HexMesh& mesh, int32_t h) {
  Vec3 c = Vec3::Zero();
  for (int k = 0; k < 8; ++k) c += mesh.node(mesh.hex(h)[k]);
  return c / 8;
}

// Newell normal of a quad.
Vec3 quad_normal(const HexMesh& mesh, const std::array<int32_t, 4>& q) {
  const Vec3 a = mesh.node(q[0]), b = mesh.node(q[1]), c = mesh.node(q[2]), d = mesh.node(q[3]);
  return (c - a).cross(d - b);
}

// Every face visit_faces gives, in its order.
struct Faces {
  std::vector<QuadFace> faces;         // used by one or two hexes
  std::vector<OverusedFace> overused;  // not in `faces`
  int64_t num_boundary() const {
    return std::count_if(faces.begin(), faces.end(),
                         [](const QuadFace& f) { return f.boundary(); });
  }
};

Faces build_faces(const HexMesh& mesh, FaceScope scope = FaceScope::kWhole) {
  Faces out;
  visit_faces(
      mesh, scope, [&](const QuadFace& f) { out.faces.push_back(f); },
      [&](OverusedFace&& o) { out.overused.push_back(std::move(o)); });
  return out;
}

}  // namespace

TEST_CASE("topology: faces of a 3x3x3 grid") {
  const HexMesh mesh = grid(3);
  const Faces faces = build_faces(mesh);
  CHECK(faces.overused.empty());
  // 3 directions x 2 interior planes x 9 faces interior; 6 sides x 9 faces on the boundary.
  CHECK(faces.faces.size() == 108);
  CHECK(faces.num_boundary() == 54);
  for (const QuadFace& f : faces.faces) {
    CHECK(f.nodes == hex_face_nodes(mesh, f.hex[0], f.local_face[0]));
    const Vec3 centre = (mesh.node(f.nodes[0]) + mesh.node(f.nodes[2])) / 2;
    // Outward from hex[0]: the normal points away from its centroid.
    CHECK(quad_normal(mesh, f.nodes).dot(centre - centroid(mesh, f.hex[0])) > 0);
    if (f.boundary()) {
      CHECK(f.local_face[1] == -1);
    } else {
      CHECK(f.hex[0] < f.hex[1]);
      CHECK(quad_normal(mesh, f.nodes).dot(centroid(mesh, f.hex[1]) - centre) > 0);
    }
  }
}

TEST_CASE("topology: boundary quads face outward") {
  const HexMesh mesh = grid(3);
  const BoundaryQuads b = boundary_quads(mesh);
  REQUIRE(b.size() == 54);
  REQUIRE(b.nodes.size() == 4 * 54);
  const Vec3 middle(1.5, 1.5, 1.5);
  double area = 0;
  for (int32_t q = 0; q < b.size(); ++q) {
    const std::array<int32_t, 4> quad = {b.nodes[4 * q], b.nodes[4 * q + 1], b.nodes[4 * q + 2],
                                         b.nodes[4 * q + 3]};
    CHECK(quad == hex_face_nodes(mesh, b.hexes[q], b.local_faces[q]));
    const Vec3 n = quad_normal(mesh, quad);
    CHECK(n.dot(mesh.node(quad[0]) - middle) > 0);
    area += n.norm() / 2;
  }
  CHECK(area == Approx(6 * 9));
}

TEST_CASE("topology: per-region faces split at region interfaces") {
  HexMesh mesh = grid(3);
  // The bottom layer of cells (k = 0, the first 9 hexes) is region 1.
  for (int32_t h = 0; h < 9; ++h) mesh.hex_region[h] = 1;
  const Faces whole = build_faces(mesh, FaceScope::kWhole);
  const Faces per_region = build_faces(mesh, FaceScope::kPerRegion);
  CHECK(whole.num_boundary() == 54);
  // The 9 interface faces become a boundary face of each side.
  CHECK(per_region.num_boundary() == 54 + 18);
  CHECK(per_region.faces.size() == 108 + 9);
  const BoundaryQuads b = boundary_quads(mesh, FaceScope::kPerRegion);
  int interface_quads = 0;
  for (int32_t q = 0; q < b.size(); ++q) {
    bool flat_at_1 = true;
    for (int k = 0; k < 4; ++k) flat_at_1 &= mesh.node(b.nodes[4 * q + k]).z() == 1.0;
    interface_quads += flat_at_1;
  }
  CHECK(interface_quads == 18);
}

TEST_CASE("topology: a face in three hexes is overused, not a face") {
  HexMesh mesh;
  for (int i = 0; i < 4; ++i) mesh.add_node(Vec3(i & 1, (i >> 1) & 1, 0));  // shared face
  auto top = [&](double z) {
    const int32_t base = mesh.num_nodes();
    mesh.add_node(Vec3(0, 0, z));
    mesh.add_node(Vec3(1, 0, z));
    mesh.add_node(Vec3(0, 1, z));
    mesh.add_node(Vec3(1, 1, z));
    return base;
  };
  // Face nodes (VTK order around the square): 0 (0,0) 1 (1,0) 3 (1,1) 2 (0,1).
  for (double z : {1.0, 2.0, -1.0}) {
    const int32_t t = top(z);
    std::array<int32_t, 8> h = {0, 1, 3, 2, t, t + 1, t + 3, t + 2};
    if (z < 0) h = {t, t + 1, t + 3, t + 2, 0, 1, 3, 2};
    mesh.hex_verts.insert(mesh.hex_verts.end(), h.begin(), h.end());
    mesh.hex_region.push_back(0);
  }
  const Faces faces = build_faces(mesh);
  REQUIRE(faces.overused.size() == 1);
  CHECK(faces.overused[0].nodes == std::array<int32_t, 4>{0, 1, 2, 3});
  CHECK(faces.overused[0].hexes == std::vector<int32_t>{0, 1, 2});
  CHECK(faces.faces.size() == 15);  // the other 5 faces of each hex, all boundary
  CHECK(faces.num_boundary() == 15);
}

TEST_CASE("topology: node-hex adjacency") {
  const HexMesh mesh = grid(3);
  const NodeHexes nh = build_node_hexes(mesh);
  REQUIRE(nh.offsets.size() == size_t(mesh.num_nodes()) + 1);
  CHECK(nh.hexes.size() == 27 * 8);
  CHECK(nh.count(0) == 1);  // a corner of the block
  CHECK(nh.count(mesh.num_nodes() - 1) == 1);
  const int32_t centre_node = 1 + 4 * (1 + 4 * 1);  // node (1,1,1)
  CHECK(nh.count(centre_node) == 8);
  for (int32_t n = 0; n < mesh.num_nodes(); ++n) {
    CHECK(std::is_sorted(nh.begin(n), nh.end(n)));
    for (const int32_t* h = nh.begin(n); h != nh.end(n); ++h) {
      const int32_t* v = mesh.hex(*h);
      CHECK(std::find(v, v + 8, n) != v + 8);
    }
  }
  // A hex repeating a node id is listed once for it; out-of-range ids are skipped.
  HexMesh odd = grid(1);
  odd.hex_verts[1] = odd.hex_verts[0];
  odd.hex_verts[7] = 99;
  const NodeHexes o = build_node_hexes(odd);
  CHECK(o.count(0) == 1);
  CHECK(o.hexes.size() == 6);
}

TEST_CASE("topology: node-hex adjacency of some nodes") {
  const HexMesh mesh = grid(3);
  const NodeHexes all = build_node_hexes(mesh);
  std::vector<uint8_t> wanted(mesh.num_nodes(), 0);
  const int32_t centre_node = 1 + 4 * (1 + 4 * 1), corner_node = 0;
  wanted[centre_node] = wanted[corner_node] = 1;
  const NodeHexes some = build_node_hexes(mesh, &wanted);
  REQUIRE(some.offsets.size() == size_t(mesh.num_nodes()) + 1);
  CHECK(some.hexes.size() == 8 + 1);
  for (int32_t n = 0; n < mesh.num_nodes(); ++n) {
    if (!wanted[n]) {
      CHECK(some.count(n) == 0);
      continue;
    }
    CHECK(std::vector<int32_t>(some.begin(n), some.end(n)) ==
          std::vector<int32_t>(all.begin(n), all.end(n)));
  }
}

TEST_CASE("topology: unique edges and duplicate hexes") {
  const HexMesh mesh = grid(3);
  const std::vector<int32_t> edges = unique_edges(mesh);
  // 3 directions x 3 cells x 4 x 4 grid lines.
  CHECK(edges.size() == 2 * 144);
  for (size_t e = 0; e < edges.size(); e += 2) {
    CHECK(edges[e] < edges[e + 1]);
    CHECK((mesh.node(edges[e]) - mesh.node(edges[e + 1])).norm() == Approx(1));
    if (e > 0) {
      CHECK(std::make_pair(edges[e - 2], edges[e - 1]) < std::make_pair(edges[e], edges[e + 1]));
    }
  }
  CHECK(duplicate_hexes(mesh).empty());

  HexMesh dup = grid(2);
  // Hex 3 again, and hex 5 with its nodes in another (inverted) order.
  std::array<int32_t, 8> h3, h5;
  std::copy(dup.hex(3), dup.hex(3) + 8, h3.begin());
  std::copy(dup.hex(5), dup.hex(5) + 8, h5.begin());
  std::reverse(h5.begin(), h5.end());
  dup.hex_verts.insert(dup.hex_verts.end(), h3.begin(), h3.end());
  dup.hex_verts.insert(dup.hex_verts.end(), h5.begin(), h5.end());
  dup.hex_region.insert(dup.hex_region.end(), {0, 0});
  CHECK(duplicate_hexes(dup) == std::vector<int32_t>{8, 9});
}
