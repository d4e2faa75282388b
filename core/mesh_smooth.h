// Smoothing of the fitted mesh near the cutting surfaces: a guarded Laplacian; Newton sweeps
// on a frame energy (inverse mean ratio, regularised so that it untangles inverted hexes, see
// core/frame_energy.h); then a pattern search that raises the worst scaled Jacobian and shape
// around each poor node, one on the two nodes of each edge of the poorest hexes, and last a
// joint ascent of the nodes around each poor hex on a soft minimum of its neighbourhood's
// frame values (where single nodes and edges stall on plateaus of equally poor hexes). Nodes keep
// their constraints: surface nodes slide on their surface, feature-curve nodes on their curve, box
// nodes on the box (a node on a union of cutters changes surface where it slid inside the other
// cutter).
#pragma once

#include <cstdint>
#include <vector>

#include "core/cut.h"
#include "core/hex_mesh.h"
#include "core/node_constraint.h"
#include "core/projection_surfaces.h"
#include "core/surface_query.h"
#include "core/union_boundary.h"

namespace hexcut {

struct SmoothOptions {
  int32_t laplacian_iterations = 20;
  int32_t newton_sweeps = 8;
  int32_t optimize_passes = 6;        // compass search passes
  int32_t band_layers = 5;            // hex layers around the surface nodes that may move
  double laplacian_floor = 0.5;       // a Laplacian move may lower a hex's quality down to this
  double newton_skip_quality = 0.95;  // nodes whose hexes are all this good are not Newton-moved
  double over_relaxation = 1.5;       // factor on the Newton step
  bool lengthen_newton_steps = true;  // a Newton step taken in full grows while the energy falls
  double redo_below = 0.5;  // ... and a result with a hex below this is redone with plain steps
  bool retry_other_sweeps = true;     // ... and one that both leave tangled with other sweep counts
  double reprojection_floor = 0.3;    // a node moved onto its surface may lower a hex to this
  double target_quality = 0.8;        // the compass search optimises nodes of hexes below this
  int32_t edge_passes = 3;            // passes of joint moves of the two nodes of an edge
  double edge_target_quality = 0.65;  // ... of the edges of hexes below this
  int32_t patch_passes = 3;           // passes of joint moves of the nodes around a poor hex
  double patch_target_quality = 0.7;  // ... of the hexes below this
  int threads = 1;  // of the sweeps (core/parallel.h); the result is the same for any count
};

struct SmoothStats {
  int64_t band_nodes = 0;
  int64_t optimised_nodes = 0;
  int64_t passes = 0;  // how many smoothings from the fitted mesh were run (see smooth_mesh)
  // The least quality of the hexes around the band in the result kept (see
  // core/smooth_quality.h): the lower of scaled Jacobian and shape, cubed.
  double worst_quality = INFINITY;
};

// `constraints` change where a node that slid inside another cutter of its union is put on
// the union's boundary (`unions`). Lengthened Newton steps are faster and better on average,
// but the smoother's path is sensitive to small changes: at a fragile spot (a sharp fold of a
// cutter within a cell) either path can end in a poor optimum or a tangle that the later
// searches cannot undo, so a result with a hex below `redo_below` (or an inverted one) is
// redone from the start with plain steps, and where both leave an inverted or degenerate hex
// (and `retry_other_sweeps`), with each of other_sweep_counts() in turn (until one leaves none
// below `redo_below`): the elephant at 160 cells is left tangled by 20 sweeps either way, not by
// 10, 15 or 30. The best result by the worst hex is kept.
SmoothStats smooth_mesh(HexMesh& mesh, std::vector<NodeConstraint>& constraints,
                        const ProjectionSurfaces& projection, const UnionBoundary& unions,
                        const Box& box, const SmoothOptions& options, const ProgressFn& progress);

// The Laplacian sweep counts to try where `sweeps` left a tangle: 1.5 times as many, then half
// (those of at least 1).
std::vector<int32_t> other_sweep_counts(int32_t sweeps);

// Moves each of `nodes` towards the nearest point of its constraint, in rounds of steps, as far
// as the hexes around it stay above the reprojection floor (or their quality, if lower): nodes
// that let go of their surface to untangle hexes come back as close as those hexes allow.
void pull_onto_constraints(HexMesh& mesh, std::vector<NodeConstraint>& constraints,
                           const ProjectionSurfaces& projection, const Box& box,
                           const std::vector<int32_t>& nodes, const SmoothOptions& options);

}  // namespace hexcut
