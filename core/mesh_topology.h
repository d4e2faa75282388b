// Topology of a HexMesh, built on demand: quad faces, boundary quads, node→hex adjacency,
// unique edges, duplicate hexes. Everything is sort/bucket based (counting sort by smallest
// node id, then a small sort per bucket), so it scales to millions of hexes without per-element
// allocation. Faces or hexes with a node id out of [0, num_nodes) are skipped.
#pragma once

#include <array>
#include <cstdint>
#include <functional>
#include <vector>

#include "core/hex_mesh.h"

namespace hexcut {

// All 8 node ids of the hex are in [0, num_nodes).
bool hex_nodes_in_range(const HexMesh& mesh, int32_t hex);

// The nodes of face `local_face` (kHexFaces) of `hex`, outward (counter-clockwise from outside).
std::array<int32_t, 4> hex_face_nodes(const HexMesh& mesh, int32_t hex, int local_face);

// kWhole: faces are matched across the whole mesh. kPerRegion: only hexes of the same region
// (hex_region) share a face; a face between two regions is a boundary face of each.
enum class FaceScope { kWhole, kPerRegion };

struct QuadFace {
  std::array<int32_t, 4> nodes;  // as seen from hex[0], outward
  int32_t hex[2];                // hex[1] = -1 for a boundary face; hex[0] < hex[1] otherwise
  int8_t local_face[2];          // kHexFaces index in each hex (-1 with hex[1] = -1)
  bool boundary() const { return hex[1] < 0; }
};

// A face (key: its sorted node ids) used by more than two hexes.
struct OverusedFace {
  std::array<int32_t, 4> nodes;  // sorted
  std::vector<int32_t> hexes;    // every hex using it, ascending
};

// The faces of the mesh one at a time (without holding them all), ordered by their smallest
// node id, then by key (deterministic for a given mesh): `face` for each face used by one or
// two hexes, `overused` for each of the others.
void visit_faces(const HexMesh& mesh, FaceScope scope,
                 const std::function<void(const QuadFace&)>& face,
                 const std::function<void(OverusedFace&&)>& overused);

// Outward boundary quads, 4 node ids each, with the hex and local face each came from.
struct BoundaryQuads {
  std::vector<int32_t> nodes;       // 4 per quad: nodes[4*q + k]
  std::vector<int32_t> hexes;       // one per quad
  std::vector<int8_t> local_faces;  // one per quad
  int32_t size() const { return static_cast<int32_t>(hexes.size()); }
  void add(const QuadFace& boundary_face);
};

BoundaryQuads boundary_quads(const HexMesh& mesh, FaceScope scope = FaceScope::kWhole);

// Node→hex adjacency in CSR form: the hexes of node n are hexes[offsets[n] .. offsets[n+1]),
// ascending, each hex once even where it repeats a node id.
struct NodeHexes {
  std::vector<int32_t> offsets;  // num_nodes + 1
  std::vector<int32_t> hexes;
  int32_t count(int32_t node) const { return offsets[node + 1] - offsets[node]; }
  const int32_t* begin(int32_t node) const { return hexes.data() + offsets[node]; }
  const int32_t* end(int32_t node) const { return hexes.data() + offsets[node + 1]; }
};

// With `of_nodes` (a flag per node), only the flagged nodes' hexes are listed: the others have
// none.
NodeHexes build_node_hexes(const HexMesh& mesh, const std::vector<uint8_t>* of_nodes = nullptr);

// Every hex edge once: 2 node ids per edge (smaller first), ordered by (first, second).
std::vector<int32_t> unique_edges(const HexMesh& mesh);

// Hexes using the same set of 8 node ids as a hex of smaller id, ascending.
std::vector<int32_t> duplicate_hexes(const HexMesh& mesh);

}  // namespace hexcut
