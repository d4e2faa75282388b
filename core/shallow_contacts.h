// Where two cutters, or a cutter and a face of the box, meet at a shallow angle, the part
// between them narrows to a wedge that hexes cannot fill: a hex spanning a wedge of angle a
// has a scaled Jacobian of about sin a at best, so below 30 degrees none reaches 0.5, and the
// smoother may leave such hexes inverted (a sheet grazing a box face, a torus grazing a
// cylinder: most of the INVALID results of random cuts without another warning). Found at the
// grid nodes during classification; named afterwards only where the result's poor hexes lie.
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

// The lower end of the scaled Jacobian's acceptable range (Verdict), and the wedge below
// which a contact is shallow, in degrees: sin 30 = 0.5.
constexpr double kPoorScaledJacobian = 0.5;
constexpr double kShallowWedgeDegrees = 30;

struct ShallowContact {
  std::string between;          // "cutters 'a' and 'b'", "cutter 'a' and the box face z1"
  double degrees = 0;           // the narrowest wedge found
  int32_t narrowest_node = -1;  // the grid node where it was found
  std::vector<int32_t> nodes;   // the grid nodes within a cell of both, at a shallow wedge
};

// The wedges at the grid nodes within a cell of two surfaces (where the part between them is
// less than two cells thick), or of a surface and the box face the node lies on, from the
// normals of their closest points: a part on sides sa, sb of surfaces with normals a, b lies
// within the angle 180 - angle(sa a, sb b) there, if one of the 27 nodes around lies on those
// sides. Behind two closed pieces lies their union, whose inside wraps around the part in
// front of both (a slit where that is thin): of two closed pieces only that part counts.
// Pieces that change no cell (`changing`, from pieces_changing_cells) are left out: they are
// ignored. One contact per pair of pieces and per piece and face.
std::vector<ShallowContact> find_shallow_contacts(const CutterPieces& cutters,
                                                  const std::vector<uint8_t>& changing,
                                                  const GridSpec& grid,
                                                  const std::vector<GridField>& fields,
                                                  const std::vector<SurfaceQuery>& queries);

// A warning for each contact within two cells of which lie poor hexes of the result: the
// invalid ones (cell array "invalid") if there are any, else those with a scaled Jacobian
// below kPoorScaledJacobian. Each poor hex counts for the contact of its nearest contact node.
void explain_poor_hexes(const std::vector<ShallowContact>& contacts, const GridSpec& grid,
                        const HexMesh& mesh, const std::vector<CellField>& cell_fields,
                        std::vector<std::string>& warnings);

}  // namespace hexcut
