// Where the fitted mesh cannot follow a crease with valid hexes (tight staircases, cells
// the labelling keeps across a concave crease), the nodes there let go of it: the edge is
// rounded off locally, as without crease capture, and the mesh is smoothed again.
#pragma once

#include <cstdint>
#include <vector>

#include "core/hex_mesh.h"
#include "core/node_constraint.h"
#include "core/projection_surfaces.h"

namespace hexcut {

// Every node of the inverted or degenerate hexes of `mesh`, and of the hexes within two node
// rings of them, that is held on a crease (on two or three patches of one cutter) keeps only the
// first of those patches. Returns how many nodes let go.
int64_t release_creases_near_bad_hexes(const HexMesh& mesh, const ProjectionSurfaces& projection,
                                       std::vector<NodeConstraint>& constraints);

}  // namespace hexcut
