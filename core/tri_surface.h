// A cutting surface: welded vertices and triangles, as loaded from glTF or STL.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "core/vec.h"

namespace hexcut {

struct TriSurface {
  std::string name;                               // the glTF node/mesh name, or file stem
  std::vector<Vec3> vertices;                     // welded by exact position
  std::vector<std::array<int32_t, 3>> triangles;  // counter-clockwise seen from outside
  // Every edge in exactly two triangles, used once in each direction.
  bool closed = false;
};

// Turns each triangle the other way round (outward <-> inward).
inline void reverse_winding(std::vector<std::array<int32_t, 3>>& triangles) {
  for (auto& t : triangles) std::swap(t[1], t[2]);
}

// Appends the vertices and triangles of `part` to those given (no welding).
inline void append_surface(const TriSurface& part, std::vector<Vec3>& vertices,
                           std::vector<std::array<int32_t, 3>>& triangles) {
  const int32_t offset = static_cast<int32_t>(vertices.size());
  vertices.insert(vertices.end(), part.vertices.begin(), part.vertices.end());
  for (const auto& t : part.triangles)
    triangles.push_back({t[0] + offset, t[1] + offset, t[2] + offset});
}

}  // namespace hexcut
