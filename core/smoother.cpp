// The smoother's shared pieces: the band and its frame cache, node and edge stars, projections
// onto the constraints and free directions (see core/smoother.h).
#include "core/smoother.h"

#include <cstring>

#include "core/parallel.h"

namespace hexcut {
namespace smoothing {

Smoother::Smoother(HexMesh& mesh, std::vector<NodeConstraint>& constraints,
                   const ProjectionSurfaces& projection, const Box& box, int32_t band_layers,
                   int threads)
    : mesh_(mesh),
      constraints_(constraints),
      projection_(projection),
      surfaces_(projection.patches()),
      box_(box),
      nodes_(band(band_layers)),
      movable_(mesh.num_nodes(), 0),
      slot_(mesh.num_hexes(), -1),
      threads_(std::max(threads, 1)),
      visits_(threads_),
      last_step_(mesh.num_nodes(), 0),
      patch_index_(mesh.num_nodes(), -1) {
  for (int32_t node : nodes_) movable_[node] = 1;
  // The hexes of the nodes that move, and of the surface nodes, which reproject() may be asked
  // to put back (a node with a surface among more constraints than dimensions is not in the
  // band): at 1M hexes a table for every node would hold 26 MB, three quarters never read.
  std::vector<uint8_t> listed = movable_;
  for (int32_t n = 0; n < mesh.num_nodes(); ++n)
    if (constraints_[n].on_surface()) listed[n] = 1;
  node_hexes_ = build_node_hexes(mesh, &listed);
  // Only the hexes around the band nodes are ever evaluated.
  for (int32_t node : nodes_)
    for (const int32_t* h = node_hexes_.begin(node); h != node_hexes_.end(node); ++h) {
      if (slot_[*h] >= 0) continue;
      slot_[*h] = static_cast<int32_t>(frames_.size());
      frames_.push_back(hex_frames(mesh.corners(*h)));
    }
  find_laplacian_neighbours();
  if (threads_ > 1) {
    band_levels_ = find_levels(nodes_.size(), [&](size_t b, std::vector<int32_t>& out) {
      out.assign(node_hexes_.begin(nodes_[b]), node_hexes_.end(nodes_[b]));
    });
    thread_marks_.assign(threads_ - 1, std::vector<uint8_t>(mesh_.num_nodes(), 0));
  }
}

Smoother::Levels Smoother::find_levels(
    size_t count, const std::function<void(size_t i, std::vector<int32_t>& out)>& hexes_of) const {
  std::vector<int32_t> level(count), hex_level(mesh_.num_hexes(), -1), hexes;
  int32_t levels = 0;
  for (size_t i = 0; i < count; ++i) {
    hexes.clear();
    hexes_of(i, hexes);
    int32_t l = 0;
    for (int32_t h : hexes) l = std::max(l, hex_level[h] + 1);
    for (int32_t h : hexes) hex_level[h] = l;
    level[i] = l;
    levels = std::max(levels, l + 1);
  }
  Levels out;
  out.offsets.assign(levels + 1, 0);
  for (int32_t l : level) ++out.offsets[l + 1];
  for (int32_t l = 0; l < levels; ++l) out.offsets[l + 1] += out.offsets[l];
  out.items.resize(count);
  std::vector<int64_t> next(out.offsets.begin(), out.offsets.end() - 1);
  for (size_t i = 0; i < count; ++i) out.items[next[level[i]]++] = static_cast<int64_t>(i);
  return out;
}

int64_t Smoother::sweep(const std::vector<uint8_t>& active, std::vector<uint8_t>& next_active,
                        double work_below,
                        const std::function<bool(Visit& visit, size_t b)>& visit) {
  if (threads_ == 1) {
    int64_t count = 0;
    for (size_t b = 0; b < nodes_.size(); ++b)
      if (active[nodes_[b]] && visit(visits_[0], b)) {
        mark_neighbourhood(nodes_[b], next_active);
        ++count;
      }
    return count;
  }
  // The active nodes of each level, in two parts run one after the other (the nodes of a
  // level go in any order): those below `work_below` now, then the others, which seldom do
  // more than look. Each part is shared out evenly, in contiguous ranges, so that the threads
  // seldom write to the same cache lines.
  active_offsets_.assign(1, 0);
  active_nodes_.clear();
  const Levels& levels = band_levels_;
  for (size_t l = 0; l + 1 < levels.offsets.size(); ++l)
    for (const bool poor : {true, false}) {
      for (int64_t i = levels.offsets[l]; i < levels.offsets[l + 1]; ++i) {
        const int32_t node = nodes_[levels.items[i]];
        if (active[node] && (work_below == INFINITY || current_quality(node) < work_below) == poor)
          active_nodes_.push_back(levels.items[i]);
      }
      active_offsets_.push_back(static_cast<int64_t>(active_nodes_.size()));
    }
  std::vector<int64_t> counts(threads_, 0);
  parallel_levels(active_offsets_, threads_, [&](int thread, int64_t item) {
    const size_t b = static_cast<size_t>(active_nodes_[item]);
    if (!visit(visits_[thread], b)) return;
    // Neighbourhoods of nodes of one level can overlap: each thread marks its own.
    mark_neighbourhood(nodes_[b], thread == 0 ? next_active : thread_marks_[thread - 1]);
    ++counts[thread];
  });
  for (std::vector<uint8_t>& marks : thread_marks_) {
    for (size_t n = 0; n < marks.size(); ++n) next_active[n] |= marks[n];
    std::fill(marks.begin(), marks.end(), 0);
  }
  int64_t count = 0;
  for (int64_t c : counts) count += c;
  return count;
}

void Smoother::refresh_frames() {
  for (int32_t h = 0; h < mesh_.num_hexes(); ++h)
    if (slot_[h] >= 0) frames_[slot_[h]] = hex_frames(mesh_.corners(h));
}

double Smoother::worst_quality() const {
  double worst = INFINITY;
  for (const HexFrames& f : frames_) worst = std::min(worst, f.quality);
  return worst;
}

void Smoother::load_star(Visit& visit, int32_t node) {
  visit.star.load(mesh_, node_hexes_, node);
  visit.kept.clear();
  for (int32_t i = node_hexes_.offsets[node]; i < node_hexes_.offsets[node + 1]; ++i) {
    // The frames at the four corners the node does not enter keep their values.
    const HexFrames& f = frames_[slot_[node_hexes_.hexes[i]]];
    visit.kept.push_back(
        f.least_kept(frames_with_corner(visit.star.hexes[i - node_hexes_.offsets[node]].corner)));
  }
  ensure_scratch(visit.scratch, node);
}

double Smoother::local_quality(Visit& visit, const Vec3& p, double* scratch, double give_up,
                               const QualityBound* bound) {
  double worst = INFINITY;
  for (size_t i = 0; i < visit.star.hexes.size(); ++i) {
    const int k = visit.star.hexes[i].corner;
    HexCorners& corners = visit.star.hexes[i].corners;
    corners[k] = p;
    double* out = scratch + kScratch * i;
    // The hex's quality is at most max(v, -1) for each of its frame values v (-1 when a
    // frame is degenerate).
    out[1] = corner_quality(corners, k, bound);
    if (std::max(out[1], -1.0) < give_up) return out[1];
    double hex_worst = out[1];
    for (int e = 0; e < 3; ++e) {
      out[2 + e] = corner_quality(corners, kHexCornerNeighbors[k][e], bound);
      if (std::max(out[2 + e], -1.0) < give_up) return out[2 + e];
      hex_worst = std::min(hex_worst, out[2 + e]);
    }
    hex_worst = std::min(hex_worst, centre_quality(corners, bound));
    out[0] = hex_quality_of(std::min(hex_worst, visit.kept[i]));
    worst = std::min(worst, out[0]);
    if (worst < give_up) break;
  }
  return worst;
}

void Smoother::current_scratch(int32_t node, double* scratch) const {
  for (int32_t i = node_hexes_.offsets[node]; i < node_hexes_.offsets[node + 1]; ++i) {
    const int32_t h = node_hexes_.hexes[i];
    const int k = local_corner(mesh_.hex(h), node);
    const HexFrames& f = frames_[slot_[h]];
    double* out = scratch + kScratch * (i - node_hexes_.offsets[node]);
    out[0] = f.quality;
    out[1] = f.corner[k];
    for (int e = 0; e < 3; ++e) out[2 + e] = f.corner[kHexCornerNeighbors[k][e]];
  }
}

double Smoother::current_quality(int32_t node) const {
  double worst = INFINITY;
  for (int32_t i = node_hexes_.offsets[node]; i < node_hexes_.offsets[node + 1]; ++i)
    worst = std::min(worst, frames_[slot_[node_hexes_.hexes[i]]].quality);
  return worst;
}

void Smoother::move(int32_t node, const Vec3& p, const double* scratch) {
  mesh_.set_node(node, p);
  for (int32_t i = node_hexes_.offsets[node]; i < node_hexes_.offsets[node + 1]; ++i) {
    const int32_t h = node_hexes_.hexes[i];
    const int k = local_corner(mesh_.hex(h), node);
    const double* in = scratch + kScratch * (i - node_hexes_.offsets[node]);
    HexFrames& f = frames_[slot_[h]];
    f.quality = in[0];
    f.corner[k] = in[1];
    for (int e = 0; e < 3; ++e) f.corner[kHexCornerNeighbors[k][e]] = in[2 + e];
  }
}

double Smoother::edge_scale_squared(int32_t node) const {
  const int32_t* hex = mesh_.hex(node_hexes_.hexes[node_hexes_.offsets[node]]);
  const int local = local_corner(hex, node);
  return (mesh_.node(hex[kHexCornerNeighbors[local][0]]) - mesh_.node(node)).squaredNorm();
}

void Smoother::mark_neighbourhood(int32_t node, std::vector<uint8_t>& marks) const {
  for (int32_t i = node_hexes_.offsets[node]; i < node_hexes_.offsets[node + 1]; ++i)
    for (int k = 0; k < 8; ++k) marks[mesh_.hex(node_hexes_.hexes[i])[k]] = 1;
}

bool Smoother::project(int32_t node, const Vec3& x, Vec3& p) const {
  const NodeConstraint& c = constraints_[node];
  p = project_to_constraint(x, c, surfaces_, box_);
  if (!projection_.has_creases()) return true;
  if (c.num_surfaces == 1)
    return !projection_.on_crease(c.surfaces[0], surfaces_[c.surfaces[0]].closest(x));
  return !(c.num_surfaces == 2 && projection_.holds_crease(c) &&
           projection_.at_corner(c.surfaces[0], surfaces_[c.surfaces[0]].closest(p)));
}

bool Smoother::project(int32_t node, const Vec3& x, Vec3& p, ProjectionMemo& memo) const {
  for (int i = 0; i < memo.size; ++i)
    if (std::memcmp(memo.in[i].data(), x.data(), sizeof(double) * 3) == 0) {
      p = memo.out[i];
      return memo.ok[i];
    }
  const bool ok = project(node, x, p);
  memo.in[memo.next] = x;
  memo.out[memo.next] = p;
  memo.ok[memo.next] = ok;
  memo.next ^= 1;
  memo.size = std::min(memo.size + 1, 2);
  return ok;
}

void Smoother::load_edge_star(Visit& visit, int32_t a, int32_t b) {
  std::vector<EdgeHex>& edge_star = visit.edge_star;
  edge_star.clear();
  for (int32_t n : {a, b})
    for (const int32_t* h = node_hexes_.begin(n); h != node_hexes_.end(n); ++h) {
      if (n == b && std::binary_search(node_hexes_.begin(a), node_hexes_.end(a), *h)) continue;
      EdgeHex e;
      e.hex = *h;
      e.corners = mesh_.corners(*h);
      const int32_t* hex = mesh_.hex(*h);
      for (int k = 0; k < 8; ++k) {
        if (hex[k] == a) e.at_a |= static_cast<uint8_t>(1 << k);
        if (hex[k] == b) e.at_b |= static_cast<uint8_t>(1 << k);
        if (hex[k] == a || hex[k] == b) e.changed |= frames_with_corner(k);
      }
      e.kept = frames_[slot_[*h]].least_kept(e.changed);
      edge_star.push_back(e);
    }
}

void Smoother::find_laplacian_neighbours() {
  laplacian_offsets_.push_back(0);
  for (int32_t node : nodes_) {
    // Distinct neighbours: an edge shared by several hexes counts once.
    int32_t neighbours[64];
    int count = 0;
    for (int32_t i = node_hexes_.offsets[node]; i < node_hexes_.offsets[node + 1]; ++i) {
      const int32_t* hex = mesh_.hex(node_hexes_.hexes[i]);
      const int local = local_corner(hex, node);
      for (int e = 0; e < 3 && count < 64; ++e) {
        const int32_t m = hex[kHexCornerNeighbors[local][e]];
        if (!constraints_[m].within(constraints_[node])) continue;
        if (std::find(neighbours, neighbours + count, m) == neighbours + count)
          neighbours[count++] = m;
      }
    }
    // A curve node with one curve neighbour would slide onto it.
    if (count >= 2 || (count == 1 && constraints_[node].constrained_dimensions() == 0))
      laplacian_neighbours_.insert(laplacian_neighbours_.end(), neighbours, neighbours + count);
    laplacian_offsets_.push_back(static_cast<int32_t>(laplacian_neighbours_.size()));
  }
}

std::vector<int32_t> Smoother::band(int32_t layers) const {
  // Layer by layer, a sweep over the hexes (the node-to-hex table is built for the band, after
  // this): a hex with a node of the last layer puts its unreached nodes in the next.
  std::vector<int32_t> depth(mesh_.num_nodes(), -1);
  for (int32_t n = 0; n < mesh_.num_nodes(); ++n)
    if (constraints_[n].on_surface()) depth[n] = 0;
  for (int32_t layer = 1; layer <= layers; ++layer)
    for (int32_t h = 0; h < mesh_.num_hexes(); ++h) {
      const int32_t* hex = mesh_.hex(h);
      if (std::none_of(hex, hex + 8, [&](int32_t n) { return depth[n] == layer - 1; })) continue;
      for (int k = 0; k < 8; ++k)
        if (depth[hex[k]] < 0) depth[hex[k]] = layer;
    }
  std::vector<int32_t> nodes;
  for (int32_t n = 0; n < mesh_.num_nodes(); ++n)
    if (depth[n] >= 0 && !constraints_[n].is_fixed()) nodes.push_back(n);
  return nodes;
}

void Smoother::ensure_scratch(std::vector<double>& scratch, int32_t node) const {
  const size_t n = static_cast<size_t>(kScratch * node_hexes_.count(node));
  if (scratch.size() < n) scratch.resize(n);
}

double Smoother::mean_edge_length(int32_t node) const {
  double sum = 0;
  int count = 0;
  for (int32_t i = node_hexes_.offsets[node]; i < node_hexes_.offsets[node + 1]; ++i) {
    const int32_t* hex = mesh_.hex(node_hexes_.hexes[i]);
    const int local = local_corner(hex, node);
    for (int e = 0; e < 3; ++e) {
      sum += (mesh_.node(hex[kHexCornerNeighbors[local][e]]) - mesh_.node(node)).norm();
      ++count;
    }
  }
  return count ? sum / count : 0;
}

Smoother::Directions Smoother::free_directions(int32_t node, const Vec3& p) const {
  const NodeConstraint& c = constraints_[node];
  Directions basis;  // of the normals of its planes and surfaces
  auto add_normal = [&basis](const Vec3& n) {
    Vec3 u = n;
    for (const Vec3& b : basis) u -= u.dot(b) * b;
    if (u.norm() > 1e-6) basis.add(u.normalized());
  };
  for (int axis = 0; axis < 3; ++axis)
    if (c.planes & (3 << (2 * axis))) add_normal(Vec3::Unit(axis));
  for (int s = 0; s < c.num_surfaces; ++s) add_normal(surfaces_[c.surfaces[s]].closest(p).normal);
  Directions free;
  for (int axis = 0; axis < 3 && basis.size() + free.size() < 3; ++axis) {
    Vec3 u = Vec3::Unit(axis);
    for (const Vec3& b : basis) u -= u.dot(b) * b;
    for (const Vec3& f : free) u -= u.dot(f) * f;
    if (u.norm() > 1e-3) free.add(u.normalized());
  }
  return free;
}

}  // namespace smoothing
}  // namespace hexcut
