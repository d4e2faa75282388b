// Solids that touch along a face: closed cutters that share triangles (each in both, wound
// opposite ways, as two parts of an assembly exported alike along their common face). Their union
// is one closed surface without those faces; cut as two cutters, the double face inside the union
// pinched the hexes there (two boxes sharing a face, two files: min scaled Jacobian 0.23-0.73 over
// 13-33 cells, up to 10 s; as one box 0.74).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "core/tri_surface.h"

namespace hexcut {

// Merges each group of closed cutters that touch so into one cutter, their shared faces dropped
// (by the loader's rule, core/surface_repair.h), where that leaves a closed surface; `source`
// (the input cutter of each) kept in step, the group's first. Adds a warning per merge.
void merge_touching_solids(std::vector<TriSurface>& cutters, std::vector<int32_t>& source,
                           std::vector<std::string>& warnings);

}  // namespace hexcut
