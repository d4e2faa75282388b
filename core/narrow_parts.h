// Where the part to mesh is narrower than hexes of the grid's size can fill, the smoother may
// leave hexes inverted, and no smoothing makes them good:
// - wedges: where two cutters, or a cutter and a face of the box, meet at a shallow angle. A
//   hex spanning a wedge of angle a has a scaled Jacobian of about sin a at best, so below 30
//   degrees none reaches 0.5 (a sheet grazing a box face, a torus grazing a cylinder: most of
//   the INVALID results of random cuts without another warning);
// - thin parts: where a cutter's inside, or the gap between two of its parts, is less than
//   two cells across (the elephant at 30 cells, keep all).
// Found at the grid nodes during classification; named afterwards only where the result's
// poor hexes lie.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "core/cut_guards.h"
#include "core/grid.h"
#include "core/grid_field.h"
#include "core/hex_mesh.h"
#include "core/surface_query.h"
#include "core/vec.h"
#include "core/vtk_io.h"

namespace hexcut {

// The lower end of the scaled Jacobian's acceptable range (Verdict), the wedge below which a
// contact is shallow, in degrees (sin 30 = 0.5), and the width in cells below which a part is
// thin.
constexpr double kPoorScaledJacobian = 0.5;
constexpr double kShallowWedgeDegrees = 30;
constexpr double kThinCells = 2;

struct NarrowPart {
  enum class Kind { kWedge, kThin };
  Kind kind = Kind::kWedge;
  // Wedge: "cutters 'a' and 'b'", "cutter 'a' and the box face z1"; thin: "inside cutter 'a'",
  // "outside cutter 'a'", "in front of sheet 's'", "behind sheet 's'".
  std::string where;
  std::vector<int32_t> nodes;  // the grid nodes where it is narrow
  std::vector<double> sizes;   // and how narrow there: degrees of the wedge, cells across
  double narrowest() const;
};

// Wedges, at the grid nodes within a cell of two surfaces (where the part between them is
// less than two cells thick), or of a surface and the box face the node lies on, from the
// normals of their closest points: a part on sides sa, sb of surfaces with normals a, b lies
// within the angle 180 - angle(sa a, sb b) there, if one of the 27 nodes around lies on those
// sides. Behind two closed pieces lies their union, whose inside wraps around the part in
// front of both (a slit where that is thin): of two closed pieces only that part counts.
// Thin parts, at the grid nodes within a cell of a surface that lie in a run of one or two
// along an axis between nodes on its other side whose closest points' normals are within 60
// degrees of opposite (two sides of the part facing each other, not a corner): the part's
// width along the axis is at most the run's span less the distances of the nodes across from
// the surface. Pieces that
// change no cell (`changing`, from pieces_changing_cells) are left out: they are ignored. One part
// per pair of pieces, per piece and face, and per piece and side.
std::vector<NarrowPart> find_narrow_parts(const CutterPieces& cutters,
                                          const std::vector<uint8_t>& changing,
                                          const GridSpec& grid,
                                          const std::vector<GridField>& fields,
                                          const std::vector<SurfaceQuery>& queries);

// A warning for each narrow part within two cells of which lie poor hexes of the result: the
// invalid ones (cell array "invalid") if there are any, else those with a scaled Jacobian
// below kPoorScaledJacobian. Each poor hex counts for the part of its nearest node; the
// warning gives the narrowest of those nodes.
void explain_poor_hexes(const std::vector<NarrowPart>& parts, const GridSpec& grid,
                        const HexMesh& mesh, const std::vector<CellField>& cell_fields,
                        std::vector<std::string>& warnings);

}  // namespace hexcut
