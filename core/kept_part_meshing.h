// Meshing the part kept by a cut: the grid's cells labelled, fitted to the cutters and
// smoothed, bad hexes released; the ways it may be meshed (alone, or with the other side while
// smoothing) and meshing it again where the smoother left it poor (see cut() in core/cut.cpp).
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "core/cell_labels.h"
#include "core/cut.h"
#include "core/fit_mesh.h"
#include "core/grid.h"
#include "core/grid_field.h"
#include "core/projection_surfaces.h"
#include "core/stage_clock.h"
#include "core/union_boundary.h"

namespace hexcut {

// A hex whose scaled Jacobian or shape is below this is nearly flat (see mesh_again_if_poor).
inline constexpr double kNearlyFlat = 0.1;
// A part whose worst scaled Jacobian stays below this is meshed again another way.
inline constexpr double kMeshAgainBelow = 0.2;

// The kept part as one meshing left it.
struct KeptPart {
  FittedMesh fitted;  // the hexes kept, smoothed
  CutStats stats;
  std::vector<std::string> warnings;
  bool had_bad_hexes = false;  // after the smoothing, before the releases (either side)
  bool nearly_flat = false;    // the smoothing left a hex below kNearlyFlat (either side)
  // Where the cell labels stay non-manifold, so does the boundary of a kept region: no
  // smoothing, release or other sweep count makes such a part valid (the labels are the same).
  bool can_be_valid() const { return stats.nonmanifold_vertices == 0; }
};

// What every meshing of the kept part works from.
struct MeshingInputs {
  const GridSpec& grid;
  const std::vector<SideField>& sides;
  const std::vector<SurfaceQuery>& cutters;  // of the fields, per cutter
  const UnionBoundary& unions;
  const ProjectionSurfaces& projection;
  const CutOptions& options;
  const ProgressFn& report;
  const bool& cancelled;
  StageClock& clock;
};

// The kept part meshed alone and, where that is poor and `may_try_other_way`, with the other
// side while smoothing too (see cut()): the better of the two by the worst hex. Uses up
// `fields`; adds the ways tried to `meshings`.
KeptPart mesh_best_way(const MeshingInputs& in, bool may_try_other_way,
                       std::vector<GridField>& fields, const CutResult& so_far, int64_t& meshings);

// The smoother's path is fragile where a cut is hard: a mesh it leaves invalid, or with flat
// hexes that only their nodes let go of the surface could mend, is often better with another
// number of Laplacian sweeps (the two cylinders at 19 cells with a notch that the cell labels
// then cut along their curve: kept whole INVALID with 20, valid with 5, 10, 15, 25, 30 or 40,
// 0.40 at 30; their inside 0.048 with 20, 0.41 with 30), and so is a valid one with a nearly
// flat hex (the wavy sheet through the sphere at 24 cells, both sides kept: 0.001 with 20,
// 0.167 with 10, where a few nodes let go of the surface by up to 0.25 cells). Such a
// `kept` part is meshed again, its cutters classified anew (their fields are gone once
// fitted), with 1.5 times the sweeps, then half, until one is above kMeshAgainBelow; the best
// by the worst hex is kept, with a warning that gives each result. False when cancelled.
bool mesh_again_if_poor(const MeshingInputs& in, bool may_try_other_way,
                        const std::function<std::vector<GridField>()>& classify,
                        const CutResult& so_far, KeptPart& kept, int64_t& meshings);

// A buffer sheet per crossing cutter (core/buffer_layers.h) lifts the minima where cutters
// cross, but where they cross near a third (the wavy sheet through the two cylinders at 16
// cells, by their curve: 0.006 with every sweep count, 0.33 with one sheet per region) or at a
// shallow angle, a `kept` part meshed so (`crossing_sheets`) can be below kMeshAgainBelow: it
// is then meshed again with one sheet per region, as mesh_best_way and mesh_again_if_poor
// would mesh it, and the better by the worst hex is kept, with a warning that gives both.
// False when cancelled.
bool mesh_with_one_sheet_if_poor(const MeshingInputs& in, bool may_try_other_way,
                                 const std::function<std::vector<GridField>()>& classify,
                                 const CutResult& so_far, KeptPart& kept, int64_t& meshings);

// Crease capture's angle where a part is meshed again with it (see mesh_with_creases_if_invalid).
inline constexpr double kFallbackCreaseDegrees = 35;

// Without crease capture, the nodes near a sharp corner or edge of a cutter all project onto it
// and can pinch hexes flat there beyond what any smoothing mends (15 of 1062 cuts of turned
// cubes, a tetrahedron and an octahedron were INVALID after every way above; with crease
// capture all 15 are valid, min scaled Jacobian 0.32-0.47). A `kept` part that is still
// invalid, cut from `surfaces` with an edge in the box sharper than kFallbackCreaseDegrees, is
// meshed again with crease capture at that angle; kept if valid, with a warning that says so.
// False when cancelled.
bool mesh_with_creases_if_invalid(const MeshingInputs& in, const std::vector<TriSurface>& surfaces,
                                  const std::function<std::vector<GridField>()>& classify,
                                  const CutResult& so_far, KeptPart& kept, int64_t& meshings);

}  // namespace hexcut
