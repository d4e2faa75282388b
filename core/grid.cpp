#include "core/grid.h"

#include <algorithm>
#include <cmath>
#include <string>

namespace hexcut {

Vec3 GridSpec::node_position(int32_t i, int32_t j, int32_t k) const {
  // Interpolate from both ends so the last node lands exactly on box.hi.
  auto lerp = [](double lo, double hi, int32_t n, int32_t i) {
    return i == n ? hi : lo + (hi - lo) * (static_cast<double>(i) / n);
  };
  return Vec3(lerp(box.lo.x(), box.hi.x(), nx, i), lerp(box.lo.y(), box.hi.y(), ny, j),
              lerp(box.lo.z(), box.hi.z(), nz, k));
}

Status validate_box(const Box& box) {
  if (!box.lo.allFinite() || !box.hi.allFinite()) {
    return Status::error("box: corner coordinates must be finite numbers");
  }
  for (int a = 0; a < 3; ++a) {
    if (!(box.hi[a] > box.lo[a])) {
      return Status::error("box: the maximum must exceed the minimum on every axis (axis " +
                           std::string(1, "xyz"[a]) + " has zero or negative extent)");
    }
  }
  // Corners like +-1e308 are finite while their distance is not; node positions would be NaN.
  const Vec3 size = box.size();
  if (!size.allFinite()) return Status::error("box: its extent is too large to represent");
  // Below this ratio a cell's volume and Jacobians lose all precision (or underflow to zero).
  for (int a = 0; a < 3; ++a) {
    if (size[a] < 1e-12 * size.maxCoeff()) {
      return Status::error("box: axis " + std::string(1, "xyz"[a]) +
                           " is too thin against the longest (extent ratio below 1e-12)");
    }
  }
  return Status();
}

Result<GridSpec> grid_spec(const Box& box, int64_t nx, int64_t ny, int64_t nz) {
  if (Status s = validate_box(box); !s) return s;
  if (nx < 1 || ny < 1 || nz < 1) {
    return Status::error("cells: every axis needs at least one cell");
  }
  const double total = static_cast<double>(nx) * ny * nz;
  if (total > kMaxGridCells) {
    return Status::error("cells: " + std::to_string(nx) + "x" + std::to_string(ny) + "x" +
                         std::to_string(nz) + " cells exceed the limit of " +
                         std::to_string(kMaxGridCells) + " cells");
  }
  GridSpec spec;
  spec.box = box;
  spec.nx = static_cast<int32_t>(nx);
  spec.ny = static_cast<int32_t>(ny);
  spec.nz = static_cast<int32_t>(nz);
  return spec;
}

Status validate_cell_count(int64_t cells) {
  if (cells < 1)
    return Status::error("cells: must be at least 1 (got " + std::to_string(cells) + ")");
  if (cells > 100'000) {
    return Status::error("cells: " + std::to_string(cells) + " along the longest side is absurd");
  }
  return Status();
}

Result<GridSpec> grid_spec_from_cells(const Box& box, int64_t cells) {
  if (Status s = validate_box(box); !s) return s;
  if (Status s = validate_cell_count(cells); !s) return s;
  const Vec3 size = box.size();
  const double h = size.maxCoeff() / static_cast<double>(cells);
  int64_t n[3];
  for (int a = 0; a < 3; ++a) n[a] = std::max<int64_t>(1, std::llround(size[a] / h));
  return grid_spec(box, n[0], n[1], n[2]);
}

HexMesh make_grid_mesh(const GridSpec& spec) {
  HexMesh mesh;
  mesh.positions.reserve(3 * spec.num_nodes());
  for (int32_t k = 0; k <= spec.nz; ++k)
    for (int32_t j = 0; j <= spec.ny; ++j)
      for (int32_t i = 0; i <= spec.nx; ++i) mesh.add_node(spec.node_position(i, j, k));
  mesh.hex_verts.reserve(8 * spec.num_cells());
  for (int32_t k = 0; k < spec.nz; ++k)
    for (int32_t j = 0; j < spec.ny; ++j)
      for (int32_t i = 0; i < spec.nx; ++i) {
        const int32_t n0 = spec.node_id(i, j, k), n4 = spec.node_id(i, j, k + 1);
        const int32_t dy = spec.nx + 1;
        mesh.hex_verts.insert(mesh.hex_verts.end(),
                              {n0, n0 + 1, n0 + 1 + dy, n0 + dy, n4, n4 + 1, n4 + 1 + dy, n4 + dy});
      }
  mesh.hex_region.assign(spec.num_cells(), 0);
  return mesh;
}

}  // namespace hexcut
