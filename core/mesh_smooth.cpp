#include "core/mesh_smooth.h"

#include <algorithm>
#include <cmath>
#include <cstring>

#include "core/mesh_topology.h"
#include "core/node_energy.h"
#include "core/smooth_quality.h"
#include "core/union_boundary.h"

namespace hexcut {
namespace {

double cube(double x) { return x * x * x; }

// A hex's quality and the values of its corner frames (see core/smooth_quality.h).
struct HexFrames {
  double quality;
  double corner[8];
  // The least value of the corner frames outside `changed` (bit k: the frame at corner k).
  double least_kept(int changed) const {
    double kept = INFINITY;
    for (int k = 0; k < 8; ++k)
      if (!(changed & (1 << k))) kept = std::min(kept, corner[k]);
    return kept;
  }
};

HexFrames hex_frames(const HexCorners& p) {
  HexFrames f;
  double worst = centre_quality(p);
  for (int k = 0; k < 8; ++k) {
    f.corner[k] = corner_quality(p, k);
    worst = std::min(worst, f.corner[k]);
  }
  f.quality = hex_quality_of(worst);
  return f;
}

// A smooth stand-in for the worst quality of a few hexes, so that a search does not stall
// where two hexes are equally bad: the sum over the hexes of 1/(1+q)^8 (q >= -1).
double hex_badness(double q) {
  const double t = 1.0 / (1.0 + q), t2 = t * t, t4 = t2 * t2;
  return t4 * t4;
}

// Whether a trial position beats the best so far in the pattern searches: it raises the worst
// hex, or (soft) leaves it no lower and cuts the badness by a thousandth.
bool beats(double worst, double badness, double best_worst, double best_badness, bool soft) {
  return worst > best_worst + 1e-12 ||
         (soft && worst >= best_worst && badness < best_badness * (1 - 1e-3));
}

// A change of a node's frame energy (about 1 per frame, 40 frames per node) too small to
// pursue.
constexpr double kEnergyChange = 1e-4;

class Smoother {
 public:
  Smoother(HexMesh& mesh, std::vector<NodeConstraint>& constraints,
           const ProjectionSurfaces& projection, const Box& box, int32_t band_layers)
      : mesh_(mesh),
        constraints_(constraints),
        projection_(projection),
        surfaces_(projection.patches()),
        box_(box),
        node_hexes_(build_node_hexes(mesh)),
        nodes_(band(band_layers)),
        movable_(mesh.num_nodes(), 0),
        slot_(mesh.num_hexes(), -1),
        last_step_(mesh.num_nodes(), 0),
        patch_index_(mesh.num_nodes(), -1) {
    for (int32_t node : nodes_) movable_[node] = 1;
    // Only the hexes around the band nodes are ever evaluated.
    for (int32_t node : nodes_)
      for (const int32_t* h = node_hexes_.begin(node); h != node_hexes_.end(node); ++h) {
        if (slot_[*h] >= 0) continue;
        slot_[*h] = static_cast<int32_t>(frames_.size());
        frames_.push_back(hex_frames(mesh.corners(*h)));
      }
    find_laplacian_neighbours();
  }

  // The movable nodes.
  const std::vector<int32_t>& nodes() const { return nodes_; }

  // Exact values for the frames that the Laplacian left at its floor.
  void refresh_frames() {
    for (int32_t h = 0; h < mesh_.num_hexes(); ++h)
      if (slot_[h] >= 0) frames_[slot_[h]] = hex_frames(mesh_.corners(h));
  }

  // Copies the node's hexes for local_quality and node_energy, which evaluate them with the
  // node at many trial positions; sizes `scratch` for them.
  void load_star(int32_t node, std::vector<double>& scratch) {
    star_.load(mesh_, node_hexes_, node);
    kept_.clear();
    for (int32_t i = node_hexes_.offsets[node]; i < node_hexes_.offsets[node + 1]; ++i) {
      // The frames at the four corners the node does not enter keep their values.
      const HexFrames& f = frames_[slot_[node_hexes_.hexes[i]]];
      kept_.push_back(
          f.least_kept(frames_with_corner(star_.hexes[i - node_hexes_.offsets[node]].corner)));
    }
    ensure_scratch(scratch, node);
  }

  // Worst quality of the hexes around the node of load_star() if it stood at `p` (puts it
  // there in star_); keeps in `scratch`, per hex of the node, kScratch values for move(): the
  // hex's quality, then the values of the frames at the node's corner and at its three edge
  // neighbours.
  // Stops early, returning a value below `give_up`, once a frame is worse than it (the caller
  // rejects such a position anyway). With a bound, frames certainly above it take its value.
  double local_quality(const Vec3& p, double* scratch, double give_up = -INFINITY,
                       const QualityBound* bound = nullptr) {
    double worst = INFINITY;
    for (size_t i = 0; i < star_.hexes.size(); ++i) {
      const int k = star_.hexes[i].corner;
      HexCorners& corners = star_.hexes[i].corners;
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
      out[0] = hex_quality_of(std::min(hex_worst, kept_[i]));
      worst = std::min(worst, out[0]);
      if (worst < give_up) break;
    }
    return worst;
  }

  // What local_quality would leave in `scratch` for the node where it stands: the kept values.
  void current_scratch(int32_t node, double* scratch) const {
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

  double current_quality(int32_t node) const {
    double worst = INFINITY;
    for (int32_t i = node_hexes_.offsets[node]; i < node_hexes_.offsets[node + 1]; ++i)
      worst = std::min(worst, frames_[slot_[node_hexes_.hexes[i]]].quality);
    return worst;
  }

  // Moves the node to `p`, with the frame values that local_quality left in `scratch` there.
  void move(int32_t node, const Vec3& p, const double* scratch) {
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

  // One sweep over the nodes marked active; marks for the next sweep the neighbourhoods of the
  // nodes that moved (the rest of the band has converged and is not visited again). Each node
  // moves towards the average of its Laplacian neighbours, unless a hex would fall below both
  // the floor and where it was. Qualities are only compared with values at most the floor:
  // frames certainly above it keep the floor as their value (refresh_frames() afterwards).
  void laplacian_sweep(const QualityBound& floor, std::vector<uint8_t>& active,
                       std::vector<uint8_t>& next_active) {
    std::vector<double> scratch(64);
    for (size_t b = 0; b < nodes_.size(); ++b) {
      const int32_t node = nodes_[b];
      const int32_t first = laplacian_offsets_[b], count = laplacian_offsets_[b + 1] - first;
      if (!active[node] || count == 0) continue;
      Vec3 sum = Vec3::Zero();
      for (int32_t i = 0; i < count; ++i) sum += mesh_.node(laplacian_neighbours_[first + i]);
      const Vec3 target = sum / count;
      const Vec3 current = mesh_.node(node);
      if ((target - current).squaredNorm() < 1e-10 * edge_scale_squared(node)) continue;
      const double before = current_quality(node);
      load_star(node, scratch);
      for (double step : {1.0, 0.5}) {
        Vec3 p;
        if (!project(node, current + step * (target - current), p)) continue;
        const double lowest = std::min(before, floor.value);
        if (local_quality(p, scratch.data(), lowest, &floor) >= lowest) {
          move(node, p, scratch.data());
          mark_neighbourhood(node, next_active);
          break;
        }
      }
    }
  }

  // Squared length of the node's first edge: the scale for "has not moved".
  double edge_scale_squared(int32_t node) const {
    const int32_t* hex = mesh_.hex(node_hexes_.hexes[node_hexes_.offsets[node]]);
    const int local = local_corner(hex, node);
    return (mesh_.node(hex[kHexCornerNeighbors[local][0]]) - mesh_.node(node)).squaredNorm();
  }

  int32_t num_nodes() const { return mesh_.num_nodes(); }

  // Compass search on the node's free directions for the move that raises the worst scaled
  // Jacobian of its hexes the most. `scratch` and `best_scratch` take local_quality's values
  // of the trial position and of the best one.
  bool optimise_node(int32_t node, bool soft, std::vector<double>& scratch,
                     std::vector<double>& best_scratch) {
    const int n = node_hexes_.count(node);
    const Vec3 start = mesh_.node(node);
    const Directions directions = free_directions(node, start);
    if (directions.empty()) return false;
    load_star(node, scratch);
    ensure_scratch(best_scratch, node);
    // A node searched before starts at twice its last successful step: it is near its
    // optimum, and the coarse levels would be evaluated in vain.
    const double max_step = 0.25 * mean_edge_length(node), min_step = max_step / 32;
    double step = last_step_[node] > 0 ? std::min(max_step, 2.0 * last_step_[node]) : max_step;
    double last_success = min_step;
    // Of the hex qualities that local_quality left in the scratch.
    auto badness = [n](const double* scratch) {
      double sum = 0;
      for (int i = 0; i < n; ++i) sum += hex_badness(scratch[kScratch * i]);
      return sum;
    };
    double best_worst = current_quality(node);
    current_scratch(node, scratch.data());
    double best = badness(scratch.data());
    const double initial = best, initial_worst = best_worst;
    Vec3 position = start;
    const size_t used = static_cast<size_t>(kScratch * n);
    std::copy_n(scratch.data(), used, best_scratch.data());
    // No trial position gives a worst hex above the cap, the least over the hexes of
    // max(value of a frame the node does not enter, -1), nor (with no hex below -1) a badness
    // below that of those values: once even they would not beat the best, every further trial
    // is evaluated in vain.
    double cap = INFINITY, least_badness = 0;
    for (double kept : kept_) {
      cap = std::min(cap, std::max(kept, -1.0));
      least_badness += kept > -1 ? hex_badness(kept) : 0;
    }
    if (!(best_worst >= -1)) least_badness = 0;
    auto is_capped = [&] { return !beats(cap, least_badness, best_worst, best, soft); };
    bool capped = is_capped();
    for (; step >= min_step && !capped; step *= 0.5) {
      bool improved = true;
      for (int tries = 0; improved && tries < 4; ++tries) {
        improved = false;
        Vec3 best_p = position;
        for (const Vec3& d : directions)
          for (double sign : {1.0, -1.0}) {
            Vec3 p;
            if (capped || !project(node, position + sign * step * d, p)) continue;
            const double worst = local_quality(p, scratch.data(), best_worst);
            if (worst < best_worst) continue;
            const double b = badness(scratch.data());
            // Raise the worst hex first; where it cannot rise, improve the rest without
            // lowering it.
            if (beats(worst, b, best_worst, best, soft)) {
              best = b;
              best_worst = worst;
              best_p = p;
              last_success = step;
              std::copy_n(scratch.data(), used, best_scratch.data());
              improved = true;
              capped = is_capped();
            }
          }
        position = best_p;
      }
    }
    last_step_[node] = static_cast<float>(last_success);
    if (best_worst <= initial_worst && best >= initial) return false;
    move(node, position, best_scratch.data());
    return true;
  }

  // Pattern search on joint moves of the two nodes of an edge: translated together or pulled
  // apart along each axis. The node-by-node search stalls where moving either node alone
  // lowers a hex that moving both would not. Raises the worst hex around the two nodes first,
  // then the badness of the others without lowering the worst; returns whether they moved.
  bool optimise_edge(int32_t a, int32_t b) {
    load_edge_star(a, b);
    // Worst quality and badness of the hexes with a at pa and b at pb; stops early, returning
    // a value below `give_up`, once a hex is worse than it (such a move is rejected anyway).
    auto evaluate = [&](const Vec3& pa, const Vec3& pb, double give_up, double& badness) {
      double worst = INFINITY;
      badness = 0;
      for (const EdgeHex& e : edge_star_) {
        const double q = e.quality(pa, pb);
        worst = std::min(worst, q);
        if (worst < give_up) break;
        badness += hex_badness(q);
      }
      return worst;
    };
    const Vec3 a0 = mesh_.node(a), b0 = mesh_.node(b);
    Vec3 pa = a0, pb = b0;
    double best_badness;
    double best_worst = evaluate(pa, pb, -INFINITY, best_badness);
    const double length = (b0 - a0).norm();
    bool moved = false;
    ProjectionMemo memo_a, memo_b;
    for (double step = 0.2 * length; step >= 0.01 * length; step *= 0.5) {
      bool improved = true;
      for (int tries = 0; improved && tries < 4; ++tries) {
        improved = false;
        for (int axis = 0; axis < 3; ++axis)
          for (double sign : {1.0, -1.0})
            for (double b_sign : {1.0, -1.0}) {
              const Vec3 d = sign * step * Vec3::Unit(axis);
              Vec3 qa, qb;
              if (!project(a, pa + d, qa, memo_a) || !project(b, pb + b_sign * d, qb, memo_b))
                continue;
              double badness;
              const double worst = evaluate(qa, qb, best_worst, badness);
              if (!beats(worst, badness, best_worst, best_badness, true)) continue;
              best_worst = worst;
              best_badness = badness;
              pa = qa;
              pb = qb;
              improved = moved = true;
            }
      }
    }
    if (!moved) return false;
    mesh_.set_node(a, pa);
    mesh_.set_node(b, pb);
    for (const EdgeHex& e : edge_star_) frames_[slot_[e.hex]] = hex_frames(mesh_.corners(e.hex));
    return true;
  }

  // One pass of edge searches over the edges of the hexes below `target` whose nodes both
  // may move; returns how many edges moved.
  int64_t optimise_edges(double target) {
    std::vector<std::pair<int32_t, int32_t>> edges;
    // A hex away from the band has no edge of two movable nodes.
    for (int32_t h = 0; h < mesh_.num_hexes(); ++h) {
      if (slot_[h] < 0 || frames_[slot_[h]].quality >= target) continue;
      const int32_t* hex = mesh_.hex(h);
      for (const auto& e : kHexEdges) {
        const int32_t a = hex[e[0]], b = hex[e[1]];
        if (movable_[a] && movable_[b]) edges.emplace_back(std::min(a, b), std::max(a, b));
      }
    }
    std::sort(edges.begin(), edges.end());
    edges.erase(std::unique(edges.begin(), edges.end()), edges.end());
    int64_t count = 0;
    for (const auto& [a, b] : edges) count += optimise_edge(a, b);
    return count;
  }

  // One Newton step on the frame energy of the node within its free directions (Hessian by
  // finite differences of the exact gradient; over-relaxed, since node-by-node sweeps converge
  // slowly), then a backtracking line search. A node whose frames are all valid stays valid;
  // one with an inverted frame lowers the regularised energy, which untangles it.
  // Returns how much the energy fell (infinity while untangling; 0 when it stayed).
  double newton_node(int32_t node, double over_relaxation, std::vector<double>& scratch) {
    const Vec3 x0 = mesh_.node(node);
    const Directions directions = free_directions(node, x0);
    if (directions.empty()) return 0;
    const double length = mean_edge_length(node);
    load_star(node, scratch);
    const NodeEnergy plain = node_energy(star_, x0, 0, true);
    const bool valid = plain.min_det > 0;
    // The regularisation of Escobar et al.: delta^2 = eps (eps - min det) below eps.
    const double epsilon = 1e-3 * length * length * length;
    const double delta =
        plain.min_det < epsilon ? std::sqrt(epsilon * (epsilon - plain.min_det)) : 0;
    const NodeEnergy start = delta > 0 ? node_energy(star_, x0, delta, true) : plain;
    const int m = directions.size();
    double gradient[3], hessian[3][3], step[3];
    double gradient_norm = 0;
    for (int i = 0; i < m; ++i) {
      gradient[i] = directions[i].dot(start.gradient);
      gradient_norm += gradient[i] * gradient[i];
    }
    gradient_norm = std::sqrt(gradient_norm);
    // Even a step of half an edge could not lower the energy by what counts as a change.
    if (valid && gradient_norm * 0.5 * length < kEnergyChange) return 0;
    const double h = 1e-4 * length;
    Vec3 hessian_columns[3];
    for (int j = 0; j < m; ++j)
      hessian_columns[j] =
          (node_energy(star_, x0 + h * directions[j], delta, true).gradient - start.gradient) / h;
    for (int i = 0; i < m; ++i)
      for (int j = 0; j < m; ++j)
        hessian[i][j] =
            0.5 * (directions[i].dot(hessian_columns[j]) + directions[j].dot(hessian_columns[i]));
    if (!solve_newton_step(hessian, gradient, m, step)) {
      // Not convex here: a steepest-descent step of a tenth of an edge.
      if (!(gradient_norm > 0)) return 0;
      for (int i = 0; i < m; ++i) step[i] = -0.1 * length * gradient[i] / gradient_norm;
    }
    Vec3 s = Vec3::Zero();
    for (int i = 0; i < m; ++i) s += over_relaxation * step[i] * directions[i];
    if (s.norm() > 0.5 * length) s *= 0.5 * length / s.norm();
    for (int tries = 0; tries < 6; ++tries, s *= 0.5) {
      Vec3 p;
      if (!project(node, x0 + s, p)) continue;
      const NodeEnergy e = node_energy(star_, p, valid ? 0 : delta, false);
      if (valid ? !(e.min_det > 0 && e.value < plain.value) : !(e.value < start.value)) continue;
      // Untangling, the regularised energy can prefer a collapsed hex to an inverted one:
      // the worst hex must not get worse.
      const double lowest = valid ? -INFINITY : current_quality(node);
      if (local_quality(p, scratch.data(), lowest) < lowest) continue;
      move(node, p, scratch.data());
      return valid ? plain.value - e.value : INFINITY;
    }
    return 0;
  }

  // One Newton sweep over the active nodes that have a hex below `skip_quality`; a node whose
  // energy fell marks its neighbourhood for the next sweep.
  void newton_sweep(const std::vector<int32_t>& nodes, double skip_quality, double over_relaxation,
                    std::vector<uint8_t>& active, std::vector<uint8_t>& next_active) {
    std::vector<double> scratch(64);
    for (int32_t node : nodes) {
      if (!active[node] || current_quality(node) >= skip_quality) continue;
      if (newton_node(node, over_relaxation, scratch) > kEnergyChange)
        mark_neighbourhood(node, next_active);
    }
  }

  // Moves each band node that the fitting left short of its constraint (its snap halved so
  // that no cell collapsed) as far onto it as its hexes allow: the whole way, or half, a
  // quarter or an eighth of it, as long as no hex drops below `floor` or below where it was.
  void reproject(const std::vector<int32_t>& nodes, double floor) {
    std::vector<double> scratch(64);
    for (int32_t node : nodes) {
      if (!constraints_[node].on_surface()) continue;
      const Vec3 current = mesh_.node(node);
      Vec3 target;
      if (!project(node, current, target)) continue;
      if ((target - current).squaredNorm() < 1e-20 * edge_scale_squared(node)) continue;
      const double before = current_quality(node);
      load_star(node, scratch);
      for (double way = 1; way >= 0.125; way *= 0.5) {
        const Vec3 p = current + way * (target - current);
        const double lowest = std::min(before, floor);
        if (local_quality(p, scratch.data(), lowest) < lowest) continue;
        move(node, p, scratch.data());
        break;
      }
    }
  }

  // Nodes that slid across the curve where two cutters of a union meet (onto the part of
  // their surface inside the other cutter) go onto the union's boundary, where their hexes
  // stay valid; the sweeps that follow even out the hexes around them.
  void move_onto_union_boundary(const std::vector<int32_t>& nodes, const UnionBoundary& unions) {
    std::vector<double> scratch(64);
    for (int32_t node : nodes) {
      NodeConstraint c = constraints_[node];
      Vec3 p = mesh_.node(node);
      if (!unions.move_onto_boundary(c, p, box_)) continue;
      load_star(node, scratch);
      if (!(local_quality(p, scratch.data()) > 0)) continue;
      constraints_[node] = c;
      move(node, p, scratch.data());
    }
  }

  // One pass over the poor nodes marked active; marks the neighbourhoods of the nodes that
  // moved for the next pass (a node whose hexes did not change would search in vain again).
  int64_t optimise(const std::vector<int32_t>& nodes, double target, bool soft,
                   std::vector<uint8_t>& active, std::vector<uint8_t>& next_active) {
    std::vector<double> scratch(64), best_scratch(64);
    int64_t count = 0;
    for (int32_t node : nodes) {
      if (!active[node] || current_quality(node) >= target) continue;
      if (!optimise_node(node, soft, scratch, best_scratch)) continue;
      ++count;
      mark_neighbourhood(node, next_active);
    }
    return count;
  }

  // Joint ascent of the movable nodes within two hex layers of a poor hex. The node and edge
  // searches stall on plateaus, where each node is held by several equally poor hexes that
  // only a joint move of all of them raises. The nodes step together along the gradient of a
  // soft minimum of the frame values around them (a weighted sum that the frames near the
  // worst dominate), each projected onto its constraint, while a step raises the worst hex
  // around the moved nodes, or leaves it and cuts their badness; returns whether they moved.
  bool optimise_patch(int32_t hex) {
    gather_patch_nodes(hex);
    double worst = INFINITY;
    for (int32_t n : patch_nodes_) worst = std::min(worst, current_quality(n));
    if (!(worst > 0)) return false;
    const SoftMin soft{worst};
    const double cutoff = kSoftMinReach * worst;
    const double length = hex_edge_length(hex);
    bool moved = false;
    for (int iteration = 0; iteration < kPatchIterations; ++iteration) {
      if (!patch_directions(soft, cutoff)) break;
      if (!patch_line_search(0.1 * length, 0.002 * length)) break;
      moved = true;
    }
    return moved;
  }

  // One pass of patch ascents around the hexes below `target`, worst first; returns how many
  // patches moved.
  int64_t optimise_patches(double target) {
    std::vector<std::pair<double, int32_t>> poor;
    for (int32_t h = 0; h < mesh_.num_hexes(); ++h)
      if (slot_[h] >= 0 && frames_[slot_[h]].quality < target)
        poor.emplace_back(frames_[slot_[h]].quality, h);
    std::sort(poor.begin(), poor.end());
    int64_t count = 0;
    for (const auto& [quality, h] : poor)
      if (frames_[slot_[h]].quality < target) count += optimise_patch(h);
    return count;
  }

  void mark_neighbourhood(int32_t node, std::vector<uint8_t>& marks) const {
    for (int32_t i = node_hexes_.offsets[node]; i < node_hexes_.offsets[node + 1]; ++i)
      for (int k = 0; k < 8; ++k) marks[mesh_.hex(node_hexes_.hexes[i])[k]] = 1;
  }

 private:
  // p: the point of the node's constraint nearest x. False for a node on one patch that would
  // stop on the patch's crease, which it does not hold, and for a node on a crease that would
  // stop at the crease's end, a corner: flat against the curve nodes there, or on the corner
  // node, its hexes could be neither kept valid nor untangled.
  bool project(int32_t node, const Vec3& x, Vec3& p) const {
    const NodeConstraint& c = constraints_[node];
    p = project_to_constraint(x, c, surfaces_, box_);
    if (!projection_.has_creases()) return true;
    if (c.num_surfaces == 1)
      return !projection_.on_crease(c.surfaces[0], surfaces_[c.surfaces[0]].closest(x));
    return !(c.num_surfaces == 2 && projection_.holds_crease(c) &&
             projection_.at_corner(c.surfaces[0], surfaces_[c.surfaces[0]].closest(p)));
  }

  // The last two projections of a node. The edge search projects each trial point of a node
  // twice (once per move of the other node); project() depends on nothing but the node and
  // the point, so a point met again, bit for bit, takes the stored result.
  struct ProjectionMemo {
    Vec3 in[2], out[2];
    bool ok[2];
    int size = 0, next = 0;
  };

  bool project(int32_t node, const Vec3& x, Vec3& p, ProjectionMemo& memo) const {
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

  static constexpr int kScratch = 5;  // scratch values per hex, see local_quality

  // A few directions, without allocating (free_directions is called for every node visit).
  struct Directions {
    Vec3 v[6];  // 3 plane and 3 surface normals at most
    int count = 0;
    void add(const Vec3& d) { v[count++] = d; }
    const Vec3* begin() const { return v; }
    const Vec3* end() const { return v + count; }
    int size() const { return count; }
    bool empty() const { return count == 0; }
    const Vec3& operator[](int i) const { return v[i]; }
  };

  // A hex around the edge being moved by optimise_edge: only the frames that contain one of
  // the edge's nodes are evaluated at a trial position (the minimum of frame values is exact,
  // so the hex's quality is the one hex_frames would give, bit for bit).
  struct EdgeHex {
    int32_t hex;
    HexCorners corners;
    uint8_t at_a = 0, at_b = 0;  // bit k: corner k is node a (b)
    int changed = 0;             // bit k: the frame at corner k contains a or b
    double kept = INFINITY;      // least value of the other corner frames
    double quality(const Vec3& pa, const Vec3& pb) const {
      HexCorners p = corners;
      for (int k = 0; k < 8; ++k) {
        if (at_a & (1 << k)) p[k] = pa;
        if (at_b & (1 << k)) p[k] = pb;
      }
      double worst = std::min(kept, centre_quality(p));
      for (int k = 0; k < 8; ++k)
        if (changed & (1 << k)) worst = std::min(worst, corner_quality(p, k));
      return hex_quality_of(worst);
    }
  };

  // The hexes of a, then those of b that a lacks, each ascending.
  void load_edge_star(int32_t a, int32_t b) {
    edge_star_.clear();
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
        edge_star_.push_back(e);
      }
  }

  // The weights of a soft minimum of frame values v >= reference > 0 (the worst at the start of
  // a patch ascent): (reference / v)^32, by squaring, with IEEE operations only like all that
  // decides here. e^-1.6 at 5 % above the reference, under 3e-7 beyond 1.6 times it.
  struct SoftMin {
    double reference;
    double weight(double v) const {
      double w = reference / v;
      for (int i = 0; i < 5; ++i) w *= w;
      return w;
    }
  };
  static constexpr double kSoftMinReach = 1.6;  // frames beyond this times the worst: no weight
  static constexpr int kPatchIterations = 30;

  // A node of a patch ascent: where it starts a step and its direction (the largest of a
  // patch's has unit length).
  struct PatchMove {
    int32_t node;
    Vec3 from, direction;
  };

  // The movable corners of the hex and the movable nodes of their hexes, in patch_nodes_ (and
  // their indices there in patch_index_, -1 for the other nodes).
  void gather_patch_nodes(int32_t hex) {
    for (int32_t n : patch_nodes_) patch_index_[n] = -1;
    patch_nodes_.clear();
    auto add = [this](int32_t n) {
      if (!movable_[n] || patch_index_[n] >= 0) return;
      patch_index_[n] = static_cast<int32_t>(patch_nodes_.size());
      patch_nodes_.push_back(n);
    };
    for (int k = 0; k < 8; ++k) add(mesh_.hex(hex)[k]);
    const size_t corners = patch_nodes_.size();
    for (size_t i = 0; i < corners; ++i)
      for (const int32_t* h = node_hexes_.begin(patch_nodes_[i]);
           h != node_hexes_.end(patch_nodes_[i]); ++h)
        for (int k = 0; k < 8; ++k) add(mesh_.hex(*h)[k]);
  }

  // Adds to patch_gradients_, at the hex's patch nodes, the soft minimum's weighted gradients
  // of the hex's frame values.
  void add_soft_gradient(int32_t hex, const SoftMin& soft) {
    // d x_axis / d p_j of the principal axes (core/hex_mesh.h hex_principal_axes).
    static constexpr double kAxisSign[3][8] = {
        {-1, 1, 1, -1, -1, 1, 1, -1}, {-1, -1, 1, 1, -1, -1, 1, 1}, {-1, -1, -1, -1, 1, 1, 1, 1}};
    const HexCorners p = mesh_.corners(hex);
    Vec3 at[8], d[3];
    for (Vec3& g : at) g.setZero();
    for (int k = 0; k < 8; ++k) {
      const int* n = kHexCornerNeighbors[k];
      const double w = soft.weight(
          frame_quality_gradient(p[n[0]] - p[k], p[n[1]] - p[k], p[n[2]] - p[k], true, d));
      for (int e = 0; e < 3; ++e) {
        at[n[e]] += w * d[e];
        at[k] -= w * d[e];
      }
    }
    const auto [x1, x2, x3] = hex_principal_axes(p);
    const double w = soft.weight(frame_quality_gradient(x1, x2, x3, false, d));
    for (int j = 0; j < 8; ++j)
      for (int axis = 0; axis < 3; ++axis) at[j] += (w * kAxisSign[axis][j]) * d[axis];
    const int32_t* v = mesh_.hex(hex);
    for (int j = 0; j < 8; ++j)
      if (patch_index_[v[j]] >= 0) patch_gradients_[patch_index_[v[j]]] += at[j];
  }

  // The ascent directions of the patch nodes, the soft minimum's gradient over the hexes below
  // `cutoff` (the others' weights are negligible) within each node's free directions, in
  // patch_moves_; false where none is left.
  bool patch_directions(const SoftMin& soft, double cutoff) {
    patch_hexes_.clear();
    for (int32_t n : patch_nodes_)
      for (const int32_t* h = node_hexes_.begin(n); h != node_hexes_.end(n); ++h)
        if (frames_[slot_[*h]].quality < cutoff) patch_hexes_.push_back(*h);
    std::sort(patch_hexes_.begin(), patch_hexes_.end());
    patch_hexes_.erase(std::unique(patch_hexes_.begin(), patch_hexes_.end()), patch_hexes_.end());
    patch_gradients_.assign(patch_nodes_.size(), Vec3::Zero());
    for (int32_t h : patch_hexes_) add_soft_gradient(h, soft);
    patch_moves_.clear();
    double longest = 0;
    for (size_t i = 0; i < patch_nodes_.size(); ++i) {
      const int32_t n = patch_nodes_[i];
      const Vec3 x = mesh_.node(n);
      Vec3 direction = Vec3::Zero();
      for (const Vec3& d : free_directions(n, x)) direction += patch_gradients_[i].dot(d) * d;
      if (!(direction.squaredNorm() > 0)) continue;
      patch_moves_.push_back({n, x, direction});
      longest = std::max(longest, direction.norm());
    }
    // Nodes that would move less than 5 % of the farthest one stay, which spares their hexes'
    // evaluations.
    for (PatchMove& m : patch_moves_) m.direction /= longest;
    patch_moves_.erase(std::remove_if(patch_moves_.begin(), patch_moves_.end(),
                                      [](const PatchMove& m) { return m.direction.norm() < 0.05; }),
                       patch_moves_.end());
    return !patch_moves_.empty();
  }

  // Steps of the patch moves from `longest` down to `shortest` (the largest move of a node);
  // takes the first that beats where they stand.
  bool patch_line_search(double longest, double shortest) {
    patch_hexes_.clear();
    for (const PatchMove& m : patch_moves_)
      patch_hexes_.insert(patch_hexes_.end(), node_hexes_.begin(m.node), node_hexes_.end(m.node));
    std::sort(patch_hexes_.begin(), patch_hexes_.end());
    patch_hexes_.erase(std::unique(patch_hexes_.begin(), patch_hexes_.end()), patch_hexes_.end());
    double worst = INFINITY, badness = 0;
    for (int32_t h : patch_hexes_) {
      worst = std::min(worst, frames_[slot_[h]].quality);
      badness += hex_badness(frames_[slot_[h]].quality);
    }
    patch_frames_.resize(patch_hexes_.size());
    for (double step = longest; step >= shortest; step *= 0.5) {
      bool projected = true;
      for (const PatchMove& m : patch_moves_) {
        Vec3 p;
        projected = projected && project(m.node, m.from + step * m.direction, p);
        if (projected) mesh_.set_node(m.node, p);
      }
      if (projected && patch_trial_beats(worst, badness)) {
        for (size_t i = 0; i < patch_hexes_.size(); ++i)
          frames_[slot_[patch_hexes_[i]]] = patch_frames_[i];
        return true;
      }
      for (const PatchMove& m : patch_moves_) mesh_.set_node(m.node, m.from);
    }
    return false;
  }

  // Whether the hexes of the patch moves, where the mesh has them now, beat `worst` and
  // `badness`; their frames in patch_frames_.
  bool patch_trial_beats(double worst, double badness) {
    double trial_worst = INFINITY, trial_badness = 0;
    for (size_t i = 0; i < patch_hexes_.size(); ++i) {
      patch_frames_[i] = hex_frames(mesh_.corners(patch_hexes_[i]));
      trial_worst = std::min(trial_worst, patch_frames_[i].quality);
      if (trial_worst < worst) return false;
      trial_badness += hex_badness(patch_frames_[i].quality);
    }
    return beats(trial_worst, trial_badness, worst, badness, true);
  }

  double hex_edge_length(int32_t hex) const {
    const int32_t* v = mesh_.hex(hex);
    double sum = 0;
    for (const auto& e : kHexEdges) sum += (mesh_.node(v[e[1]]) - mesh_.node(v[e[0]])).norm();
    return sum / 12;
  }

  // Per band node, its hex-edge neighbours that share every constraint of the node: surface
  // neighbours for a surface node, curve neighbours for a curve node, all for a free node;
  // none where the Laplacian must not move it.
  void find_laplacian_neighbours() {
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

  // Movable nodes within `layers` hex layers of the surface nodes.
  std::vector<int32_t> band(int32_t layers) const {
    std::vector<int32_t> depth(mesh_.num_nodes(), -1), frontier;
    for (int32_t n = 0; n < mesh_.num_nodes(); ++n)
      if (constraints_[n].on_surface()) {
        depth[n] = 0;
        frontier.push_back(n);
      }
    for (int32_t layer = 1; layer <= layers; ++layer) {
      std::vector<int32_t> next;
      for (int32_t n : frontier)
        for (int32_t i = node_hexes_.offsets[n]; i < node_hexes_.offsets[n + 1]; ++i)
          for (int k = 0; k < 8; ++k) {
            const int32_t m = mesh_.hex(node_hexes_.hexes[i])[k];
            if (depth[m] >= 0) continue;
            depth[m] = layer;
            next.push_back(m);
          }
      frontier.swap(next);
    }
    std::vector<int32_t> nodes;
    for (int32_t n = 0; n < mesh_.num_nodes(); ++n)
      if (depth[n] >= 0 && !constraints_[n].is_fixed()) nodes.push_back(n);
    return nodes;
  }

  void ensure_scratch(std::vector<double>& scratch, int32_t node) const {
    const size_t n = static_cast<size_t>(kScratch * node_hexes_.count(node));
    if (scratch.size() < n) scratch.resize(n);
  }

  double mean_edge_length(int32_t node) const {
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

  // Orthonormal directions in which the node may move (tangent to its surfaces and planes).
  Directions free_directions(int32_t node, const Vec3& p) const {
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

  HexMesh& mesh_;
  std::vector<NodeConstraint>& constraints_;
  const ProjectionSurfaces& projection_;
  const std::vector<SurfaceQuery>& surfaces_;  // the patches
  Box box_;
  NodeHexes node_hexes_;
  std::vector<int32_t> nodes_;
  std::vector<uint8_t> movable_;  // per node: whether it is a band node
  std::vector<int32_t> laplacian_offsets_, laplacian_neighbours_;  // per band node, see above
  std::vector<int32_t> slot_;  // per hex: its HexFrames, or -1 away from the band
  std::vector<HexFrames> frames_;
  NodeStar star_;                   // the hexes of the node being moved, see load_star
  std::vector<double> kept_;        // per hex of star_: its least value of the frames kept
  std::vector<EdgeHex> edge_star_;  // the hexes of the edge being moved, see load_edge_star
  std::vector<float> last_step_;    // per node: the compass step of its last improvement
  // The patch ascent's nodes, moves, the hexes of the moved nodes and their trial frames.
  std::vector<int32_t> patch_nodes_;
  std::vector<int32_t> patch_index_;   // per node: its index in patch_nodes_, or -1
  std::vector<Vec3> patch_gradients_;  // per patch node
  std::vector<PatchMove> patch_moves_;
  std::vector<int32_t> patch_hexes_;  // the hexes of the gradient, then of the moved nodes
  std::vector<HexFrames> patch_frames_;
};

}  // namespace

SmoothStats smooth_mesh(HexMesh& mesh, std::vector<NodeConstraint>& constraints,
                        const ProjectionSurfaces& projection, const UnionBoundary& unions,
                        const Box& box, const SmoothOptions& options, const ProgressFn& progress) {
  Smoother smoother(mesh, constraints, projection, box, options.band_layers);
  SmoothStats stats;
  const std::vector<int32_t>& nodes = smoother.nodes();
  stats.band_nodes = static_cast<int64_t>(nodes.size());
  const int total = options.laplacian_iterations + options.newton_sweeps + options.optimize_passes +
                    options.edge_passes + options.patch_passes;
  int done = 0;
  std::vector<uint8_t> active(smoother.num_nodes(), 1), next_active(smoother.num_nodes(), 0);
  // The nodes marked during a sweep are the active ones of the next.
  auto start_next_sweep = [&] {
    active.swap(next_active);
    std::fill(next_active.begin(), next_active.end(), 0);
  };
  const QualityBound laplacian_floor(options.laplacian_floor);
  for (int i = 0; i < options.laplacian_iterations; ++i, ++done) {
    if (progress && !progress("smooth", static_cast<double>(done) / total)) break;
    smoother.laplacian_sweep(laplacian_floor, active, next_active);
    start_next_sweep();
  }
  smoother.refresh_frames();
  // Newton sweeps on the frame energy untangle what the Laplacian left inverted and even out
  // the poor hexes everywhere at once, also around the nodes put back on the union's boundary
  // (before and after them).
  smoother.move_onto_union_boundary(nodes, unions);
  std::fill(active.begin(), active.end(), 1);
  for (int i = 0; i < options.newton_sweeps; ++i, ++done) {
    if (progress && !progress("smooth", static_cast<double>(done) / total)) break;
    smoother.newton_sweep(nodes, cube(options.newton_skip_quality), options.over_relaxation, active,
                          next_active);
    start_next_sweep();
  }
  // Untangled, the mesh can take the nodes that the fitting left off their surfaces.
  smoother.reproject(nodes, cube(options.reprojection_floor));
  smoother.move_onto_union_boundary(nodes, unions);
  // The energy is a sum: the worst hexes are left to the compass search. Its first passes only
  // raise the worst hex of each neighbourhood; the last ones also improve the other poor
  // hexes, never lowering the worst.
  for (int pass = 0; pass < options.optimize_passes; ++pass, ++done) {
    if (progress && !progress("smooth", static_cast<double>(done) / total)) break;
    const bool soft = pass >= options.optimize_passes / 2;
    if (pass == 0 || pass == options.optimize_passes / 2)
      std::fill(active.begin(), active.end(), 1);
    const int64_t moved =
        smoother.optimise(nodes, cube(options.target_quality), soft, active, next_active);
    start_next_sweep();
    stats.optimised_nodes += moved;
    if (moved == 0 && soft) break;
  }
  // Where the worst hexes are still poor, the nodes of their edges move in pairs.
  for (int pass = 0; pass < options.edge_passes; ++pass, ++done) {
    if (progress && !progress("smooth", static_cast<double>(done) / total)) break;
    if (smoother.optimise_edges(cube(options.edge_target_quality)) == 0) break;
  }
  // Where poor hexes remain, the nodes around each move jointly.
  for (int pass = 0; pass < options.patch_passes; ++pass, ++done) {
    if (progress && !progress("smooth", static_cast<double>(done) / total)) break;
    if (smoother.optimise_patches(cube(options.patch_target_quality)) == 0) break;
  }
  return stats;
}

}  // namespace hexcut
