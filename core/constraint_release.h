// Where the smoothed mesh keeps inverted or degenerate hexes, the nodes around them let go of
// what holds them, and the mesh is smoothed again: first of the creases they follow (tight
// staircases, cells the labelling keeps across a concave crease: the edge is rounded off
// there, as without crease capture), then, where hexes are still bad, of the cutting surfaces
// themselves (the mesh leaves the surface there, by a measured distance, rather than be
// invalid).
#pragma once

#include <cstdint>
#include <vector>

#include "core/hex_mesh.h"
#include "core/node_constraint.h"
#include "core/projection_surfaces.h"

namespace hexcut {

// The nodes of the inverted or degenerate hexes of `mesh` and of the hexes within `rings` node
// rings of them, in increasing order (none when every hex is valid).
std::vector<int32_t> nodes_near_bad_hexes(const HexMesh& mesh, int rings);

// Each of `nodes` held on a crease (on two or three patches of one cutter) keeps only the first
// of those patches. Returns how many nodes let go.
int64_t release_creases(const std::vector<int32_t>& nodes, const ProjectionSurfaces& projection,
                        std::vector<NodeConstraint>& constraints);

struct ReleasedNode {
  int32_t node;
  NodeConstraint held;  // before it let go
};

// Each of `nodes` held on cutting surfaces lets go of them (it keeps its box faces).
std::vector<ReleasedNode> release_surfaces(const std::vector<int32_t>& nodes,
                                           std::vector<NodeConstraint>& constraints);

// The greatest distance of a released node from the nearest surface that held it.
double greatest_departure(const HexMesh& mesh, const std::vector<ReleasedNode>& released,
                          const ProjectionSurfaces& projection);

}  // namespace hexcut
