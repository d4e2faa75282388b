#include "core/cell_labels.h"

#include <algorithm>
#include <array>
#include <cmath>

namespace hexcut {
namespace {

// Octant o = dx + 2 dy + 4 dz of the 2x2x2 cells around a grid vertex; octants sharing a
// face differ in one bit.
bool octants_face_connected(uint8_t set) {
  if (set == 0) return true;
  uint8_t reached = static_cast<uint8_t>(set & -set);
  for (int step = 0; step < 8; ++step) {
    uint8_t grown = reached;
    for (int o = 0; o < 8; ++o)
      if (reached & (1 << o))
        for (int bit = 0; bit < 3; ++bit) grown |= static_cast<uint8_t>(1 << (o ^ (1 << bit)));
    grown &= set;
    if (grown == reached) break;
    reached = grown;
  }
  return reached == set;
}

// manifold[set | present << 8]: the boundary of the octants in `set` (a subset of the present
// ones) is a 2-manifold at the vertex: the set and its complement (absent octants, beyond the
// box, count as complement) are each face-connected.
std::vector<uint8_t> manifold_table() {
  std::vector<uint8_t> table(1 << 16, 0);
  for (int present = 0; present < 256; ++present)
    for (int set = 0; set < 256; ++set) {
      if ((set & ~present) != 0) continue;
      table[set | present << 8] = octants_face_connected(static_cast<uint8_t>(set)) &&
                                  octants_face_connected(static_cast<uint8_t>(~set));
    }
  return table;
}

class Repairer {
 public:
  Repairer(const GridSpec& grid, std::vector<uint8_t>& code, const std::vector<float>& cost,
           Keep keep)
      : grid_(grid),
        code_(code),
        cost_(cost),
        keep_(keep),
        table_(manifold_table()),
        frozen_(code.size(), 0) {}

  int64_t relabelled = 0;

  // Cells with five or six faces on an interface are bumps or dents of one cell: they would
  // be squeezed flat by the snapping. Give them the code of most of their neighbours.
  void flatten_bumps() {
    for (int32_t k = 0; k < grid_.nz; ++k)
      for (int32_t j = 0; j < grid_.ny; ++j)
        for (int32_t i = 0; i < grid_.nx; ++i) {
          const int32_t c = grid_.cell_id(i, j, k);
          std::array<uint8_t, 6> other{};
          int count = 0;
          const int32_t ijk[3] = {i, j, k}, n[3] = {grid_.nx, grid_.ny, grid_.nz};
          for (int axis = 0; axis < 3; ++axis)
            for (int dir = -1; dir <= 1; dir += 2) {
              int32_t q[3] = {ijk[0], ijk[1], ijk[2]};
              q[axis] += dir;
              if (q[axis] < 0 || q[axis] >= n[axis]) continue;
              const uint8_t neighbour = code_[grid_.cell_id(q[0], q[1], q[2])];
              if (neighbour != code_[c]) other[count++] = neighbour;
            }
          if (count < 5) continue;
          std::sort(other.begin(), other.begin() + count);
          code_[c] = other[count / 2];  // the most frequent differing code (or one of them)
          ++relabelled;
        }
  }

  // Flips cells until every grid vertex is manifold for the kept regions; each cell flips at
  // most once, so this terminates. Returns the number of vertices left non-manifold.
  int64_t make_manifold() {
    std::vector<int32_t> work;
    for (int32_t k = 0; k <= grid_.nz; ++k)
      for (int32_t j = 0; j <= grid_.ny; ++j)
        for (int32_t i = 0; i <= grid_.nx; ++i)
          if (!vertex_ok(i, j, k)) work.push_back(grid_.node_id(i, j, k));
    int64_t unresolved = 0;
    while (!work.empty()) {
      const int32_t v = work.back();
      work.pop_back();
      const auto [i, j, k] = grid_.node_ijk(v);
      if (vertex_ok(i, j, k)) continue;
      int32_t cell = -1;
      uint8_t new_code = 0;
      if (!choose_flip(i, j, k, cell, new_code)) {
        ++unresolved;
        continue;
      }
      code_[cell] = new_code;
      frozen_[cell] = 1;
      ++relabelled;
      const int32_t ci = cell % grid_.nx, cj = (cell / grid_.nx) % grid_.ny,
                    ck = cell / (grid_.nx * grid_.ny);
      for (int o = 0; o < 8; ++o)
        work.push_back(grid_.node_id(ci + (o & 1), cj + ((o >> 1) & 1), ck + ((o >> 2) & 1)));
    }
    return unresolved;
  }

 private:
  bool block_ok(const std::array<int32_t, 8>& cells) const {
    uint8_t present = 0;
    for (int o = 0; o < 8; ++o)
      if (cells[o] >= 0) present |= static_cast<uint8_t>(1 << o);
    auto set_of = [&](auto&& member) {
      uint8_t set = 0;
      for (int o = 0; o < 8; ++o)
        if (cells[o] >= 0 && member(code_[cells[o]])) set |= static_cast<uint8_t>(1 << o);
      return set;
    };
    if (keep_ != Keep::kAll) {
      const uint8_t set = set_of([&](uint8_t c) { return code_is_kept(c, keep_); });
      return table_[set | present << 8];
    }
    for (int o = 0; o < 8; ++o) {
      if (cells[o] < 0) continue;
      const uint8_t region = code_[cells[o]];
      if (!table_[set_of([&](uint8_t c) { return c == region; }) | present << 8]) return false;
    }
    return true;
  }

  bool vertex_ok(int32_t i, int32_t j, int32_t k) const {
    return block_ok(grid_.cells_around_node(i, j, k));
  }

  // The cheapest flip (lowest |side value|: the cell the surface passes closest to its
  // centre) that makes this block manifold; failing that, the cheapest flip at all.
  bool choose_flip(int32_t i, int32_t j, int32_t k, int32_t& best_cell, uint8_t& best_code) {
    const std::array<int32_t, 8> cells = grid_.cells_around_node(i, j, k);
    double best_fixing = INFINITY, best_any = INFINITY;
    int32_t any_cell = -1;
    uint8_t any_code = 0;
    best_cell = -1;
    for (int o = 0; o < 8; ++o) {
      const int32_t c = cells[o];
      if (c < 0 || frozen_[c]) continue;
      for (int p = 0; p < 8; ++p) {
        if (cells[p] < 0 || code_[cells[p]] == code_[c]) continue;
        const uint8_t old = code_[c];
        code_[c] = code_[cells[p]];
        const bool fixes = block_ok(cells);
        const uint8_t candidate = code_[c];
        code_[c] = old;
        if (fixes && cost_[c] < best_fixing) {
          best_fixing = cost_[c];
          best_cell = c;
          best_code = candidate;
        }
        if (cost_[c] < best_any) {
          best_any = cost_[c];
          any_cell = c;
          any_code = candidate;
        }
      }
    }
    if (best_cell < 0 && any_cell >= 0) {
      best_cell = any_cell;
      best_code = any_code;
    }
    return best_cell >= 0;
  }

  const GridSpec& grid_;
  std::vector<uint8_t>& code_;
  const std::vector<float>& cost_;
  Keep keep_;
  std::vector<uint8_t> table_;
  std::vector<uint8_t> frozen_;
};

// The side field at the centre of the cell whose first corner is n0: the least over its
// cutters of each one's trilinear value there. Interpolating the least of the distances
// instead would cut a notch where two cutters meet at a sharp edge: at the cells' corners
// near that edge each distance is negative for the other cutter, so their least averages
// below zero at a centre that is outside both.
double centre_value(const std::vector<GridField>& fields, const SideField& side, int32_t n0,
                    const std::array<int32_t, 8>& corner_offset) {
  double value = INFINITY;
  for (int32_t c : side.cutters)
    value = std::min(value, cell_centre_value(fields[c], n0, corner_offset));
  return value;
}

// The exact signed distance of p to the side field: the least over its cutters.
double exact_value(const std::vector<SurfaceQuery>& cutters, const SideField& side, const Vec3& p) {
  double value = INFINITY;
  for (int32_t c : side.cutters) value = std::min(value, cutters[c].closest(p).signed_distance(p));
  return value;
}

}  // namespace

CellLabels label_cells(const GridSpec& grid, const std::vector<GridField>& fields,
                       const std::vector<SideField>& sides, Keep keep,
                       const std::vector<SurfaceQuery>* cutters) {
  CellLabels labels;
  const size_t num_cells = static_cast<size_t>(grid.num_cells());
  labels.code.assign(num_cells, 0);
  std::vector<float> cost(num_cells, INFINITY);
  const std::array<int32_t, 8> corner_offset = grid.cell_corner_offsets();
  const Vec3 half_cell = grid.spacing() / 2;
  const double near = half_cell.norm();
  // Closer to the surface than this, the exact side of a centre is not worth more than the
  // trilinear one, which over-estimates a smooth convex surface's distance by only its
  // curvature error (rows of centres near where a cylinder is tangent to a grid plane:
  // deciding those by the exact side labelled one-cell ridges there, 0.64 -> 0.29 at 32 cells).
  const double on_surface = 0.05 * grid.spacing().minCoeff();
  for (size_t f = 0; f < sides.size(); ++f) {
    for (int32_t k = 0; k < grid.nz; ++k)
      for (int32_t j = 0; j < grid.ny; ++j)
        for (int32_t i = 0; i < grid.nx; ++i) {
          const int32_t n0 = grid.node_id(i, j, k), c = grid.cell_id(i, j, k);
          double centre = centre_value(fields, sides[f], n0, corner_offset);
          if (cutters && std::abs(centre) < near) {
            const double exact =
                exact_value(*cutters, sides[f], grid.node_position(i, j, k) + half_cell);
            if (std::abs(exact) > on_surface) centre = exact;
          }
          if (centre < 0) labels.code[c] |= static_cast<uint8_t>(1 << f);
          cost[c] = std::min(cost[c], static_cast<float>(std::abs(centre)));
        }
  }
  Repairer repair(grid, labels.code, cost, keep);
  for (int round = 0; round < 8; ++round) {
    const int64_t before = repair.relabelled;
    repair.flatten_bumps();
    labels.unresolved = repair.make_manifold();
    if (repair.relabelled == before) break;
  }
  labels.relabelled = repair.relabelled;
  return labels;
}

}  // namespace hexcut
