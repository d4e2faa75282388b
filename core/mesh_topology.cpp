#include "core/mesh_topology.h"

#include <algorithm>

#include "core/node_set_groups.h"

namespace hexcut {
namespace {

bool in_range(const HexMesh& mesh, int32_t node) { return node >= 0 && node < mesh.num_nodes(); }

}  // namespace

bool hex_nodes_in_range(const HexMesh& mesh, int32_t hex) {
  const int32_t* v = mesh.hex(hex);
  return std::all_of(v, v + 8, [&](int32_t n) { return in_range(mesh, n); });
}

std::array<int32_t, 4> hex_face_nodes(const HexMesh& mesh, int32_t hex, int local_face) {
  const int32_t* v = mesh.hex(hex);
  const int* f = kHexFaces[local_face];
  return {v[f[0]], v[f[1]], v[f[2]], v[f[3]]};
}

void visit_faces(const HexMesh& mesh, FaceScope scope,
                 const std::function<void(const QuadFace&)>& face,
                 const std::function<void(OverusedFace&&)>& overused) {
  const bool per_region =
      scope == FaceScope::kPerRegion && mesh.hex_region.size() == size_t(mesh.num_hexes());
  // Item = 6 * hex + local face.
  auto key = [&](int32_t item, std::array<int32_t, 4>& ids, int32_t& tag) {
    const int32_t h = item / 6;
    ids = hex_face_nodes(mesh, h, item % 6);
    tag = per_region ? mesh.hex_region[h] : 0;
    return std::all_of(ids.begin(), ids.end(), [&](int32_t n) { return in_range(mesh, n); });
  };
  group_by_node_set<4>(mesh.num_nodes(), int64_t{6} * mesh.num_hexes(), key,
                       [&](const KeyedItem<4>* first, const KeyedItem<4>* last) {
                         const auto n = last - first;
                         if (n > 2) {
                           OverusedFace o;
                           o.nodes = first->ids;
                           for (auto* e = first; e != last; ++e) o.hexes.push_back(e->item / 6);
                           overused(std::move(o));
                           return;
                         }
                         QuadFace f;
                         f.nodes = hex_face_nodes(mesh, first->item / 6, first->item % 6);
                         f.hex[0] = first->item / 6;
                         f.local_face[0] = static_cast<int8_t>(first->item % 6);
                         f.hex[1] = n == 2 ? first[1].item / 6 : -1;
                         f.local_face[1] = static_cast<int8_t>(n == 2 ? first[1].item % 6 : -1);
                         face(f);
                       });
}

void BoundaryQuads::add(const QuadFace& f) {
  nodes.insert(nodes.end(), f.nodes.begin(), f.nodes.end());
  hexes.push_back(f.hex[0]);
  local_faces.push_back(f.local_face[0]);
}

BoundaryQuads boundary_quads(const HexMesh& mesh, FaceScope scope) {
  BoundaryQuads out;
  visit_faces(
      mesh, scope,
      [&](const QuadFace& f) {
        if (f.boundary()) out.add(f);
      },
      [](OverusedFace&&) {});
  return out;
}

NodeHexes build_node_hexes(const HexMesh& mesh, const std::vector<uint8_t>* of_nodes) {
  // Item = 8 * hex + corner; a corner repeating an earlier corner's node is left out.
  auto node_of = [&](int64_t item) {
    const int32_t* v = mesh.hex(static_cast<int32_t>(item / 8));
    const int c = static_cast<int>(item % 8);
    if (!in_range(mesh, v[c]) || (of_nodes && !(*of_nodes)[v[c]]) ||
        std::find(v, v + c, v[c]) != v + c)
      return int32_t{-1};
    return v[c];
  };
  NodeHexes out;
  bucket_sort(mesh.num_nodes(), int64_t{8} * mesh.num_hexes(), node_of, out.offsets, out.hexes);
  for (int32_t& item : out.hexes) item /= 8;
  return out;
}

std::vector<int32_t> unique_edges(const HexMesh& mesh) {
  // Item = 12 * hex + local edge.
  auto key = [&](int32_t item, std::array<int32_t, 2>& ids, int32_t& tag) {
    const int32_t* v = mesh.hex(item / 12);
    const int* e = kHexEdges[item % 12];
    ids = {v[e[0]], v[e[1]]};
    tag = 0;
    return in_range(mesh, ids[0]) && in_range(mesh, ids[1]);
  };
  std::vector<int32_t> out;
  group_by_node_set<2>(mesh.num_nodes(), int64_t{12} * mesh.num_hexes(), key,
                       [&](const KeyedItem<2>* first, const KeyedItem<2>*) {
                         out.insert(out.end(), first->ids.begin(), first->ids.end());
                       });
  return out;
}

std::vector<int32_t> duplicate_hexes(const HexMesh& mesh) {
  auto key = [&](int32_t h, std::array<int32_t, 8>& ids, int32_t& tag) {
    std::copy(mesh.hex(h), mesh.hex(h) + 8, ids.begin());
    tag = 0;
    return hex_nodes_in_range(mesh, h);
  };
  std::vector<int32_t> out;
  group_by_node_set<8>(mesh.num_nodes(), mesh.num_hexes(), key,
                       [&](const KeyedItem<8>* first, const KeyedItem<8>* last) {
                         for (auto* e = first + 1; e < last; ++e) out.push_back(e->item);
                       });
  std::sort(out.begin(), out.end());
  return out;
}

}  // namespace hexcut
