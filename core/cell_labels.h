// Which side of the cutting surfaces each grid cell is on, repaired until every kept region
// is a manifold solid and, where cutters cross, no two cells on opposite sides of two of them
// share a face. Deciding per cell (not per node as the paper does) avoids the conflict where a
// node is in the minority for one hex and in the majority for its neighbour.
#pragma once

#include <cstdint>
#include <vector>

#include "core/cut.h"
#include "core/grid.h"
#include "core/grid_field.h"
#include "core/surface_query.h"

namespace hexcut {

// A side field: the union of closed cutters (inside any of them), or one open sheet (behind
// it). Bit f of a cell's code is set when the cell is inside side field f.
struct SideField {
  std::vector<int32_t> cutters;  // indices into the per-cutter grid fields
};

inline constexpr int kMaxSideFields = 8;

// Whether a cell code is kept by `keep` (kAll keeps every code).
inline bool code_is_kept(uint8_t code, Keep keep) {
  switch (keep) {
    case Keep::kOutside:
      return code == 0;
    case Keep::kInside:
      return code != 0;
    case Keep::kAll:
      break;
  }
  return true;
}

struct CellLabels {
  std::vector<uint8_t> code;  // per grid cell
  int64_t relabelled = 0;     // cells changed by the repair
  int64_t unresolved = 0;     // grid vertices still non-manifold (0 on success)
};

// A cell is inside a side field when its centre is. Where the trilinear value of the fields
// there is within half a cell diagonal of zero and `cutters` (the fields' surfaces) are given,
// the centre's exact signed distance decides, unless the centre is within 5 % of a cell of the
// surface: the trilinear value over-estimates the distance near a convex edge, so the cells
// along it whose centres are inside would be cut away.
CellLabels label_cells(const GridSpec& grid, const std::vector<GridField>& fields,
                       const std::vector<SideField>& sides, Keep keep,
                       const std::vector<SurfaceQuery>* cutters = nullptr);

}  // namespace hexcut
