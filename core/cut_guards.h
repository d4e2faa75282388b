// What the cut refuses or warns about before any work: options out of range, cutters that do
// not meet the box (a whole block handed back as if cut would mislead), and closed cutters that
// cross themselves (their inside is ambiguous).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "core/cut.h"
#include "core/grid.h"
#include "core/grid_field.h"
#include "core/status.h"
#include "core/tri_surface.h"
#include "core/vec.h"

namespace hexcut {

// The cutters as given and the pieces the pipeline cuts with (their connected components):
// pieces[i] is a component of inputs[source[i]], with the cavities it holds (core/cavities.h),
// which may be all of another input.
struct CutterPieces {
  const std::vector<TriSurface>& inputs;
  const std::vector<TriSurface>& pieces;
  const std::vector<int32_t>& source;
};

// A face of the box as messages name it: x0 for the face of least x, ..., z1 (side 1: the
// greatest).
std::string box_face_name(int axis, int side);

// Options that need no cutters: the cell count first (the default box depends on it), the
// memory limit, smoothing sweeps and the crease angle.
Status check_cut_options(const CutOptions& options);

// An error when no cutter meets the box; else a warning for each cutter that does not.
Status check_cutters_meet_box(const CutterPieces& cutters, const Box& box,
                              std::vector<std::string>& warnings);

// An open cutter splits the block only where it reaches past the box: an error naming the
// cutter and a point where its rim runs inside the box deeper than a tenth of a cell (the
// sides of a sheet are undefined beyond its rim, so the regions would be made up there).
// `default_box` adds the advice that the default box holds every cutter whole. A surface that
// is neither closed nor has a rim (non-manifold, one-sided) is an error too.
Status check_open_cutters_span_box(const CutterPieces& cutters, const GridSpec& grid,
                                   bool default_box);

// After classification, per piece: whether it changes a cell, by the cell labels' rule (a
// cell is behind it where the trilinear value at its centre is negative): a closed piece
// changes a cell it holds; a sheet, the cells behind it when some are in front.
std::vector<uint8_t> pieces_changing_cells(const CutterPieces& cutters, const GridSpec& grid,
                                           const std::vector<GridField>& fields);

// A cutter that meets the box but none of whose pieces changes a cell (too small or thin for
// the cells, or only touching the box) changes nothing: an error when no cutter changes any
// cell (the block would come back as if cut), else a warning for each.
Status check_cutters_change_cells(const CutterPieces& cutters, const GridSpec& grid,
                                  const std::vector<uint8_t>& piece_changes,
                                  std::vector<std::string>& warnings);

// Closed pieces of the union that come within half a cell of each other at a grid node, with no
// node inside both: touching at a point or a face, or apart by less than the cells resolve, their
// union is pinched there and the hexes near it may be poor or invalid. A warning per pair,
// naming the cutters and the node.
void warn_touching_closed_cutters(const CutterPieces& cutters, const GridSpec& grid,
                                  const std::vector<GridField>& fields,
                                  std::vector<std::string>& warnings);

// The same for a piece and the box: a face that the piece does not cross (no node inside a
// closed piece; all on one side of an open one) with a node within half a cell of it, or such
// an edge between two faces the piece crosses (passing by the edge). An open sheet that bulges
// towards a face it does not reach pinches the block as a closed piece does (a sheet 0.1 cells
// below a face: INVALID). A warning per piece, naming each such face (x0 for the face of least
// x, ..., z1) or edge (x0y1 between the faces x0 and y1) and its node nearest the piece.
void warn_cutters_touching_box(const CutterPieces& cutters, const GridSpec& grid,
                               const std::vector<GridField>& fields,
                               std::vector<std::string>& warnings);

// A closed piece that intersects itself is an error when `keep` needs its inside (inside or
// outside), a warning for keep all; an open piece that does is a warning. Messages name the
// cutter, a crossing pair of its triangles (indices into the cutter as given) and a point.
Status check_self_intersections(const CutterPieces& cutters, Keep keep,
                                std::vector<std::string>& warnings);

}  // namespace hexcut
