#include "core/narrow_parts.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <numeric>

#include "core/point_text.h"
#include "core/portable_math.h"

namespace hexcut {
namespace {

constexpr int32_t kReach = 2;  // cells from a part's nodes within which a poor hex is counted
// A run of nodes along an axis crosses a thin part where the surface's normals at its two
// ends are within 60 degrees of opposite.
constexpr double kFacingCosine = 0.5;

// The angle between two vectors, in degrees (the same bits in every build).
double degrees_between(const Vec3& a, const Vec3& b) { return 180 / M_PI * portable_angle(a, b); }

std::string fixed_text(double value, int decimals) {
  char text[24];
  std::snprintf(text, sizeof text, "%.*f", decimals, value);
  return text;
}

// Narrow parts keyed by pair of pieces (a * n + b, a < b), then by piece and box face
// (n * n + 6 * p + face), then by piece and side (n * n + 6 * n + 2 * p + front), created when
// first met.
class PartTable {
 public:
  explicit PartTable(const CutterPieces& cutters) : cutters_(cutters), n_(cutters.pieces.size()) {
    index_.assign(n_ * n_ + 8 * n_, -1);
  }
  void add_wedge(size_t a, size_t b, int32_t node, double degrees) {
    add(a * n_ + b, NarrowPart::Kind::kWedge, node, degrees,
        [&] { return "cutters '" + name(a) + "' and '" + name(b) + "'"; });
  }
  void add_face_wedge(size_t p, int face, int32_t node, double degrees) {
    add(n_ * n_ + 6 * p + face, NarrowPart::Kind::kWedge, node, degrees, [&] {
      return "cutter '" + name(p) + "' and the box face " + box_face_name(face / 2, face % 2);
    });
  }
  void add_thin(size_t p, bool front, int32_t node, double cells) {
    add(n_ * n_ + 6 * n_ + 2 * p + front, NarrowPart::Kind::kThin, node, cells, [&] {
      const bool closed = cutters_.pieces[p].closed;
      return std::string(closed ? (front ? "outside" : "inside")
                                : (front ? "in front of" : "behind")) +
             (closed ? " cutter '" : " sheet '") + name(p) + "'";
    });
  }
  std::vector<NarrowPart> take() { return std::move(parts_); }

 private:
  const std::string& name(size_t p) const { return cutters_.inputs[cutters_.source[p]].name; }
  template <class Where>
  void add(size_t key, NarrowPart::Kind kind, int32_t node, double size, Where&& where) {
    if (index_[key] < 0) {
      index_[key] = static_cast<int32_t>(parts_.size());
      parts_.push_back({kind, where(), {}, {}});
    }
    parts_[index_[key]].nodes.push_back(node);
    parts_[index_[key]].sizes.push_back(size);
  }
  const CutterPieces& cutters_;
  size_t n_;
  std::vector<int32_t> index_;
  std::vector<NarrowPart> parts_;
};

// The 27 grid nodes around a node (itself included), and per piece which of them lie behind
// it: a part on given sides of the surfaces lies at the node if one of them does (a cutter
// that only touches the block makes no wedge there).
class NodesAround {
 public:
  NodesAround(const GridSpec& grid, int32_t i, int32_t j, int32_t k) {
    const int32_t last[3] = {grid.nx, grid.ny, grid.nz};
    for (int o = 0; o < 27; ++o) {
      const int32_t q[3] = {i + o % 3 - 1, j + o / 3 % 3 - 1, k + o / 9 - 1};
      bool inside = true;
      for (int axis = 0; axis < 3; ++axis) inside = inside && q[axis] >= 0 && q[axis] <= last[axis];
      if (inside) {
        in_grid_ |= 1u << o;
        node_[o] = grid.node_id(q[0], q[1], q[2]);
      }
    }
  }
  // Bit o: node o lies behind the surface of `field`.
  uint32_t behind(const GridField& field) const {
    uint32_t mask = 0;
    for (int o = 0; o < 27; ++o)
      if ((in_grid_ >> o & 1) && field.sdf[node_[o]] < 0) mask |= 1u << o;
    return mask;
  }
  // Whether a node lies on side sa (+1 in front, -1 behind) of the surface with mask `a`, and
  // on side sb of the one with mask `b`.
  bool lies(uint32_t a, double sa, uint32_t b, double sb) const {
    const uint32_t on_a = sa < 0 ? a : ~a, on_b = sb < 0 ? b : ~b;
    return (in_grid_ & on_a & on_b) != 0;
  }
  bool lies(uint32_t a, double sa) const { return lies(a, sa, 0, 1); }

 private:
  uint32_t in_grid_ = 0;
  int32_t node_[27] = {};
};

// The wedges between two pieces, and between a piece and the face its nodes lie on.
void find_wedges(const CutterPieces& cutters, const std::vector<uint8_t>& changing,
                 const GridSpec& grid, const std::vector<GridField>& fields,
                 const std::vector<SurfaceQuery>& queries, PartTable& table) {
  const double near = grid.spacing().minCoeff();
  const size_t n = cutters.pieces.size();
  const int32_t last[3] = {grid.nx, grid.ny, grid.nz};
  std::vector<int32_t> close_by;
  std::vector<Vec3> normal(n);
  std::vector<uint32_t> behind(n);  // per piece: NodesAround::behind
  for (int32_t k = 0; k <= grid.nz; ++k)
    for (int32_t j = 0; j <= grid.ny; ++j)
      for (int32_t i = 0; i <= grid.nx; ++i) {
        const int32_t node = grid.node_id(i, j, k);
        close_by.clear();
        for (size_t p = 0; p < n; ++p)
          if (changing[p] && std::abs(fields[p].sdf[node]) < near)
            close_by.push_back(static_cast<int32_t>(p));
        const int32_t ijk[3] = {i, j, k};
        bool on_face = false;
        for (int axis = 0; axis < 3; ++axis)
          on_face = on_face || ijk[axis] == 0 || ijk[axis] == last[axis];
        if (close_by.empty() || (close_by.size() < 2 && !on_face)) continue;
        const NodesAround around(grid, i, j, k);
        const Vec3 x = grid.node_position(i, j, k);
        for (int32_t p : close_by) {
          normal[p] = queries[p].closest(x).normal;
          behind[p] = around.behind(fields[p]);
        }
        for (size_t u = 0; u < close_by.size(); ++u) {
          const int32_t a = close_by[u];
          for (size_t v = u + 1; v < close_by.size(); ++v) {
            const int32_t b = close_by[v];
            // Behind two closed pieces lies their union: only the part in front of both.
            const bool both_closed = cutters.pieces[a].closed && cutters.pieces[b].closed;
            double wedge = 180;
            for (double sa : {1.0, -1.0})
              for (double sb : {1.0, -1.0})
                if ((!both_closed || (sa > 0 && sb > 0)) &&
                    around.lies(behind[a], sa, behind[b], sb))
                  wedge = std::min(wedge, 180 - degrees_between(sa * normal[a], sb * normal[b]));
            if (wedge < kShallowWedgeDegrees) table.add_wedge(a, b, node, wedge);
          }
          for (int axis = 0; axis < 3; ++axis)
            for (int side = 0; side < 2; ++side) {
              if (ijk[axis] != (side ? last[axis] : 0)) continue;
              // The block lies behind its outward normal.
              const Vec3 inward = (side ? -1.0 : 1.0) * Vec3::Unit(axis);
              double wedge = 180;
              for (double sa : {1.0, -1.0})
                if (around.lies(behind[a], sa))
                  wedge = std::min(wedge, 180 - degrees_between(sa * normal[a], inward));
              if (wedge < kShallowWedgeDegrees)
                table.add_face_wedge(a, 2 * axis + side, node, wedge);
            }
        }
      }
}

// The nodes near a piece in a run of one or two along an axis between nodes across it.
void find_thin_parts(const CutterPieces& cutters, const std::vector<uint8_t>& changing,
                     const GridSpec& grid, const std::vector<GridField>& fields,
                     const std::vector<SurfaceQuery>& queries, PartTable& table) {
  const Vec3 spacing = grid.spacing();
  const double near = spacing.minCoeff(), on = 1e-6 * near;
  const int32_t count[3] = {grid.nx + 1, grid.ny + 1, grid.nz + 1};
  const int32_t step[3] = {1, grid.nx + 1, (grid.nx + 1) * (grid.ny + 1)};
  for (size_t p = 0; p < cutters.pieces.size(); ++p) {
    if (!changing[p]) continue;
    const std::vector<double>& sdf = fields[p].sdf;
    for (int32_t k = 0; k <= grid.nz; ++k)
      for (int32_t j = 0; j <= grid.ny; ++j)
        for (int32_t i = 0; i <= grid.nx; ++i) {
          const int32_t node = grid.node_id(i, j, k);
          const double d = sdf[node];
          // A node on the surface lies in no part.
          if (!(std::abs(d) < near) || std::abs(d) <= on) continue;
          const int32_t ijk[3] = {i, j, k};
          const double side = d < 0 ? -1 : 1;
          double cells = INFINITY;
          for (int axis = 0; axis < 3; ++axis) {
            // The first node across on each side, within two steps, and its distance to the
            // surface (the surface lies at least that far from it along the axis).
            int32_t steps[2] = {0, 0};
            double beyond[2] = {0, 0};
            for (int dir = 0; dir < 2; ++dir)
              for (int32_t s = 1; s <= 2 && !steps[dir]; ++s) {
                const int32_t at = ijk[axis] + (dir ? s : -s);
                if (at < 0 || at >= count[axis]) break;
                const double v = side * sdf[node + (dir ? s : -s) * step[axis]];
                if (v < -on) {
                  steps[dir] = s;
                  beyond[dir] = -v;
                }
              }
            // A run of at most two nodes on this side, between two sides of the part that face
            // each other (a convex part's cap is as short along the axes it is tangent to, and
            // its corners along the axes that cut them off).
            if (!steps[0] || !steps[1] || steps[0] + steps[1] > 3) continue;
            Vec3 ends[2];
            for (int dir = 0; dir < 2; ++dir) {
              int32_t at[3] = {i, j, k};
              at[axis] += dir ? steps[dir] : -steps[dir];
              ends[dir] = queries[p].closest(grid.node_position(at[0], at[1], at[2])).normal;
            }
            if (ends[0].dot(ends[1]) > -kFacingCosine) continue;
            const double width = (steps[0] + steps[1]) * spacing[axis] - beyond[0] - beyond[1];
            cells = std::min(cells, std::max(0.0, width) / spacing[axis]);
          }
          if (cells < kThinCells) table.add_thin(p, side > 0, node, cells);
        }
  }
}

}  // namespace

double NarrowPart::narrowest() const { return *std::min_element(sizes.begin(), sizes.end()); }

std::vector<NarrowPart> find_narrow_parts(const CutterPieces& cutters,
                                          const std::vector<uint8_t>& changing,
                                          const GridSpec& grid,
                                          const std::vector<GridField>& fields,
                                          const std::vector<SurfaceQuery>& queries) {
  PartTable table(cutters);
  find_wedges(cutters, changing, grid, fields, queries, table);
  find_thin_parts(cutters, changing, grid, fields, queries, table);
  return table.take();
}

void explain_poor_hexes(const std::vector<NarrowPart>& parts, const GridSpec& grid,
                        const HexMesh& mesh, const std::vector<CellField>& cell_fields,
                        std::vector<std::string>& warnings) {
  if (parts.empty()) return;
  const CellField* invalid = nullptr;
  const CellField* scaled_jacobian = nullptr;
  for (const CellField& f : cell_fields) {
    if (f.name == "invalid") invalid = &f;
    if (f.name == "scaled_jacobian") scaled_jacobian = &f;
  }
  if (!invalid || !scaled_jacobian) return;
  const bool any_invalid =
      std::any_of(invalid->values.begin(), invalid->values.end(), [](double v) { return v != 0; });
  std::vector<int32_t> poor;
  for (int32_t h = 0; h < mesh.num_hexes(); ++h)
    if (any_invalid ? invalid->values[h] != 0 : scaled_jacobian->values[h] < kPoorScaledJacobian)
      poor.push_back(h);
  // The tables below take 8 bytes per grid node: not for a mesh with no poor hex.
  if (poor.empty()) return;
  // Each grid node's part: the narrowest of those it belongs to, by the fraction of its limit.
  auto narrowness = [&](int32_t c) {
    return parts[c].narrowest() /
           (parts[c].kind == NarrowPart::Kind::kWedge ? kShallowWedgeDegrees : kThinCells);
  };
  std::vector<int32_t> order(parts.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(),
                   [&](int32_t a, int32_t b) { return narrowness(a) < narrowness(b); });
  std::vector<int32_t> part_of(static_cast<size_t>(grid.num_nodes()), -1),
      index_in_part(static_cast<size_t>(grid.num_nodes()), -1);
  for (auto c = order.rbegin(); c != order.rend(); ++c)
    for (size_t m = 0; m < parts[*c].nodes.size(); ++m) {
      part_of[parts[*c].nodes[m]] = *c;
      index_in_part[parts[*c].nodes[m]] = static_cast<int32_t>(m);
    }
  // The poor hexes per part: the nearest of its nodes within kReach cells of the hex's centre.
  const Vec3 spacing = grid.spacing();
  const int32_t last[3] = {grid.nx, grid.ny, grid.nz};
  std::vector<int64_t> poor_near(parts.size(), 0);
  std::vector<int32_t> narrowest_near(parts.size(), -1);  // index into the part's nodes
  for (int32_t h : poor) {
    Vec3 centre = Vec3::Zero();
    for (int k = 0; k < 8; ++k) centre += mesh.node(mesh.hex(h)[k]) / 8;
    const Vec3 at = (centre - grid.box.lo).cwiseQuotient(spacing);
    int32_t first[3], end[3];
    for (int a = 0; a < 3; ++a) {
      const auto nearest = static_cast<int32_t>(std::lround(at[a]));
      first[a] = std::max(0, nearest - kReach);
      end[a] = std::min(last[a], nearest + kReach);
    }
    int32_t best = -1;
    double best_distance = INFINITY;
    for (int32_t k = first[2]; k <= end[2]; ++k)
      for (int32_t j = first[1]; j <= end[1]; ++j)
        for (int32_t i = first[0]; i <= end[0]; ++i) {
          const int32_t node = grid.node_id(i, j, k);
          const double d = (Vec3(i, j, k) - at).squaredNorm();
          if (part_of[node] >= 0 && d < best_distance) {
            best = node;
            best_distance = d;
          }
        }
    if (best < 0) continue;
    const int32_t c = part_of[best], m = index_in_part[best];
    ++poor_near[c];
    if (narrowest_near[c] < 0 || parts[c].sizes[m] < parts[c].sizes[narrowest_near[c]])
      narrowest_near[c] = m;
  }
  const std::string poor_limit = number_text(kPoorScaledJacobian);
  const std::string what =
      any_invalid ? "invalid hexes" : "hexes below scaled Jacobian " + poor_limit;
  for (int32_t c : order) {
    if (poor_near[c] == 0) continue;
    const NarrowPart& part = parts[c];
    const double size = part.sizes[narrowest_near[c]];
    const auto [i, j, k] = grid.node_ijk(part.nodes[narrowest_near[c]]);
    const std::string near = " near " + point_text(grid.node_position(i, j, k));
    const std::string why =
        part.kind == NarrowPart::Kind::kWedge
            ? part.where +
                  " meet at a shallow angle: the part between them narrows to a wedge of " +
                  fixed_text(size, 1) + " degrees" + near + ", and no hex across a wedge below " +
                  number_text(kShallowWedgeDegrees) + " degrees reaches " + poor_limit +
                  "; let them cross more steeply, move them apart, or use more cells"
            : "the part " + part.where + " is thinner than " + number_text(kThinCells) +
                  " cells: " + fixed_text(size, 2) + " cells across" + near +
                  ", too thin for the hexes to turn in; use more cells";
    warnings.push_back(std::to_string(poor_near[c]) + " of the " + std::to_string(poor.size()) +
                       " " + what + " lie within " + std::to_string(kReach) + " cells of where " +
                       why);
  }
}

}  // namespace hexcut
