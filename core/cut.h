// The mesh-cutting pipeline: one function that the CLI, the JS API and the web page all call.
#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "core/hex_mesh.h"
#include "core/mesh_check.h"
#include "core/quality.h"
#include "core/status.h"
#include "core/tri_surface.h"
#include "core/vec.h"
#include "core/vtk_io.h"

namespace hexcut {

enum class Keep { kOutside, kInside, kAll };

struct CutOptions {
  std::optional<Box> box;          // default: the cutters' bounding box plus `margin_cells`
  double margin_cells = 2.0;       // margin around the cutters' bounding box, in cells
  int64_t cells = 40;              // cells along the longest side of the box
  Keep keep = Keep::kOutside;      // which side of the cutters is meshed
  bool buffer = true;              // insert the buffer (pillow) layer on both sides of the surfaces
  int32_t smooth_iterations = 20;  // Laplacian sweeps; 0 turns smoothing off
  // Edges of a cutter whose faces turn by more than this are sharp features (creases) that
  // mesh edges follow. 180 (the default) keeps none. Where the mesh cannot follow a crease with
  // valid hexes, the nodes there let go of it (a warning says how many). At 35 degrees the
  // flange's edges at 40 cells keep the volume within 0.2 % (0.85 % short without) but its
  // min scaled Jacobian is 0.32 (0.48 without).
  double crease_degrees = 180.0;
  // Where cutters of different sides cross at 15 degrees or more, a buffer sheet per cutter
  // (core/buffer_layers.h); a part that is left poor so is meshed again without.
  bool sheet_per_crossing_cutter = true;
  // A cut whose estimated memory exceeds this is refused before anything is allocated.
  double memory_limit_bytes = 8e9;
  // Threads of the smoothing sweeps, the check and the quality evaluation (parallel.h; 1 in
  // WebAssembly whatever this says). The result is the same for any count.
  int32_t threads = 1;
};

// Called between and during stages with the stage name and the fraction done (0..1).
// Returning false cancels the cut, which then returns an error "cancelled".
using ProgressFn = std::function<bool(const std::string& stage, double fraction)>;

struct StageTiming {
  std::string stage;
  double seconds = 0;
};

struct CutStats {
  int64_t grid_hexes = 0;     // hexes of the base grid
  int64_t moved_nodes = 0;    // nodes moved onto the cutting surfaces
  int64_t buffer_hexes = 0;   // hexes inserted by the buffer layer
  int64_t removed_hexes = 0;  // hexes of the regions not kept
  int64_t final_hexes = 0;
  int64_t final_nodes = 0;
  int64_t relabelled_cells = 0;      // cells whose side the manifold repair changed
  int64_t nonmanifold_vertices = 0;  // grid vertices the repair could not fix (0 normally)
  int64_t smoothed_nodes = 0;        // nodes in the smoothing band
  int64_t smoothing_passes = 0;      // over the band (see smooth_mesh and the crease release)
  // Times the kept part was meshed: 2 where the other way was tried too, more where an invalid
  // mesh was meshed again with other numbers of Laplacian sweeps.
  int64_t meshings = 0;
  // Nodes near hexes left invalid that let go of the cutting surface to untangle them, and
  // the greatest distance from it, in cells, where they came back to (core/constraint_release.h).
  int64_t released_nodes = 0;
  double released_departure_cells = 0;
  double cell_size = 0;
  Box box;
  int32_t nx = 0, ny = 0, nz = 0;
};

struct CutResult {
  // hex_region: the cell code; bit f set where the hex is inside side field f (the union of
  // the closed cutters is field 0 when there are any, then one field per open surface).
  HexMesh mesh;
  CheckReport check;      // validity of `mesh`
  QualityReport quality;  // its quality statistics
  // The cell arrays written with `mesh` (cut_cell_fields), evaluated with the check.
  std::vector<CellField> cell_fields;
  CutStats stats;
  std::vector<StageTiming> timings;
  std::vector<std::string> warnings;
};

// Estimated peak memory of a cut, for refusing absurd requests up front.
double estimate_cut_memory(int64_t cells, int64_t cutters, int64_t triangles);

Result<CutResult> cut(const std::vector<TriSurface>& cutters, const CutOptions& options,
                      const ProgressFn& progress = nullptr);

}  // namespace hexcut
