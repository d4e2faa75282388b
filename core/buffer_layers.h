// The buffer layers of the fitted mesh (pillowing, Mitchell & Tautges 1995): each kept region
// gets a layer of hexes along its faces on the cutters, so that no hex has two faces on one
// surface. Where two cutters cross (sheets, a sheet through a solid), a region's faces on
// each are pillowed in turn, a sheet per cutter: the first sheet ends on the other cutter
// along their curve, in a strip of faces that the second sheet then pillows too, so that the
// curve runs along one edge of a column of corner hexes (each spanning the region's wedge)
// instead of across the diagonals of a grid staircase.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "core/hex_mesh.h"
#include "core/node_constraint.h"
#include "core/surface_query.h"
#include "core/vec.h"

namespace hexcut {

// A face of a region on a cutter: counter-clockwise seen from outside the region.
struct BoundaryQuad {
  std::array<int32_t, 4> nodes;
  int32_t patch;  // the projection patch it lies on
};

struct RegionBoundary {
  int32_t region;  // the hex_region of the region's hexes
  std::vector<BoundaryQuad> quads;
};

struct BufferOptions {
  double thickness;  // of a layer, in model units
  Box box;
  // Per patch, the sheet it is pillowed in: a region's faces are pillowed sheet by sheet, in
  // ascending order (all 0: one sheet per region).
  std::vector<int32_t> sheet_of_patch;
  // Per sheet, the bits of the region codes that say on which side of its cutters a region
  // lies. Regions on the same side of a sheet's cutters, on either side of another cutter,
  // share the copies of the nodes on that cutter: the layer runs on across it, conformal.
  std::vector<uint8_t> side_bits_of_sheet;
};

// Appends the buffer hexes after the mesh's hexes (the kept cells, hex_region = region) and
// the copies of the nodes they move away from the surfaces; a copy keeps the box faces of its
// node and lies on the surfaces of the region's faces in other sheets at its node (the other
// cutter, where a sheet ends on it; projected there), and is shared by the regions on the
// same side of the sheet (see side_bits_of_sheet). Returns how many hexes it added.
int64_t insert_buffer_layers(HexMesh& mesh, std::vector<NodeConstraint>& constraints,
                             std::vector<RegionBoundary> regions,
                             const std::vector<SurfaceQuery>& surfaces,
                             const BufferOptions& options);

}  // namespace hexcut
