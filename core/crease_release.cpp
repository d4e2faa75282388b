#include "core/crease_release.h"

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

int64_t release_creases_near_bad_hexes(const HexMesh& mesh, const ProjectionSurfaces& projection,
                                       std::vector<NodeConstraint>& constraints) {
  std::vector<uint8_t> near_bad(mesh.num_nodes(), 0);
  for (int32_t h = 0; h < mesh.num_hexes(); ++h) {
    const HexValidity v = hex_validity(mesh.corners(h));
    if (!v.degenerate && !v.inverted) continue;
    for (int k = 0; k < 8; ++k) near_bad[mesh.hex(h)[k]] = 1;
  }
  const NodeHexes node_hexes = build_node_hexes(mesh);
  std::vector<uint8_t> release(near_bad);
  for (int ring = 0; ring < 2; ++ring) {
    for (int32_t n = 0; n < mesh.num_nodes(); ++n) {
      if (!near_bad[n]) continue;
      for (const int32_t* h = node_hexes.begin(n); h != node_hexes.end(n); ++h)
        for (int k = 0; k < 8; ++k) release[mesh.hex(*h)[k]] = 1;
    }
    near_bad = release;
  }
  int64_t released = 0;
  for (int32_t n = 0; n < mesh.num_nodes(); ++n)
    if (release[n] && keep_one_patch_per_cutter(constraints[n], projection)) ++released;
  return released;
}

}  // namespace hexcut
