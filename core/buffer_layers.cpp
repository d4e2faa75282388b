#include "core/buffer_layers.h"

#include <algorithm>
#include <map>
#include <unordered_map>

namespace hexcut {
namespace {

// An edge of a boundary quad: its ends in ascending order, the quad's index and the edge's
// first corner in the quad.
struct QuadEdge {
  int32_t lo, hi, quad, corner;
  bool operator<(const QuadEdge& o) const {
    return lo != o.lo ? lo < o.lo : hi != o.hi ? hi < o.hi : quad < o.quad;
  }
};

QuadEdge quad_edge(const BoundaryQuad& q, int v, int32_t index) {
  const int32_t a = q.nodes[v], b = q.nodes[(v + 1) % 4];
  return {std::min(a, b), std::max(a, b), index, v};
}

// The edges of the quads for which `in` holds, sorted.
template <class In>
std::vector<QuadEdge> edges_of(const std::vector<BoundaryQuad>& quads, In&& in) {
  std::vector<QuadEdge> edges;
  for (int32_t i = 0; i < static_cast<int32_t>(quads.size()); ++i)
    if (in(i))
      for (int v = 0; v < 4; ++v) edges.push_back(quad_edge(quads[i], v, i));
  std::sort(edges.begin(), edges.end());
  return edges;
}

// The first of `edges` between the ends of `e` (its quad ignored), or nullptr.
const QuadEdge* find_edge(const std::vector<QuadEdge>& edges, const QuadEdge& e) {
  const auto it = std::lower_bound(edges.begin(), edges.end(), QuadEdge{e.lo, e.hi, -1, 0});
  return it != edges.end() && it->lo == e.lo && it->hi == e.hi ? &*it : nullptr;
}

class SheetInserter {
 public:
  SheetInserter(HexMesh& mesh, std::vector<NodeConstraint>& constraints,
                const std::vector<SurfaceQuery>& surfaces, const BufferOptions& options,
                const std::vector<RegionBoundary>& regions)
      : mesh_(mesh),
        constraints_(constraints),
        surfaces_(surfaces),
        options_(options),
        num_cells_(mesh.num_hexes()) {
    for (const RegionBoundary& r : regions)
      for (int32_t sheet : sheets_of(r)) ++regions_on_side_[{sheet, side_of(r, sheet)}];
  }

  int64_t added() const { return mesh_.num_hexes() - num_cells_; }

  void pillow_region(RegionBoundary& region) {
    for (int32_t sheet : sheets_of(region)) pillow_sheet(region, sheet);
  }

 private:
  int32_t sheet_of(const BoundaryQuad& q) const { return options_.sheet_of_patch[q.patch]; }

  // The sheets of the region's faces, ascending.
  std::vector<int32_t> sheets_of(const RegionBoundary& region) const {
    std::vector<int32_t> sheets;
    for (const BoundaryQuad& q : region.quads) sheets.push_back(sheet_of(q));
    std::sort(sheets.begin(), sheets.end());
    sheets.erase(std::unique(sheets.begin(), sheets.end()), sheets.end());
    return sheets;
  }

  int side_of(const RegionBoundary& region, int32_t sheet) const {
    return region.region & options_.side_bits_of_sheet[sheet];
  }

  // The node's copy in the sheet being pillowed: the one another region on the same side of
  // the sheet made, or a new one.
  int32_t copy(int32_t node) {
    if (copy_of_[node] >= 0) return copy_of_[node];
    touched_.push_back(node);
    if (sharing_) {
      const uint64_t key = static_cast<uint64_t>(node) << 32 | static_cast<uint64_t>(side_key_);
      const auto [it, added] = shared_copies_.try_emplace(key, mesh_.num_nodes());
      if (!added) return copy_of_[node] = it->second;
    }
    copy_of_[node] = mesh_.add_node(mesh_.node(node));
    NodeConstraint planes_only;
    planes_only.planes = constraints_[node].planes;
    constraints_.push_back(planes_only);
    inward_.push_back(Vec3::Zero());
    return copy_of_[node];
  }

  // A copy of every node of the region's faces in `sheet`, used by the region's hexes, and a
  // hex between each of those faces and its copy; where such a face meets one of the region's
  // other faces, the new hex's side face joins them (it lies on that face's surface).
  void pillow_sheet(RegionBoundary& region, int32_t sheet) {
    std::vector<BoundaryQuad>& quads = region.quads;
    const int32_t num_quads = static_cast<int32_t>(quads.size());
    const int32_t first_copy = mesh_.num_nodes(), first_sheet_hex = mesh_.num_hexes();
    copy_of_.resize(first_copy, -1);  // the nodes earlier sheets added have none yet
    inward_.clear();
    // Copies are kept for sharing only where another region lies on the same side.
    const int side = side_of(region, sheet);
    sharing_ = regions_on_side_.at({sheet, side}) > 1;
    side_key_ = static_cast<uint32_t>(sheet) << 8 | static_cast<uint32_t>(side);
    auto in_sheet = [&](int32_t i) { return sheet_of(quads[i]) == sheet; };
    for (int32_t i = 0; i < num_quads; ++i) {
      if (!in_sheet(i)) continue;
      const auto& q = quads[i].nodes;
      // Counter-clockwise seen from outside the region: the normal points out.
      const Vec3 area =
          (mesh_.node(q[2]) - mesh_.node(q[0])).cross(mesh_.node(q[3]) - mesh_.node(q[1]));
      int32_t copies[4];
      for (int v = 0; v < 4; ++v) {
        copies[v] = copy(q[v]);
        // A shared copy stays where the region that made it put it.
        if (copies[v] >= first_copy) inward_[copies[v] - first_copy] -= area;
      }
      mesh_.hex_verts.insert(mesh_.hex_verts.end(),
                             {copies[0], copies[1], copies[2], copies[3], q[0], q[1], q[2], q[3]});
      mesh_.hex_region.push_back(region.region);
    }
    const std::vector<BoundaryQuad> joins = side_faces(quads, in_sheet);
    // The region's hexes, cells and earlier sheets' buffer hexes, and its other faces now use
    // the copies; a copy of a node on the region's faces in other sheets lies on their
    // surfaces: the sheet ends on them.
    for (int32_t h = 0; h < first_sheet_hex; ++h) {
      if (mesh_.hex_region[h] != region.region) continue;
      for (int k = 0; k < 8; ++k) use_copy(mesh_.hex_verts[8 * static_cast<size_t>(h) + k]);
    }
    for (int32_t i = 0; i < num_quads; ++i)
      if (!in_sheet(i))
        for (int32_t& node : quads[i].nodes) {
          if (copy_of_[node] >= 0) constraints_[copy_of_[node]].add_surface(quads[i].patch);
          use_copy(node);
        }
    quads.insert(quads.end(), joins.begin(), joins.end());
    const double thickness = options_.thickness;
    for (size_t i = 0; i < inward_.size(); ++i) {
      const int32_t c = first_copy + static_cast<int32_t>(i);
      const NodeConstraint& constraint = constraints_[c];
      Vec3 p = step_within_box(mesh_.node(c), thickness * inward_[i].normalized(),
                               constraint.planes, options_.box);
      if (constraint.on_surface())
        p = project_to_constraint(p, constraint, surfaces_, options_.box);
      mesh_.set_node(c, p);
    }
    for (int32_t node : touched_) copy_of_[node] = -1;
    touched_.clear();
  }

  // The side faces of the new hexes on the rim of the sheet's faces that meet the region's
  // other faces, counter-clockwise seen from outside, each on the surface of the face it meets.
  template <class InSheet>
  std::vector<BoundaryQuad> side_faces(const std::vector<BoundaryQuad>& quads,
                                       InSheet&& in_sheet) const {
    std::vector<BoundaryQuad> joins;
    const std::vector<QuadEdge> others = edges_of(quads, [&](int32_t i) { return !in_sheet(i); });
    if (others.empty()) return joins;
    const std::vector<QuadEdge> own = edges_of(quads, in_sheet);
    for (size_t e = 0; e < own.size(); ++e) {
      const bool shared =
          (e > 0 && own[e - 1].lo == own[e].lo && own[e - 1].hi == own[e].hi) ||
          (e + 1 < own.size() && own[e + 1].lo == own[e].lo && own[e + 1].hi == own[e].hi);
      const QuadEdge* other = shared ? nullptr : find_edge(others, own[e]);
      if (!other) continue;
      const auto& q = quads[own[e].quad].nodes;
      const int32_t a = q[own[e].corner], b = q[(own[e].corner + 1) % 4];
      joins.push_back({{b, a, copy_of_[a], copy_of_[b]}, quads[other->quad].patch});
    }
    return joins;
  }

  void use_copy(int32_t& node) const {
    if (node < static_cast<int32_t>(copy_of_.size()) && copy_of_[node] >= 0) node = copy_of_[node];
  }

  HexMesh& mesh_;
  std::vector<NodeConstraint>& constraints_;
  const std::vector<SurfaceQuery>& surfaces_;
  const BufferOptions& options_;
  const int32_t num_cells_;
  std::vector<int32_t> copy_of_;  // per node before the sheet: its copy, or -1
  std::vector<Vec3> inward_;      // per copy: the area-weighted normal into the region
  std::vector<int32_t> touched_;  // the nodes copied: their copy_of_ is reset after the sheet
  // How many regions have faces in each (sheet, side), and the copies made where more than
  // one do, by node, sheet and side; whether the sheet being pillowed is such, and its key.
  std::map<std::pair<int32_t, int>, int> regions_on_side_;
  std::unordered_map<uint64_t, int32_t> shared_copies_;
  bool sharing_ = false;
  uint32_t side_key_ = 0;
};

}  // namespace

int64_t insert_buffer_layers(HexMesh& mesh, std::vector<NodeConstraint>& constraints,
                             std::vector<RegionBoundary> regions,
                             const std::vector<SurfaceQuery>& surfaces,
                             const BufferOptions& options) {
  // Room for a hex per face and at most four copies of nodes each (a sheet that ends on
  // another cutter adds a few more): the arrays grow once, not by doubling.
  size_t faces = 0;
  for (const RegionBoundary& r : regions) faces += r.quads.size();
  const size_t max_nodes = mesh.num_nodes() + 4 * faces;
  mesh.positions.reserve(3 * max_nodes);
  constraints.reserve(max_nodes);
  mesh.hex_verts.reserve(mesh.hex_verts.size() + 8 * faces);
  mesh.hex_region.reserve(mesh.hex_region.size() + faces);
  SheetInserter inserter(mesh, constraints, surfaces, options, regions);
  for (RegionBoundary& r : regions) inserter.pillow_region(r);
  return inserter.added();
}

}  // namespace hexcut
