// Splitting a triangle set into pieces: its edge-connected components (an STL soup of two
// overlapping closed bodies is two cutters, not one self-intersecting surface), and the smooth
// patches between its sharp creases (so that mesh nodes can be put on the creases).
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "core/tri_surface.h"
#include "core/vec.h"

namespace hexcut {

// Each connected component (triangles sharing edges) as its own surface, with `closed`
// recomputed per piece. A surface of one piece comes back unchanged.
std::vector<TriSurface> split_components(const TriSurface& surface);

// Patch id per triangle: triangles are in one patch when connected across edges whose
// dihedral angle (between the normals) is below `crease_degrees`. Returns the patch count.
int32_t crease_patches(const TriSurface& surface, double crease_degrees,
                       std::vector<int32_t>& patch_of_triangle);

// How a crease of a closed, outward-wound surface bends: convex where the solid's edge sticks
// out (re-entrant seen from outside), concave where it is a notch (re-entrant inside); kEither
// for both.
enum class CreaseBend { kConvex, kConcave, kEither };

// True when the closed, outward-wound `surface` has an edge bending as `bend`, with its midpoint
// strictly inside `box`, whose dihedral angle (between the normals) exceeds `crease_degrees`.
bool has_crease_in(const TriSurface& surface, const Box& box, double crease_degrees,
                   CreaseBend bend);

// The triangles of each label as a surface of its own (vertices copied per piece). With
// `source_vertex`, also per piece the index in `surface` of each of its vertices.
std::vector<TriSurface> split_by_label(const TriSurface& surface, const std::vector<int32_t>& label,
                                       int32_t num_labels,
                                       std::vector<std::vector<int32_t>>* source_vertex = nullptr);

// The edges used by one triangle only (vertex ids, smaller first): an open surface's rim.
std::vector<std::array<int32_t, 2>> boundary_edges(const TriSurface& surface);

// Every edge used exactly twice, once in each direction.
bool is_closed_and_oriented(const TriSurface& surface);

}  // namespace hexcut
