// The structured base grid over a box: the simple mesh that mesh cutting starts from.
#pragma once

#include <array>
#include <cstdint>

#include "core/hex_mesh.h"
#include "core/status.h"
#include "core/vec.h"

namespace hexcut {

struct GridSpec {
  Box box;
  int32_t nx = 0, ny = 0, nz = 0;  // cells per axis

  Vec3 spacing() const { return box.size().cwiseQuotient(Vec3(nx, ny, nz)); }
  int64_t num_cells() const { return int64_t{nx} * ny * nz; }
  int64_t num_nodes() const { return int64_t{nx + 1} * (ny + 1) * (nz + 1); }
  int32_t node_id(int32_t i, int32_t j, int32_t k) const {
    return i + (nx + 1) * (j + (ny + 1) * k);
  }
  int32_t cell_id(int32_t i, int32_t j, int32_t k) const { return i + nx * (j + ny * k); }
  // The (i, j, k) of a node id: the inverse of node_id.
  std::array<int32_t, 3> node_ijk(int32_t node) const {
    return {node % (nx + 1), (node / (nx + 1)) % (ny + 1), node / ((nx + 1) * (ny + 1))};
  }
  // The (i, j, k) of a cell id: the inverse of cell_id.
  std::array<int32_t, 3> cell_ijk(int32_t cell) const {
    return {cell % nx, (cell / nx) % ny, cell / (nx * ny)};
  }
  Vec3 node_position(int32_t i, int32_t j, int32_t k) const;
  // The cells that have node (i, j, k) as a corner, by octant o = dx + 2 dy + 4 dz: the cell
  // (i - 1 + dx, j - 1 + dy, k - 1 + dz), or -1 beyond the grid.
  std::array<int32_t, 8> cells_around_node(int32_t i, int32_t j, int32_t k) const {
    std::array<int32_t, 8> cells;
    for (int o = 0; o < 8; ++o) {
      const int32_t ci = i - 1 + (o & 1), cj = j - 1 + ((o >> 1) & 1), ck = k - 1 + ((o >> 2) & 1);
      const bool inside = ci >= 0 && cj >= 0 && ck >= 0 && ci < nx && cj < ny && ck < nz;
      cells[o] = inside ? cell_id(ci, cj, ck) : -1;
    }
    return cells;
  }
  // The cells that share a face with `cell`, by axis and side (-x, +x, -y, +y, -z, +z), or -1
  // beyond the grid.
  std::array<int32_t, 6> cells_sharing_a_face(int32_t cell) const {
    const std::array<int32_t, 3> ijk = cell_ijk(cell), n = {nx, ny, nz};
    std::array<int32_t, 6> around;
    for (int axis = 0; axis < 3; ++axis)
      for (int side = 0; side < 2; ++side) {
        std::array<int32_t, 3> q = ijk;
        q[axis] += side ? 1 : -1;
        around[2 * axis + side] =
            q[axis] < 0 || q[axis] >= n[axis] ? -1 : cell_id(q[0], q[1], q[2]);
      }
    return around;
  }
  // Node-id offsets of a cell's corners (VTK order) from its first one, node_id(i, j, k).
  std::array<int32_t, 8> cell_corner_offsets() const {
    const int32_t dy = nx + 1, dz = (nx + 1) * (ny + 1);
    return {0, 1, 1 + dy, dy, dz, dz + 1, dz + 1 + dy, dz + dy};
  }
};

// Largest grid accepted; beyond this the mesh cannot be indexed with int32 node ids.
inline constexpr int64_t kMaxGridCells = 200'000'000;

// `cells` along the longest side of the box; the other axes get as many cells as keeps the
// cells closest to cubes (at least one).
Result<GridSpec> grid_spec_from_cells(const Box& box, int64_t cells);
// Explicit cell counts per axis.
Result<GridSpec> grid_spec(const Box& box, int64_t nx, int64_t ny, int64_t nz);
// Checks a count of cells along the longest side: from 1 to 100000.
Status validate_cell_count(int64_t cells);
// Checks a box: finite corners and extents, every axis at least 1e-12 of the longest.
Status validate_box(const Box& box);

// The hex mesh of the grid (region 0 everywhere); hex (i,j,k) has id cell_id(i,j,k).
HexMesh make_grid_mesh(const GridSpec& spec);

}  // namespace hexcut
