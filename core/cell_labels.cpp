#include "core/cell_labels.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <utility>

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

// How often the vertex repair may flip one cell where flipping each once is not enough.
constexpr int kMaxFlips = 5;

class Repairer {
 public:
  // `side_distance[f * cells + c]`: how far cell c's centre is from side field f (only with
  // two or more side fields).
  Repairer(const GridSpec& grid, std::vector<uint8_t>& code, const std::vector<float>& cost,
           const std::vector<float>& side_distance, Keep keep, int max_flips)
      : max_flips_(max_flips),
        grid_(grid),
        code_(code),
        cost_(cost),
        side_distance_(side_distance),
        keep_(keep),
        kept_regions_apart_(keep == Keep::kAll ||
                            (keep == Keep::kInside && !side_distance.empty())),
        table_(manifold_table()),
        flips_(code.size(), 0) {}

  int64_t relabelled = 0;

  // Cells with five or six faces on an interface are bumps or dents of one cell: they would
  // be squeezed flat by the snapping. Give them the code of most of their neighbours.
  void flatten_bumps() {
    for (int32_t c = 0; c < static_cast<int32_t>(code_.size()); ++c) {
      std::array<uint8_t, 6> other{};
      int count = 0;
      for (const int32_t d : grid_.cells_sharing_a_face(c))
        if (d >= 0 && code_[d] != code_[c]) other[count++] = code_[d];
      if (count < 5) continue;
      std::sort(other.begin(), other.begin() + count);
      code_[c] = other[count / 2];  // the most frequent differing code (or one of them)
      ++relabelled;
    }
  }

  // Two cells that share a face and lie on opposite sides of two side fields put that face on
  // both surfaces at once: its nodes would all go onto the curve where the surfaces cross and
  // the face would fold flat (crossing sheets, a sheet through a solid). Regions that differ in
  // two fields should meet only along grid edges, four regions around an edge as around the
  // curve. Each such contact is undone by moving one of its cells across fields in which they
  // differ: of those moves, the one that leaves the fewest contacts around the cell, then the
  // one across the surfaces nearest its centre. A move may leave as many contacts as before
  // (one moved on, to be undone next), so each cell moves once at most, and this ends.
  void separate_crossed_contacts() {
    if (side_distance_.empty()) return;
    const size_t cells = code_.size();
    std::vector<uint8_t> moved(cells, 0);
    std::vector<int32_t> work;
    for (int32_t c = 0; c < static_cast<int32_t>(cells); ++c)
      if (crossed_contacts(c, code_[c]) > 0) work.push_back(c);
    while (!work.empty()) {
      const int32_t c = work.back();
      work.pop_back();
      for (const int32_t d : grid_.cells_sharing_a_face(c)) {
        if (d < 0 || !crossed_contact(code_[c], code_[d])) continue;
        int32_t best_cell = -1;
        uint8_t best_code = 0;
        if (!separating_move(c, d, moved, best_cell, best_code)) continue;
        code_[best_cell] = best_code;
        moved[best_cell] = 1;
        ++relabelled;
        for (const int32_t e : grid_.cells_sharing_a_face(best_cell))
          if (e >= 0 && crossed_contact(code_[best_cell], code_[e])) work.push_back(e);
        if (best_cell == c) break;
      }
    }
  }

  // Flips cells until every grid vertex is manifold for the kept regions; each cell flips at
  // most max_flips_ times, so this terminates. Returns the number of vertices left non-manifold.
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
      ++flips_[cell];
      ++relabelled;
      const auto [ci, cj, ck] = grid_.cell_ijk(cell);
      for (int o = 0; o < 8; ++o)
        work.push_back(grid_.node_id(ci + (o & 1), cj + ((o >> 1) & 1), ck + ((o >> 2) & 1)));
    }
    return unresolved;
  }

 private:
  // Of the moves that undo the crossed contact of face neighbours c and d (one of them, not
  // moved yet, across fields they differ in), the one separate_crossed_contacts takes: in
  // `cell` and `code`; false where every move would leave more contacts around its cell.
  bool separating_move(int32_t c, int32_t d, const std::vector<uint8_t>& moved, int32_t& cell,
                       uint8_t& code) const {
    const size_t cells = code_.size();
    const uint8_t differ = code_[c] ^ code_[d];
    cell = -1;
    int fewest = 7;
    float nearest = INFINITY;
    for (const int32_t x : {c, d}) {
      if (moved[x]) continue;
      const int before = crossed_contacts(x, code_[x]);
      // Across one field, or onto the other cell's side of all of them.
      for (int f = 0; f <= kMaxSideFields; ++f) {
        const uint8_t across = f < kMaxSideFields ? static_cast<uint8_t>(1 << f) : differ;
        if (!(differ & across) || (f == kMaxSideFields && (differ & (differ - 1)) == 0)) continue;
        float distance = 0;
        for (int g = 0; g < kMaxSideFields; ++g)
          if (across & (1 << g)) distance += side_distance_[g * cells + x];
        const uint8_t moved_code = code_[x] ^ across;
        const int after = crossed_contacts(x, moved_code);
        if (after > before || after > fewest || (after == fewest && distance >= nearest)) continue;
        fewest = after;
        nearest = distance;
        cell = x;
        code = moved_code;
      }
    }
    return cell >= 0;
  }

  // Whether two face neighbours with these codes touch across two or more side fields where
  // it matters: one of them is kept.
  bool crossed_contact(uint8_t a, uint8_t b) const {
    const uint8_t differ = a ^ b;
    return (differ & (differ - 1)) != 0 && (code_is_kept(a, keep_) || code_is_kept(b, keep_));
  }

  // The crossed contacts cell c would have with code `code`.
  int crossed_contacts(int32_t c, uint8_t code) const {
    int count = 0;
    for (const int32_t d : grid_.cells_sharing_a_face(c))
      count += d >= 0 && crossed_contact(code, code_[d]);
    return count;
  }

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
    if (!kept_regions_apart_) {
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
  // centre) that makes this block manifold; failing that, the cheapest flip at all of a cell
  // not flipped yet. Of the flips that mend the block, one that puts the cell in crossed
  // contact with a neighbour (see separate_crossed_contacts) comes after every one that does
  // not, and a cell flipped before after every cell that was not.
  bool choose_flip(int32_t i, int32_t j, int32_t k, int32_t& best_cell, uint8_t& best_code) {
    const std::array<int32_t, 8> cells = grid_.cells_around_node(i, j, k);
    std::pair<int, double> best_fixing{3, INFINITY};  // (rank, side value)
    double best_any = INFINITY;
    int32_t any_cell = -1;
    uint8_t any_code = 0;
    best_cell = -1;
    for (int o = 0; o < 8; ++o) {
      const int32_t c = cells[o];
      if (c < 0 || flips_[c] >= max_flips_) continue;
      for (int p = 0; p < 8; ++p) {
        if (cells[p] < 0 || code_[cells[p]] == code_[c]) continue;
        const uint8_t old = code_[c];
        code_[c] = code_[cells[p]];
        const bool fixes = block_ok(cells);
        const uint8_t candidate = code_[c];
        code_[c] = old;
        const int rank = (flips_[c] > 0 ? 2 : 0) +
                         (crossed_contacts(c, candidate) > crossed_contacts(c, old) ? 1 : 0);
        const std::pair<int, double> cost{rank, cost_[c]};
        if (fixes && cost < best_fixing) {
          best_fixing = cost;
          best_cell = c;
          best_code = candidate;
        }
        if (flips_[c] > 0) continue;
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

  const int max_flips_;
  const GridSpec& grid_;
  std::vector<uint8_t>& code_;
  const std::vector<float>& cost_;
  const std::vector<float>& side_distance_;
  Keep keep_;
  // Whether more than one code is kept, each its own region, which must be manifold apart:
  // both sides, or the inside of two side fields or more.
  bool kept_regions_apart_;
  std::vector<uint8_t> table_;
  std::vector<uint8_t> flips_;  // per cell: how often the vertex repair flipped it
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
  std::vector<float> side_distance(sides.size() > 1 ? sides.size() * num_cells : 0);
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
          if (!side_distance.empty())
            side_distance[f * num_cells + c] = static_cast<float>(std::abs(centre));
        }
  }
  auto repair = [&](int max_flips) {
    Repairer repairer(grid, labels.code, cost, side_distance, keep, max_flips);
    for (int round = 0; round < 8; ++round) {
      const int64_t before = repairer.relabelled;
      repairer.flatten_bumps();
      repairer.separate_crossed_contacts();
      labels.unresolved = repairer.make_manifold();
      if (repairer.relabelled == before) break;
    }
    labels.relabelled = repairer.relabelled;
  };
  // Each cell flipped once by the vertex repair mends every cut but where a sheet crosses a
  // solid at a shallow angle: the wedge between them is thinner than a cell near their curve,
  // and vertices stayed non-manifold (the wavy sheet through the torus, both sides kept: 6 at
  // 20 cells, 128 at 24, 314 at 40). There the repair starts again from the cells' sides,
  // flipping a cell up to kMaxFlips times (none left). Only there: elsewhere the repair that
  // succeeded is kept (another path through the flips changes cuts that it mended).
  const std::vector<uint8_t> unrepaired = labels.code;
  repair(1);
  if (labels.unresolved > 0) {
    labels.code = unrepaired;
    repair(kMaxFlips);
  }
  return labels;
}

}  // namespace hexcut
