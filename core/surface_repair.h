// From triangles as a file gives them to a checked cutting surface: weld, drop degenerate
// triangles, check the edges and measure; then turn the closed surfaces of a file that are wound
// inward outward, but for the cavities (see core/cavities.h).
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "core/tri_surface.h"
#include "core/vec.h"

namespace hexcut {

// Triangles as read: positions may repeat (glTF seams, STL soups), triangles may be degenerate.
// Every index is in range (the readers check) and every coordinate finite.
struct RawSurface {
  std::string name;
  std::vector<Vec3> positions;
  std::vector<std::array<int32_t, 3>> triangles;
};

// What the checks found, for `hexcut inspect` and for the pipeline to decide what it accepts.
struct SurfaceReport {
  std::string name;
  int64_t input_triangles = 0;     // as read
  int64_t triangles = 0;           // kept
  int64_t vertices = 0;            // after welding, only those the kept triangles use
  int64_t degenerate_dropped = 0;  // a repeated vertex or zero area
  int64_t internal_dropped = 0;    // of faces two touching solids share (see repair_surface)
  int64_t duplicate_dropped = 0;   // copies of another triangle wound the same way
  int64_t open_edges = 0;          // in one triangle only
  int64_t nonmanifold_edges = 0;   // in more than two triangles
  int64_t rewound = 0;             // triangles reversed to run each edge opposite to the other
  int64_t inconsistent_edges = 0;  // in two triangles that still run through it the same way
  bool closed = false;             // no open, non-manifold or inconsistent edge
  bool flipped = false;            // closed but wound inward, so every triangle was reversed
  std::string cavity_of;           // closed, wound inward inside this surface: a cavity of it
  double signed_volume = 0;        // tet sum; the enclosed volume only when closed
  double area = 0;
  Box bbox;
  // Triangle pairs that cross or touch (find_self_intersections); a floor when not complete.
  int64_t self_intersecting_pairs = 0;
  bool self_intersection_complete = true;
};

struct CheckedSurface {
  TriSurface surface;
  SurfaceReport report;
};

// Welds vertices of exactly equal position (never across surfaces), drops degenerate triangles
// and coincident ones (a triangle and its reverse whose edges other triangles also use on both
// sides, a face two touching solids share; all but one of the copies wound alike), reverses the
// triangles wound against their neighbours (against most of their part), then checks and
// measures the rest as one surface.
CheckedSurface repair_surface(const RawSurface& raw);

// The same, but one surface per edge-connected component, in the order of their first
// triangles: for STL, which has no parts of its own. Surfaces touching only at vertices are
// separate components. Each dropped triangle counts against the component of its first vertex
// (the first component when that vertex is in none).
std::vector<CheckedSurface> repair_surface_components(const RawSurface& raw);

// The closed surfaces of one file wound inward: a cavity (inside a closed outward one) keeps
// its winding and names its host in `cavity_of`; the others are turned outward (`flipped`).
void orient_closed_surfaces(std::vector<CheckedSurface>& surfaces);

// The problems a report records, one phrase each ("open edges: 3"); empty for a clean surface.
std::vector<std::string> surface_problems(const SurfaceReport& report);

// "outward", "inward, flipped", "inward, a cavity of 'NAME'", "inconsistent", "non-manifold" or
// "open".
std::string surface_orientation(const SurfaceReport& report);

}  // namespace hexcut
