// The hexahedral mesh as a struct of arrays (it crosses the JS boundary as typed arrays).
//
// Node order of a hex is VTK_HEXAHEDRON:
//
//        7-----------6          z
//       /|          /|          |  y
//      4-----------5 |          | /
//      | |         | |          |/
//      | 3---------|-2          +----- x
//      |/          |/
//      0-----------1
//
// P0=(0,0,0) P1=(1,0,0) P2=(1,1,0) P3=(0,1,0) P4=(0,0,1) P5=(1,0,1) P6=(1,1,1) P7=(0,1,1).
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "core/vec.h"

namespace hexcut {

// Outward-oriented faces (counter-clockwise seen from outside).
inline constexpr int kHexFaces[6][4] = {{0, 3, 2, 1}, {4, 5, 6, 7}, {0, 1, 5, 4},
                                        {1, 2, 6, 5}, {2, 3, 7, 6}, {3, 0, 4, 7}};
inline constexpr int kHexEdges[12][2] = {{0, 1}, {1, 2}, {2, 3}, {3, 0}, {4, 5}, {5, 6},
                                         {6, 7}, {7, 4}, {0, 4}, {1, 5}, {2, 6}, {3, 7}};
// Corner frames (Verdict): for corner k, the edges to its three neighbours a, b, c,
// ordered so that a unit cube has a positive frame at every corner.
inline constexpr int kHexCornerNeighbors[8][3] = {{1, 3, 4}, {2, 0, 5}, {3, 1, 6}, {0, 2, 7},
                                                  {7, 5, 0}, {4, 6, 1}, {5, 7, 2}, {6, 4, 3}};

using HexCorners = std::array<Vec3, 8>;

// Position (0-7) of `node` among a hex's 8 node ids; the node must be one of them.
inline int local_corner(const int32_t* hex, int32_t node) {
  int k = 0;
  while (hex[k] != node) ++k;
  return k;
}

// The hex's principal axes (sums of its four parallel edges): the Jacobian frame at its centre.
// Component by component, in the order Eigen's expression would sum them: the compiler inlines
// this in the smoother's innermost loops, where it did not inline Eigen's assignment loop.
inline std::array<Vec3, 3> hex_principal_axes(const HexCorners& p) {
  std::array<Vec3, 3> x;
  for (int i = 0; i < 3; ++i) {
    x[0][i] = (p[1][i] - p[0][i]) + (p[2][i] - p[3][i]) + (p[5][i] - p[4][i]) + (p[6][i] - p[7][i]);
    x[1][i] = (p[3][i] - p[0][i]) + (p[2][i] - p[1][i]) + (p[7][i] - p[4][i]) + (p[6][i] - p[5][i]);
    x[2][i] = (p[4][i] - p[0][i]) + (p[5][i] - p[1][i]) + (p[6][i] - p[2][i]) + (p[7][i] - p[3][i]);
  }
  return x;
}

struct HexMesh {
  std::vector<double> positions;   // xyz interleaved, 3 per node
  std::vector<int32_t> hex_verts;  // 8 node ids per hex, VTK order
  std::vector<int32_t> hex_region;  // one region (material) id per hex

  int32_t num_nodes() const { return static_cast<int32_t>(positions.size() / 3); }
  int32_t num_hexes() const { return static_cast<int32_t>(hex_verts.size() / 8); }

  Vec3 node(int32_t i) const {
    return Vec3(positions[3 * i], positions[3 * i + 1], positions[3 * i + 2]);
  }
  void set_node(int32_t i, const Vec3& p) {
    positions[3 * i] = p.x();
    positions[3 * i + 1] = p.y();
    positions[3 * i + 2] = p.z();
  }
  int32_t add_node(const Vec3& p) {
    positions.insert(positions.end(), {p.x(), p.y(), p.z()});
    return num_nodes() - 1;
  }
  const int32_t* hex(int32_t h) const { return &hex_verts[8 * static_cast<size_t>(h)]; }
  HexCorners corners(int32_t h) const {
    HexCorners c;
    for (int k = 0; k < 8; ++k) c[k] = node(hex(h)[k]);
    return c;
  }
};

}  // namespace hexcut
