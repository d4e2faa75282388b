// From the labelled grid to the fitted hex mesh: the nodes of the faces between differently
// labelled cells move onto the cutting surfaces, each kept region gets a buffer layer of hexes
// along those faces (pillowing, Mitchell & Tautges 1995), and the cells not kept are dropped.
#pragma once

#include <cstdint>
#include <functional>
#include <vector>

#include "core/cell_labels.h"
#include "core/cut.h"
#include "core/grid.h"
#include "core/grid_field.h"
#include "core/hex_mesh.h"
#include "core/node_constraint.h"
#include "core/projection_surfaces.h"
#include "core/surface_query.h"
#include "core/union_boundary.h"

namespace hexcut {

struct FitOptions {
  Keep keep = Keep::kOutside;
  bool buffer = true;
  // Thickness of the buffer layer in cell sizes (below half a cell so layers never cross).
  double buffer_thickness = 0.3;
  // A buffer sheet per cutter where cutters cross clearly (core/buffer_layers.h).
  bool sheet_per_crossing_cutter = true;
};

struct FittedMesh {
  HexMesh mesh;                             // hex_region = cell code
  std::vector<NodeConstraint> constraints;  // per node of `mesh`; surfaces are patches
  int64_t moved_nodes = 0;
  int64_t buffer_hexes = 0;
  int64_t removed_hexes = 0;
  bool crossing_sheets = false;  // some cutters got a buffer sheet of their own
};

// `unions` puts nodes of one closed cutter inside another of their union onto its boundary.
// `moves_done` is called once the nodes have moved, before the buffer layer goes in (the two
// stages are timed apart).
FittedMesh fit_mesh(const GridSpec& grid, const CellLabels& labels,
                    const std::vector<GridField>& fields, const std::vector<SideField>& sides,
                    const UnionBoundary& unions, const ProjectionSurfaces& projection,
                    const FitOptions& options, const std::function<void()>& moves_done);

// Removes the hexes of the regions that `keep` does not keep, their buffer hexes with them,
// and the nodes that only they used; updates the counts.
void remove_unkept_hexes(FittedMesh& fitted, Keep keep);

}  // namespace hexcut
