#include "core/fit_mesh.h"

#include <algorithm>
#include <array>
#include <cmath>

#include "core/buffer_layers.h"
#include "core/quality_metrics.h"
#include "core/union_find.h"

namespace hexcut {
namespace {

// A face between two grid cells with different codes. cell[0] is the lower cell along the
// axis, cell[1] the upper; local[s] is the face's index in kHexFaces for cell[s].
struct InterfaceFace {
  int32_t cell[2];
  int8_t local[2];
};

// Two cutters meeting at less than about 35 degrees between their normals form no crease.
constexpr double kSharpCosine = 0.81915204428899178968;  // cos(35 degrees)
// Cutters of different sides that cross at 15 degrees or more everywhere they meet are
// pillowed a sheet each: the corner hexes along their curve then span wedges of 15 to 165
// degrees (scaled Jacobian up to sin 15 = 0.26 at worst), where one sheet per region gives the
// two buffer hexes of an acute wedge half its angle each.
constexpr double kClearCrossingCosine = 0.96592582628906827;  // cos(15 degrees)

// A fitted cell is acceptable unless it is degenerate or two of its corners have come closer
// than this many cell sizes. Inverted cells are left to the smoother, which untangles them
// (most snaps invert a few), but it cannot pull apart nodes that pile up on one point.
constexpr double kMinCornerGap = 0.05;
// Rounds of halving a node's move before it goes back to its grid position.
constexpr int kRetreatHalvings = 6;

// Flat only to round-off: the snaps put nodes exactly on the cutters' planes, and the smoother
// opens the nearly flat cells that leaves (halving those snaps too, with the check's kFlatFrame,
// moved the minimum of 607 of 1062 cuts of turned cubes by more than 0.005, 308 of them down,
// and made one INVALID).
constexpr double kSnapFlatFrame = 1e-12;

bool cell_acceptable(const HexCorners& corners, double min_gap) {
  for (int a = 0; a < 8; ++a)
    for (int b = a + 1; b < 8; ++b)
      if ((corners[a] - corners[b]).squaredNorm() < min_gap * min_gap) return false;
  return !hex_validity(corners, kSnapFlatFrame).degenerate;
}

// kHexFaces index of the +axis and -axis faces of a grid cell.
constexpr int8_t kUpperFace[3] = {3, 4, 1};
constexpr int8_t kLowerFace[3] = {5, 2, 0};

// Keeps the hexes h for which keep(h) holds, in order, in place: no second copy of the arrays
// (at 160^3 cells the grid's hex_verts alone take 130 MB). keep(h) is called in order and may
// read hex h, which is not yet overwritten.
template <class KeepHex>
void keep_hexes_where(HexMesh& mesh, KeepHex&& keep) {
  size_t kept = 0;
  for (int32_t h = 0; h < mesh.num_hexes(); ++h) {
    if (!keep(h)) continue;
    std::copy_n(mesh.hex_verts.begin() + 8 * static_cast<size_t>(h), 8,
                mesh.hex_verts.begin() + 8 * kept);
    mesh.hex_region[kept++] = mesh.hex_region[h];
  }
  mesh.hex_verts.resize(8 * kept);
  mesh.hex_region.resize(kept);
}

// Gives back the capacity of an array that is more than half unused (the grid's arrays once
// most cells are removed), which the mesh would otherwise hold to the end. (Not for less: the
// copy costs more time, in page faults, than the spare memory is worth.)
template <class T>
void release_spare(std::vector<T>& v) {
  if (v.capacity() > 2 * v.size()) v.shrink_to_fit();
}

// Drops the nodes no hex uses (with their constraints), renumbering the rest in order.
void remove_unused_nodes(FittedMesh& out) {
  HexMesh& mesh = out.mesh;
  std::vector<int32_t> new_id(mesh.num_nodes(), -1);
  for (int32_t& node : mesh.hex_verts) new_id[node] = 0;
  int32_t next = 0;
  for (int32_t n = 0; n < mesh.num_nodes(); ++n) {
    if (new_id[n] < 0) continue;
    new_id[n] = next;
    mesh.set_node(next, mesh.node(n));
    out.constraints[next] = out.constraints[n];
    ++next;
  }
  mesh.positions.resize(3 * static_cast<size_t>(next));
  out.constraints.resize(next);
  for (int32_t& node : mesh.hex_verts) node = new_id[node];
  release_spare(mesh.positions);
  release_spare(mesh.hex_verts);
  release_spare(mesh.hex_region);
  release_spare(out.constraints);
}

class Fitter {
 public:
  Fitter(const GridSpec& grid, const CellLabels& labels, const std::vector<GridField>& fields,
         const std::vector<SideField>& sides, const UnionBoundary& unions,
         const ProjectionSurfaces& projection, const FitOptions& options)
      : grid_(grid),
        code_(labels.code),
        fields_(fields),
        sides_(sides),
        projection_(projection),
        surfaces_(projection.patches()),
        options_(options),
        corner_offset_(grid.cell_corner_offsets()),
        union_(unions) {}

  FittedMesh run(const std::function<void()>& moves_done) {
    FittedMesh out;
    out.mesh = make_grid_mesh(grid_);
    out.constraints.resize(out.mesh.num_nodes());
    for (int32_t n = 0; n < out.mesh.num_nodes(); ++n)
      out.constraints[n].planes = box_planes_of(out.mesh.node(n), grid_.box);
    find_interfaces(out.constraints);
    sheet_of_patch_.assign(projection_.num_patches(), 0);
    if (options_.sheet_per_crossing_cutter) assign_sheets(out.constraints);
    out.crossing_sheets = std::any_of(sheet_of_patch_.begin(), sheet_of_patch_.end(),
                                      [](int32_t sheet) { return sheet != 0; });
    release_folded_quads(out.constraints);
    snap_nodes(out);
    std::sort(beyond_crease_.begin(), beyond_crease_.end());
    spread_curve_nodes(out);
    retreat_from_bad_cells(out.mesh, out.constraints);
    // The grid mesh's hexes are the cells in order: each gets its code, and the kept stay.
    HexMesh& mesh = out.mesh;
    std::copy(code_.begin(), code_.end(), mesh.hex_region.begin());
    keep_hexes_where(mesh, [&](int32_t h) {
      return code_is_kept(static_cast<uint8_t>(mesh.hex_region[h]), options_.keep);
    });
    out.removed_hexes = static_cast<int64_t>(grid_.num_cells()) - mesh.num_hexes();
    moves_done();
    if (options_.buffer) insert_buffer_layers(out);
    remove_unused_nodes(out);
    return out;
  }

 private:
  int32_t cell_node(int32_t cell, int corner) const {
    const auto [i, j, k] = grid_.cell_ijk(cell);
    return grid_.node_id(i, j, k) + corner_offset_[corner];
  }

  bool face_is_interface(int32_t a, int32_t b) const {
    return code_[a] != code_[b] &&
           (code_is_kept(code_[a], options_.keep) || code_is_kept(code_[b], options_.keep));
  }

  // The patch that a face between cells of codes differing in side `f` lies on: of the cutter
  // whose surface is the union's boundary there (smallest distance), the patch nearest the
  // face's centre.
  int surface_of_face(int f, const int32_t nodes[4]) const {
    const SideField& side = sides_[f];
    int best = side.cutters[0];
    double best_value = INFINITY;
    for (int32_t c : side.cutters) {
      double sum = 0;
      for (int q = 0; q < 4; ++q) sum += fields_[c].sdf[nodes[q]];
      if (sum < best_value) {
        best_value = sum;
        best = c;
      }
    }
    Vec3 centre = Vec3::Zero();
    for (int q = 0; q < 4; ++q) centre += node_position(nodes[q]) / 4;
    return patch_near(best, centre);
  }

  int patch_near(int32_t cutter, const Vec3& p) const { return union_.patch_near(cutter, p); }

  Vec3 node_position(int32_t node) const {
    const auto [i, j, k] = grid_.node_ijk(node);
    return grid_.node_position(i, j, k);
  }

  void find_interfaces(std::vector<NodeConstraint>& constraints) {
    const int32_t n[3] = {grid_.nx, grid_.ny, grid_.nz};
    for (int axis = 0; axis < 3; ++axis)
      for (int32_t k = 0; k < grid_.nz; ++k)
        for (int32_t j = 0; j < grid_.ny; ++j)
          for (int32_t i = 0; i < grid_.nx; ++i) {
            int32_t q[3] = {i, j, k};
            if (q[axis] + 1 >= n[axis]) continue;
            const int32_t a = grid_.cell_id(i, j, k);
            ++q[axis];
            const int32_t b = grid_.cell_id(q[0], q[1], q[2]);
            if (!face_is_interface(a, b)) continue;
            InterfaceFace face{{a, b}, {kUpperFace[axis], kLowerFace[axis]}};
            faces_.push_back(face);
            int32_t nodes[4];
            for (int v = 0; v < 4; ++v) nodes[v] = cell_node(a, kHexFaces[face.local[0]][v]);
            const uint8_t differing = code_[a] ^ code_[b];
            face_surface_.push_back(-1);
            for (int f = 0; f < static_cast<int>(sides_.size()); ++f) {
              if (!(differing & (1 << f))) continue;
              const int s = surface_of_face(f, nodes);
              if (face_surface_.back() < 0) face_surface_.back() = s;
              for (int32_t node : nodes) {
                NodeConstraint& c = constraints[node];
                // More constraints than dimensions: the node stays pinned where it is.
                if (!c.has_surface(s) && c.constrained_dimensions() < 3) c.add_surface(s);
              }
            }
          }
  }

  // The sheet of each patch (see core/buffer_layers.h): cutters that meet other than in a clear
  // crossing of two sides (a union's cutters, whose inside is re-entrant at their curve and
  // which may touch tangentially; cutters meeting at a shallow angle, where a corner hex would
  // be flat) share a sheet. Those with no clear crossing keep sheet 0, as a single cutter does.
  void assign_sheets(const std::vector<NodeConstraint>& constraints) {
    const int32_t num_cutters = static_cast<int32_t>(fields_.size());
    const std::vector<int32_t> side = side_of_cutters();
    std::vector<int32_t> parent(num_cutters);
    for (int32_t c = 0; c < num_cutters; ++c) parent[c] = c;
    std::vector<std::array<int32_t, 2>> crossings;
    for (int32_t n = 0; n < static_cast<int32_t>(constraints.size()); ++n) {
      const NodeConstraint& c = constraints[n];
      for (int i = 0; i < c.num_surfaces; ++i)
        for (int j = i + 1; j < c.num_surfaces; ++j) {
          const int32_t a = projection_.cutter_of(c.surfaces[i]);
          const int32_t b = projection_.cutter_of(c.surfaces[j]);
          if (a == b) continue;
          if (side[a] != side[b] && crosses_clearly(node_position(n), c.surfaces[i], c.surfaces[j]))
            crossings.push_back({a, b});
          else
            parent[find_root(parent, a)] = find_root(parent, b);
        }
    }
    std::vector<bool> crosses(num_cutters, false);
    for (const auto& [a, b] : crossings) {
      const int32_t ra = find_root(parent, a), rb = find_root(parent, b);
      if (ra != rb) crosses[ra] = crosses[rb] = true;
    }
    for (int32_t p = 0; p < projection_.num_patches(); ++p) {
      const int32_t root = find_root(parent, projection_.cutter_of(p));
      sheet_of_patch_[p] = crosses[root] ? 1 + root : 0;
    }
  }

  // Per cutter, its side field: the bit of the cell codes it sets (-1 for none).
  std::vector<int32_t> side_of_cutters() const {
    std::vector<int32_t> side(fields_.size(), -1);
    for (size_t f = 0; f < sides_.size(); ++f)
      for (int32_t c : sides_[f].cutters) side[c] = static_cast<int32_t>(f);
    return side;
  }

  // Per sheet, the code bits of its cutters' sides (see BufferOptions::side_bits_of_sheet).
  std::vector<uint8_t> side_bits_of_sheets() const {
    const std::vector<int32_t> side = side_of_cutters();
    std::vector<uint8_t> bits(fields_.size() + 1, 0);  // sheets are 0 and 1 + a cutter
    for (int32_t p = 0; p < projection_.num_patches(); ++p) {
      const int32_t f = side[projection_.cutter_of(p)];
      if (f >= 0) bits[sheet_of_patch_[p]] |= static_cast<uint8_t>(1 << f);
    }
    return bits;
  }

  // Whether patches p and q cross at 15 degrees or more at the point of their curve nearest x.
  bool crosses_clearly(const Vec3& x, int32_t p, int32_t q) const {
    NodeConstraint curve;
    curve.add_surface(p);
    curve.add_surface(q);
    const Vec3 at = project_to_constraint(x, curve, surfaces_, grid_.box);
    return std::abs(surfaces_[p].closest(at).normal.dot(surfaces_[q].closest(at).normal)) <=
           kClearCrossingCosine;
  }

  // Where a feature curve turns a corner of the grid's staircase, three nodes of one quad
  // (or all four) are nodes of that curve: projected onto it the quad would fold flat. The
  // corner node is released from the curve onto the quad's own surface; of four, two
  // opposite ones are, leaving the curve along the quad's diagonal. On a crease, the corner
  // node goes onto the other patch instead: the quad's own patch ends at the crease, where the
  // node would stop, and the quad then folds along its diagonal, as the crease does. (Nodes on
  // two different curves, as across a strip one cell wide, fold nothing; nor does a curve of
  // cutters in different sheets, which pillow it.)
  void release_folded_quads(std::vector<NodeConstraint>& constraints) const {
    for (const InterfaceFace& face : faces_) {
      int32_t quad[4];
      for (int v = 0; v < 4; ++v) quad[v] = cell_node(face.cell[0], kHexFaces[face.local[0]][v]);
      // Whether the quad's corners v and w lie on one curve (hold two surfaces of one sheet in
      // common). A corner with its neighbours on two different curves (as at a box's corner)
      // folds nothing.
      auto on_one_curve = [&](int v, int w) {
        const NodeConstraint &a = constraints[quad[v & 3]], &b = constraints[quad[w & 3]];
        int32_t shared[3];
        int count = 0;
        for (int i = 0; i < a.num_surfaces; ++i)
          if (b.has_surface(a.surfaces[i])) shared[count++] = sheet_of_patch_[a.surfaces[i]];
        for (int i = 0; i < count; ++i)
          for (int j = i + 1; j < count; ++j)
            if (shared[i] == shared[j]) return true;
        return false;
      };
      bool released[4] = {false, false, false, false};
      for (int v = 0; v < 4; ++v) {
        if (!(on_one_curve(v, v + 1) && on_one_curve(v, v + 3) && on_one_curve(v + 1, v + 3)))
          continue;
        NodeConstraint& c = constraints[quad[v]];
        const int32_t own = face_surface_[&face - faces_.data()];
        int32_t keep = own;
        NodeConstraint& opposite = constraints[quad[(v + 2) & 3]];
        if (c.num_surfaces == 2 && projection_.holds_crease(c) && released[(v + 2) & 3] &&
            (opposite.surfaces[0] == c.surfaces[0] || opposite.surfaces[0] == c.surfaces[1])) {
          // Two opposite corners: one goes onto each side of the diagonal left on the curve,
          // each onto the patch nearer to it.
          const int32_t p = c.surfaces[0], q = c.surfaces[1];
          auto nearer_q = [&](int w) {
            const Vec3 x = node_position(quad[w & 3]);
            return surfaces_[p].closest(x).distance - surfaces_[q].closest(x).distance;
          };
          const bool this_onto_q = nearer_q(v) >= nearer_q(v + 2);
          keep = this_onto_q ? q : p;
          opposite.surfaces[0] = this_onto_q ? p : q;
        } else if (c.num_surfaces == 2 && projection_.holds_crease(c)) {
          keep = c.surfaces[0] == own ? c.surfaces[1] : c.surfaces[0];
        }
        released[v] = true;
        c.num_surfaces = 1;
        c.surfaces = {{keep, -1, -1}};
      }
    }
  }

  void snap_nodes(FittedMesh& out) {
    for (int32_t n = 0; n < out.mesh.num_nodes(); ++n) {
      NodeConstraint& c = out.constraints[n];
      if (!c.on_surface()) continue;
      Vec3 p = project_to_constraint(out.mesh.node(n), c, surfaces_, grid_.box);
      // On a union of cutters, a point of one cutter inside another is not on the union's
      // boundary (a node released from a folded quad's curve can be such a point, too).
      union_.move_onto_boundary(c, p, grid_.box);
      // Where two cutters meet at a shallow angle there is no sharp feature to keep (it
      // vanishes where they touch tangentially): the node just lies on the first one.
      if (c.num_surfaces == 2 && surfaces_[c.surfaces[0]].closest(p).normal.dot(
                                     surfaces_[c.surfaces[1]].closest(p).normal) > kSharpCosine) {
        c.num_surfaces = 1;
        p = project_to_constraint(p, c, surfaces_, grid_.box);
      }
      // Projected from beyond its patch's crease, the node stops on the crease without being
      // held there: its quads would fold flat against the curve nodes beside it.
      if (c.num_surfaces == 1 &&
          projection_.on_crease(c.surfaces[0], surfaces_[c.surfaces[0]].closest(out.mesh.node(n))))
        beyond_crease_.push_back(n);
      out.mesh.set_node(n, p);
      ++out.moved_nodes;
    }
  }

  // Nodes projected onto a feature curve can bunch up (neighbours projecting to one point):
  // a few sweeps of Laplacian along the curve, over the quad edges that run along it, spread
  // them out before the buffer layer is placed. The same sweeps pull the nodes stopped on a
  // crease they do not hold into their patch, towards their quad neighbours on it.
  void spread_curve_nodes(FittedMesh& out) const {
    std::vector<std::pair<int32_t, int32_t>> edges;  // along a curve: both ends move
    std::vector<std::pair<int32_t, int32_t>> pulls;  // (node beyond a crease, its neighbour)
    auto beyond_crease = [&](int32_t n) {
      return std::binary_search(beyond_crease_.begin(), beyond_crease_.end(), n);
    };
    for (const InterfaceFace& face : faces_)
      for (int v = 0; v < 4; ++v) {
        const int32_t a = cell_node(face.cell[0], kHexFaces[face.local[0]][v]);
        const int32_t b = cell_node(face.cell[0], kHexFaces[face.local[0]][(v + 1) % 4]);
        const NodeConstraint &ca = out.constraints[a], &cb = out.constraints[b];
        if (ca.num_surfaces >= 2 && ca.within(cb) && cb.within(ca))
          edges.emplace_back(std::min(a, b), std::max(a, b));
        if (beyond_crease(a) && cb.within(ca)) pulls.emplace_back(a, b);
        if (beyond_crease(b) && ca.within(cb)) pulls.emplace_back(b, a);
      }
    std::sort(edges.begin(), edges.end());
    edges.erase(std::unique(edges.begin(), edges.end()), edges.end());
    std::sort(pulls.begin(), pulls.end());
    pulls.erase(std::unique(pulls.begin(), pulls.end()), pulls.end());
    // The nodes that move, ascending, and their sums and counts: few of the grid's nodes.
    std::vector<int32_t> moving;
    for (const auto& [a, b] : edges) moving.insert(moving.end(), {a, b});
    for (const auto& pull : pulls) moving.push_back(pull.first);
    std::sort(moving.begin(), moving.end());
    moving.erase(std::unique(moving.begin(), moving.end()), moving.end());
    // The terms of the sums, found once: (the moving node's index, the neighbour it averages).
    std::vector<std::pair<size_t, int32_t>> terms;
    auto add_term = [&](int32_t n, int32_t neighbour) {
      terms.emplace_back(std::lower_bound(moving.begin(), moving.end(), n) - moving.begin(),
                         neighbour);
    };
    for (const auto& [a, b] : edges) {
      add_term(a, b);
      add_term(b, a);
    }
    for (const auto& [a, b] : pulls) add_term(a, b);
    std::vector<Vec3> sum(moving.size());
    std::vector<int32_t> count(moving.size());
    for (int sweep = 0; sweep < 10; ++sweep) {
      std::fill(count.begin(), count.end(), 0);
      for (const auto& [i, neighbour] : terms) {
        if (count[i]++ == 0) sum[i] = Vec3::Zero();
        sum[i] += out.mesh.node(neighbour);
      }
      for (size_t i = 0; i < moving.size(); ++i) {
        const NodeConstraint& c = out.constraints[moving[i]];
        if (count[i] < 2 || c.is_fixed()) continue;
        out.mesh.set_node(moving[i],
                          project_to_constraint(sum[i] / count[i], c, surfaces_, grid_.box));
      }
    }
  }

  // Snapped nodes can pile up in a kept cell: a surface through or near a grid node pulls the
  // node's neighbours onto it, a node pinned where a box edge meets a surface can land on the
  // next node of the edge. So the moves are made again one node at a time from the grid, each
  // halved while a kept cell around the node would be unacceptable, and dropped after
  // kRetreatHalvings: every kept cell stays acceptable throughout, as the grid's cells are.
  void retreat_from_bad_cells(HexMesh& mesh, const std::vector<NodeConstraint>& constraints) const {
    const double min_gap = kMinCornerGap * grid_.spacing().minCoeff();
    std::vector<int32_t> moved;
    std::vector<Vec3> target;  // per moved node: where it was moved to
    for (int32_t n = 0; n < mesh.num_nodes(); ++n) {
      const Vec3 start = node_position(n);
      if (mesh.node(n) == start) continue;
      moved.push_back(n);
      target.push_back(mesh.node(n));
      mesh.set_node(n, start);
    }
    for (size_t m = 0; m < moved.size(); ++m) {
      const int32_t n = moved[m];
      const Vec3 start = node_position(n);
      std::vector<int32_t> cells;
      const auto [i, j, k] = grid_.node_ijk(n);
      for (int32_t c : grid_.cells_around_node(i, j, k))
        if (c >= 0 && code_is_kept(code_[c], options_.keep)) cells.push_back(c);
      // A node on a crease must not invert a cell either: held on the crease, it could not
      // move back out of the cell to untangle it.
      std::vector<bool> was_inverted;
      if (projection_.holds_crease(constraints[n]))
        for (int32_t c : cells)
          was_inverted.push_back(hex_validity(mesh.corners(c), kSnapFlatFrame).inverted);
      double way = 1;
      for (int halving = 0; halving <= kRetreatHalvings; ++halving, way /= 2) {
        mesh.set_node(n, start + way * (target[m] - start));
        bool acceptable = true;
        for (size_t i = 0; i < cells.size(); ++i) {
          const HexCorners corners = mesh.corners(cells[i]);
          acceptable = acceptable && cell_acceptable(corners, min_gap) &&
                       (was_inverted.empty() || was_inverted[i] ||
                        !hex_validity(corners, kSnapFlatFrame).inverted);
        }
        if (acceptable) break;
        mesh.set_node(n, start);
      }
    }
  }

  // Each kept region's faces on the cutters, in the order of the interface faces.
  void insert_buffer_layers(FittedMesh& out) const {
    std::array<bool, 256> kept_code{};
    for (int32_t region : out.mesh.hex_region) kept_code[region] = true;
    std::vector<RegionBoundary> regions;
    for (int region = 0; region < 256; ++region) {
      if (!kept_code[region]) continue;
      RegionBoundary boundary{region, {}};
      for (size_t f = 0; f < faces_.size(); ++f)
        for (int s = 0; s < 2; ++s) {
          const InterfaceFace& face = faces_[f];
          if (code_[face.cell[s]] != region) continue;
          BoundaryQuad quad;
          for (int v = 0; v < 4; ++v)
            quad.nodes[v] = cell_node(face.cell[s], kHexFaces[face.local[s]][v]);
          quad.patch = face_surface_[f];
          boundary.quads.push_back(quad);
        }
      regions.push_back(std::move(boundary));
    }
    BufferOptions buffer{options_.buffer_thickness * grid_.spacing().minCoeff(), grid_.box,
                         sheet_of_patch_, side_bits_of_sheets()};
    out.buffer_hexes += hexcut::insert_buffer_layers(out.mesh, out.constraints, std::move(regions),
                                                     surfaces_, buffer);
  }

  const GridSpec& grid_;
  const std::vector<uint8_t>& code_;
  const std::vector<GridField>& fields_;
  const std::vector<SideField>& sides_;
  const ProjectionSurfaces& projection_;
  const std::vector<SurfaceQuery>& surfaces_;  // the projection patches
  FitOptions options_;
  std::array<int32_t, 8> corner_offset_;
  const UnionBoundary& union_;
  std::vector<InterfaceFace> faces_;
  std::vector<int32_t> face_surface_;    // per interface face: the (first) patch it lies on
  std::vector<int32_t> sheet_of_patch_;  // see assign_sheets
  std::vector<int32_t> beyond_crease_;   // sorted: nodes on one patch projected onto its crease
};

}  // namespace

FittedMesh fit_mesh(const GridSpec& grid, const CellLabels& labels,
                    const std::vector<GridField>& fields, const std::vector<SideField>& sides,
                    const UnionBoundary& unions, const ProjectionSurfaces& projection,
                    const FitOptions& options, const std::function<void()>& moves_done) {
  return Fitter(grid, labels, fields, sides, unions, projection, options).run(moves_done);
}

void remove_unkept_hexes(FittedMesh& fitted, Keep keep) {
  HexMesh& mesh = fitted.mesh;
  // The buffer hexes follow the cells (see insert_buffer_layers); filtering keeps that order.
  const int32_t first_buffer_hex = mesh.num_hexes() - static_cast<int32_t>(fitted.buffer_hexes);
  fitted.buffer_hexes = 0;
  keep_hexes_where(mesh, [&](int32_t h) {
    const bool buffer = h >= first_buffer_hex;
    if (!code_is_kept(static_cast<uint8_t>(mesh.hex_region[h]), keep)) {
      fitted.removed_hexes += !buffer;
      return false;
    }
    fitted.buffer_hexes += buffer;
    return true;
  });
  remove_unused_nodes(fitted);
}

}  // namespace hexcut
