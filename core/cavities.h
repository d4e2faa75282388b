// Hollow solids. A boundary representation winds the wall of a cavity towards the void, so a
// closed surface wound inward (negative enclosed volume) that lies inside a closed surface wound
// outward bounds a cavity of that solid: the two are one cutter, whose inside is the solid
// between them. A closed surface wound inward inside no other is a solid given inside out.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "core/tri_surface.h"
#include "core/vec.h"

namespace hexcut {

// The volume a closed surface encloses: positive when it is wound outward (counter-clockwise
// seen from outside), negative when wound inward.
double signed_volume(const std::vector<Vec3>& vertices,
                     const std::vector<std::array<int32_t, 3>>& triangles);

// How a surface bounds a solid: `inward` for a closed one wound inward; `host` for such a one,
// the innermost closed outward surface that holds it (its bounding box inside the other's and
// its first vertex inside by winding number), or -1 if none does. A cavity that crosses its host
// is not told apart from one inside it: merged, the two make a self-intersecting cutter, which
// the cut refuses.
struct SurfaceWinding {
  bool inward = false;
  int32_t host = -1;
};

std::vector<SurfaceWinding> surface_windings(const std::vector<const TriSurface*>& surfaces);

// The cut's cutters with each cavity merged into its host (`source`, the input cutter of each,
// kept in step) and each closed cutter wound inward inside no other turned outward, with a
// warning naming it.
void merge_cavities(std::vector<TriSurface>& cutters, std::vector<int32_t>& source,
                    std::vector<std::string>& warnings);

}  // namespace hexcut
