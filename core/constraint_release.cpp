#include "core/constraint_release.h"

#include <algorithm>

#include "core/mesh_topology.h"
#include "core/quality_metrics.h"

namespace hexcut {
namespace {

// Drops every patch after the first of each cutter; true when one was dropped.
bool keep_one_patch_per_cutter(NodeConstraint& c, const ProjectionSurfaces& projection) {
  NodeConstraint kept;
  kept.planes = c.planes;
  for (int i = 0; i < c.num_surfaces; ++i) {
    bool cutter_held = false;
    for (int j = 0; j < kept.num_surfaces; ++j)
      cutter_held |= projection.cutter_of(kept.surfaces[j]) == projection.cutter_of(c.surfaces[i]);
    if (!cutter_held) kept.add_surface(c.surfaces[i]);
  }
  if (kept.num_surfaces == c.num_surfaces) return false;
  c = kept;
  return true;
}

}  // namespace

std::vector<int32_t> nodes_near_bad_hexes(const HexMesh& mesh, int rings) {
  std::vector<uint8_t> near_bad(mesh.num_nodes(), 0);
  bool any = false;
  for (int32_t h = 0; h < mesh.num_hexes(); ++h) {
    const HexValidity v = hex_validity(mesh.corners(h));
    if (!v.degenerate && !v.inverted) continue;
    any = true;
    for (int k = 0; k < 8; ++k) near_bad[mesh.hex(h)[k]] = 1;
  }
  if (!any) return {};
  const NodeHexes node_hexes = build_node_hexes(mesh);
  std::vector<uint8_t> grown(near_bad);
  for (int ring = 0; ring < rings; ++ring) {
    for (int32_t n = 0; n < mesh.num_nodes(); ++n) {
      if (!near_bad[n]) continue;
      for (const int32_t* h = node_hexes.begin(n); h != node_hexes.end(n); ++h)
        for (int k = 0; k < 8; ++k) grown[mesh.hex(*h)[k]] = 1;
    }
    near_bad = grown;
  }
  std::vector<int32_t> nodes;
  for (int32_t n = 0; n < mesh.num_nodes(); ++n)
    if (near_bad[n]) nodes.push_back(n);
  return nodes;
}

int64_t release_creases(const std::vector<int32_t>& nodes, const ProjectionSurfaces& projection,
                        std::vector<NodeConstraint>& constraints) {
  int64_t released = 0;
  for (int32_t n : nodes)
    if (keep_one_patch_per_cutter(constraints[n], projection)) ++released;
  return released;
}

std::vector<ReleasedNode> release_surfaces(const std::vector<int32_t>& nodes,
                                           std::vector<NodeConstraint>& constraints) {
  std::vector<ReleasedNode> released;
  for (int32_t n : nodes) {
    NodeConstraint& c = constraints[n];
    if (!c.on_surface()) continue;
    released.push_back({n, c});
    NodeConstraint box_faces_only;
    box_faces_only.planes = c.planes;
    c = box_faces_only;
  }
  return released;
}

double greatest_departure(const HexMesh& mesh, const std::vector<ReleasedNode>& released,
                          const ProjectionSurfaces& projection) {
  double greatest = 0;
  for (const ReleasedNode& r : released) {
    const Vec3 p = mesh.node(r.node);
    double nearest = INFINITY;
    for (int i = 0; i < r.held.num_surfaces; ++i)
      nearest = std::min(nearest, projection.patches()[r.held.surfaces[i]].closest(p).distance);
    greatest = std::max(greatest, nearest);
  }
  return greatest;
}

}  // namespace hexcut
