#include "core/cut_guards.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <optional>
#include <utility>

#include "core/grid.h"
#include "core/parallel.h"
#include "core/point_text.h"
#include "core/self_intersection.h"
#include "core/surface_query.h"
#include "core/tri_surface_components.h"
#include "core/triangle_box.h"

namespace hexcut {
namespace {

bool surface_meets_box(const TriSurface& s, const Box& box) {
  for (const auto& t : s.triangles) {
    const Vec3 &a = s.vertices[t[0]], &b = s.vertices[t[1]], &c = s.vertices[t[2]];
    const Vec3 lo = a.cwiseMin(b).cwiseMin(c), hi = a.cwiseMax(b).cwiseMax(c);
    if ((lo.array() > box.hi.array()).any() || (hi.array() < box.lo.array()).any()) continue;
    if (triangle_meets_box(a, b, c, box)) return true;
  }
  return false;
}

// The middle of the part of segment ab inside `box`, if any (slab clipping).
std::optional<Vec3> segment_point_in_box(const Vec3& a, const Vec3& b, const Box& box) {
  double t0 = 0, t1 = 1;
  const Vec3 d = b - a;
  for (int axis = 0; axis < 3; ++axis) {
    if (d[axis] == 0) {
      if (!(a[axis] > box.lo[axis] && a[axis] < box.hi[axis])) return std::nullopt;
      continue;
    }
    double enter = (box.lo[axis] - a[axis]) / d[axis], leave = (box.hi[axis] - a[axis]) / d[axis];
    if (enter > leave) std::swap(enter, leave);
    t0 = std::max(t0, enter);
    t1 = std::min(t1, leave);
  }
  if (!(t0 < t1)) return std::nullopt;
  return a + (t0 + t1) / 2 * d;
}

// Where a triangle of piece p is in the cutters as given: its input (the piece's own, or the
// one of a cavity merged into it) and its index there. Pieces copy the corners exactly, in
// order.
struct InputTriangle {
  int32_t input;
  int32_t triangle;
};

InputTriangle triangle_in(const CutterPieces& cutters, size_t p, int32_t triangle) {
  const TriSurface& piece = cutters.pieces[p];
  const int32_t own = cutters.source[p];
  if (cutters.inputs[own].triangles.size() == piece.triangles.size()) return {own, triangle};
  const auto& t = piece.triangles[triangle];
  for (int32_t i = 0; i < static_cast<int32_t>(cutters.inputs.size()); ++i) {
    const int32_t input = i == 0 ? own : (i == own ? 0 : i);  // the piece's own input first
    const TriSurface& whole = cutters.inputs[input];
    for (size_t w = 0; w < whole.triangles.size(); ++w) {
      const auto& u = whole.triangles[w];
      bool same = true;
      for (int k = 0; k < 3; ++k) same &= whole.vertices[u[k]] == piece.vertices[t[k]];
      if (same) return {input, static_cast<int32_t>(w)};
    }
  }
  return {own, triangle};  // unreachable for a true component
}

Vec3 centroid(const TriSurface& s, int32_t triangle) {
  const auto& t = s.triangles[triangle];
  return (s.vertices[t[0]] + s.vertices[t[1]] + s.vertices[t[2]]) / 3;
}

}  // namespace

std::string box_face_name(int axis, int side) {
  return std::string(1, static_cast<char>('x' + axis)) + (side ? "1" : "0");
}

Status check_cut_options(const CutOptions& options) {
  if (Status s = validate_cell_count(options.cells); !s) return s;
  const double limit = options.memory_limit_bytes;
  if (!(limit > 0) || !std::isfinite(limit))
    return Status::error("memory_limit_bytes: must be a positive, finite number of bytes (got " +
                         number_text(limit) + ")");
  if (options.smooth_iterations < 0)
    return Status::error("smooth_iterations: must not be negative (got " +
                         std::to_string(options.smooth_iterations) + ")");
  if (options.threads < 1 || options.threads > kMaxThreads)
    return Status::error("threads: expected 1 to " + std::to_string(kMaxThreads) + " (got " +
                         std::to_string(options.threads) + ")");
  if (!(options.crease_degrees > 0 && options.crease_degrees <= 180))
    return Status::error("crease_degrees: expected degrees in (0, 180] (got " +
                         number_text(options.crease_degrees) + ")");
  return Status();
}

Status check_cutters_meet_box(const CutterPieces& cutters, const Box& box,
                              std::vector<std::string>& warnings) {
  const size_t inputs = cutters.inputs.size();
  std::vector<uint8_t> has_piece(inputs, 0), meets(inputs, 0), holds_box(inputs, 0);
  const Vec3 centre = (box.lo + box.hi) / 2;
  for (size_t p = 0; p < cutters.pieces.size(); ++p) {
    const TriSurface& piece = cutters.pieces[p];
    has_piece[cutters.source[p]] = 1;
    if (surface_meets_box(piece, box)) {
      meets[cutters.source[p]] = 1;
    } else if (piece.closed && winding_number(piece, centre) > 0.5) {
      holds_box[cutters.source[p]] = 1;
    }
  }
  // An input without pieces bounds cavities of another's, which meets the box for it.
  std::vector<std::string> missing;
  for (size_t i = 0; i < inputs; ++i)
    if (has_piece[i] && !meets[i])
      missing.push_back("cutter '" + cutters.inputs[i].name + "' does not intersect the box (" +
                        (holds_box[i] ? "the box lies inside it" : "it lies entirely outside") +
                        ")");
  if (missing.size() == static_cast<size_t>(std::count(has_piece.begin(), has_piece.end(), 1))) {
    std::string message = "cut: no cutter meets the box " + point_text(box.lo) + ".." +
                          point_text(box.hi) + ", so nothing would be cut";
    for (const std::string& m : missing) message += "; " + m;
    return Status::error(message);
  }
  for (std::string& m : missing) warnings.push_back(m + "; it is ignored");
  return Status();
}

Status check_open_cutters_span_box(const CutterPieces& cutters, const GridSpec& grid,
                                   bool default_box) {
  const Vec3 depth = 0.1 * grid.spacing();
  const Box inner{grid.box.lo + depth, grid.box.hi - depth};
  for (size_t p = 0; p < cutters.pieces.size(); ++p) {
    const TriSurface& piece = cutters.pieces[p];
    if (piece.closed) continue;
    const auto rim = boundary_edges(piece);
    if (rim.empty())
      return Status::error("cutter '" + cutters.inputs[cutters.source[p]].name +
                           "': its surface has no rim but is not closed (edges in more than two "
                           "triangles, or one-sided), so it bounds no solid and has no two sides "
                           "to split the block into; repair it into a closed surface or a sheet");
    for (const auto& [u, v] : rim) {
      const std::optional<Vec3> inside =
          segment_point_in_box(piece.vertices[u], piece.vertices[v], inner);
      if (!inside) continue;
      return Status::error(
          "cutter '" + cutters.inputs[cutters.source[p]].name +
          "': an open surface splits the block only if it reaches past the box on every side, "
          "but its rim runs inside the box near " +
          point_text(*inside) +
          " (its sides are "
          "undefined beyond the rim); " +
          (default_box ? "the default box holds the whole cutter, so give a --box within its rim"
                       : "give a box within its rim") +
          ", extend the surface or close it");
    }
  }
  return Status();
}

std::vector<uint8_t> pieces_changing_cells(const CutterPieces& cutters, const GridSpec& grid,
                                           const std::vector<GridField>& fields) {
  std::vector<uint8_t> changes(cutters.pieces.size(), 0);
  const std::array<int32_t, 8> corner_offset = grid.cell_corner_offsets();
  for (size_t p = 0; p < cutters.pieces.size(); ++p) {
    if (!surface_meets_box(cutters.pieces[p], grid.box)) continue;
    bool inside = false, outside = false;
    for (int32_t k = 0; k < grid.nz && !(inside && outside); ++k)
      for (int32_t j = 0; j < grid.ny; ++j)
        for (int32_t i = 0; i < grid.nx; ++i) {
          const bool holds = cell_centre_value(fields[p], grid.node_id(i, j, k), corner_offset) < 0;
          (holds ? inside : outside) = true;
        }
    changes[p] = inside && (outside || cutters.pieces[p].closed);
  }
  return changes;
}

Status check_cutters_change_cells(const CutterPieces& cutters, const GridSpec& grid,
                                  const std::vector<uint8_t>& piece_changes,
                                  std::vector<std::string>& warnings) {
  std::vector<uint8_t> meets(cutters.inputs.size(), 0), changes(cutters.inputs.size(), 0);
  for (size_t p = 0; p < cutters.pieces.size(); ++p) {
    // A piece that changes a cell meets the box (pieces_changing_cells asked).
    if (piece_changes[p])
      changes[cutters.source[p]] = meets[cutters.source[p]] = 1;
    else if (surface_meets_box(cutters.pieces[p], grid.box))
      meets[cutters.source[p]] = 1;
  }
  const std::string why =
      " changes no cell at this resolution (no cell is mostly on its inner side: where it meets "
      "the box it is too small or thin for cells of " +
      number_text(grid.spacing().maxCoeff()) + ", or only touches the box); use more cells";
  std::vector<std::string> unchanged;
  for (size_t i = 0; i < cutters.inputs.size(); ++i)
    if (meets[i] && !changes[i])
      unchanged.push_back("cutter '" + cutters.inputs[i].name + "'" + why);
  bool any_change = false;
  for (uint8_t c : changes) any_change = any_change || c;
  if (!any_change) {
    std::string message = "cut: no cutter changes any cell, so nothing would be cut";
    for (const std::string& u : unchanged) message += "; " + u;
    return Status::error(message);
  }
  for (std::string& u : unchanged) warnings.push_back(u + "; it is ignored");
  return Status();
}

void warn_touching_closed_cutters(const CutterPieces& cutters, const GridSpec& grid,
                                  const std::vector<GridField>& fields,
                                  std::vector<std::string>& warnings) {
  std::vector<int32_t> closed;
  for (size_t p = 0; p < cutters.pieces.size(); ++p)
    if (cutters.pieces[p].closed) closed.push_back(static_cast<int32_t>(p));
  const size_t n = closed.size();
  if (n < 2) return;
  const double near = 0.5 * grid.spacing().minCoeff();
  std::vector<uint8_t> overlap(n * n, 0);
  std::vector<int32_t> touch(n * n, -1);     // per pair: the node nearest both
  std::vector<double> gap(n * n, INFINITY);  // ... and its larger distance to them
  std::vector<int32_t> close_by;             // of `closed`, those near the node
  for (int32_t node = 0; node < grid.num_nodes(); ++node) {
    close_by.clear();
    for (size_t a = 0; a < n; ++a) {
      const double d = fields[closed[a]].sdf[node];
      if (d < near) close_by.push_back(static_cast<int32_t>(a));
    }
    for (size_t i = 0; i < close_by.size(); ++i)
      for (size_t j = i + 1; j < close_by.size(); ++j) {
        const int32_t a = close_by[i], b = close_by[j];
        const double da = fields[closed[a]].sdf[node], db = fields[closed[b]].sdf[node];
        if (da < 0 && db < 0) overlap[a * n + b] = 1;
        const double apart = std::max(std::abs(da), std::abs(db));
        if (apart < near && apart < gap[a * n + b]) {
          gap[a * n + b] = apart;
          touch[a * n + b] = node;
        }
      }
  }
  for (size_t a = 0; a < n; ++a)
    for (size_t b = a + 1; b < n; ++b) {
      const int32_t node = touch[a * n + b];
      if (node < 0 || overlap[a * n + b]) continue;
      const auto [i, j, k] = grid.node_ijk(node);
      warnings.push_back(
          "cutters '" + cutters.inputs[cutters.source[closed[a]]].name + "' and '" +
          cutters.inputs[cutters.source[closed[b]]].name + "' come within half a cell of each " +
          "other near " + point_text(grid.node_position(i, j, k)) +
          " without overlapping (touching, or apart by less than the cells resolve): their union "
          "is pinched there, so the hexes near it may be poor or invalid; let them overlap, move "
          "them apart, or use more cells");
    }
}

namespace {

// How a piece meets the grid nodes of a box face or edge: whether it crosses them (a closed
// piece holds one; an open one has some on each side), and else the one nearest it within the
// reach asked for (or -1).
struct BoxPartContact {
  bool crossed = false;
  int32_t near_node = -1;
};

// For the nodes whose index along each axis with fixed[axis] >= 0 is that one (a face has one
// axis fixed, an edge two).
BoxPartContact box_part_contact(const GridSpec& grid, const std::vector<double>& sdf, bool closed,
                                const std::array<int32_t, 3>& fixed, double reach) {
  const int32_t count[3] = {grid.nx + 1, grid.ny + 1, grid.nz + 1};
  int32_t first[3], last[3];
  for (int a = 0; a < 3; ++a) {
    first[a] = fixed[a] >= 0 ? fixed[a] : 0;
    last[a] = fixed[a] >= 0 ? fixed[a] : count[a] - 1;
  }
  // Distances are taken on the side of the first node: outside a closed piece, either side of
  // an open one.
  const double side = !closed && sdf[grid.node_id(first[0], first[1], first[2])] < 0 ? -1.0 : 1.0;
  BoxPartContact contact;
  double gap = reach;
  for (int32_t k = first[2]; k <= last[2]; ++k)
    for (int32_t j = first[1]; j <= last[1]; ++j)
      for (int32_t i = first[0]; i <= last[0]; ++i) {
        const int32_t node = grid.node_id(i, j, k);
        const double distance = side * sdf[node];
        if (distance < 0) return {true, -1};
        if (distance < gap) {
          gap = distance;
          contact.near_node = node;
        }
      }
  return contact;
}

}  // namespace

void warn_cutters_touching_box(const CutterPieces& cutters, const GridSpec& grid,
                               const std::vector<GridField>& fields,
                               std::vector<std::string>& warnings) {
  const double near = 0.5 * grid.spacing().minCoeff();
  const int32_t last[3] = {grid.nx, grid.ny, grid.nz};
  for (size_t p = 0; p < cutters.pieces.size(); ++p) {
    const bool closed = cutters.pieces[p].closed;
    const std::vector<double>& sdf = fields[p].sdf;
    // Holding no node, a closed piece touches the block from outside, if at all (and changes
    // no cell); an open one reaches across the block (check_open_cutters_span_box).
    if (closed && std::none_of(sdf.begin(), sdf.end(), [](double d) { return d < 0; })) continue;
    std::string places;
    auto add_place = [&](const std::string& what, int32_t node) {
      const auto [i, j, k] = grid.node_ijk(node);
      places +=
          (places.empty() ? "" : ", ") + what + " near " + point_text(grid.node_position(i, j, k));
    };
    // The faces (x0 for the face of least x, ..., z1).
    bool crossed[3][2];
    for (int axis = 0; axis < 3; ++axis)
      for (int side = 0; side < 2; ++side) {
        std::array<int32_t, 3> fixed = {-1, -1, -1};
        fixed[axis] = side ? last[axis] : 0;
        const BoxPartContact c = box_part_contact(grid, sdf, closed, fixed, near);
        crossed[axis][side] = c.crossed;
        if (c.near_node >= 0) add_place("face " + box_face_name(axis, side), c.near_node);
      }
    // The edges between two faces that it crosses, where it may pass by the edge (x0y1 between
    // the faces x0 and y1); by an edge of a face it does not cross, that face was named.
    for (int a = 0; a < 3; ++a)
      for (int b = a + 1; b < 3; ++b)
        for (int side_a = 0; side_a < 2; ++side_a)
          for (int side_b = 0; side_b < 2; ++side_b) {
            if (!crossed[a][side_a] || !crossed[b][side_b]) continue;
            std::array<int32_t, 3> fixed = {-1, -1, -1};
            fixed[a] = side_a ? last[a] : 0;
            fixed[b] = side_b ? last[b] : 0;
            const BoxPartContact c = box_part_contact(grid, sdf, closed, fixed, near);
            if (c.near_node >= 0)
              add_place("edge " + box_face_name(a, side_a) + box_face_name(b, side_b), c.near_node);
          }
    if (places.empty()) continue;
    warnings.push_back("cutter '" + cutters.inputs[cutters.source[p]].name +
                       "' comes within half a cell of the box without crossing it (touching it, "
                       "or apart by less than the cells resolve) at " +
                       places +
                       ": the block is pinched there, so the hexes near it may be poor or "
                       "invalid; let the cutter cross the box there, move it or the box, or use "
                       "more cells");
  }
}

Status check_self_intersections(const CutterPieces& cutters, Keep keep,
                                std::vector<std::string>& warnings) {
  for (size_t p = 0; p < cutters.pieces.size(); ++p) {
    const TriSurface& piece = cutters.pieces[p];
    const TriSurface& input = cutters.inputs[cutters.source[p]];
    const SelfIntersections found = find_self_intersections(piece);
    const std::string cutter = "cutter '" + input.name + "'";
    if (found.pairs == 0) {
      if (!found.complete)
        warnings.push_back(cutter +
                           ": too many overlapping triangles to check for self-intersection");
      continue;
    }
    const auto [a, b] = found.first[0];
    const InputTriangle ta = triangle_in(cutters, p, a), tb = triangle_in(cutters, p, b);
    const auto name = [&](const InputTriangle& t) { return cutters.inputs[t.input].name; };
    const std::string pair =
        ta.input == tb.input
            ? "cutter '" + name(ta) + "' is self-intersecting: its triangles " +
                  std::to_string(ta.triangle) + " and " + std::to_string(tb.triangle)
            : "cutters '" + name(ta) + "' and '" + name(tb) +
                  "' (walls of one hollow solid) intersect: triangle " +
                  std::to_string(ta.triangle) + " of the first and triangle " +
                  std::to_string(tb.triangle) + " of the second";
    const std::string where = pair + " cross near " + point_text(centroid(piece, a)) + " (" +
                              (found.complete ? "" : "at least ") + std::to_string(found.pairs) +
                              (found.pairs == 1 ? " pair" : " pairs") + " in all)";
    if (!piece.closed) {
      warnings.push_back(where + "; it folds over itself, so its sides may be mixed up there");
    } else if (keep == Keep::kAll) {
      warnings.push_back(where + "; its inside is ambiguous, so the regions may be wrong there");
    } else {
      return Status::error(where + ": a closed cutter that crosses itself has no well-defined " +
                           "inside to keep or remove (repair it, or use keep all)");
    }
  }
  return Status();
}

}  // namespace hexcut
