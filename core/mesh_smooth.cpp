#include "core/mesh_smooth.h"

#include <algorithm>
#include <cmath>

#include "core/mesh_topology.h"
#include "core/node_energy.h"
#include "core/union_boundary.h"

namespace hexcut {
namespace {

// What the smoother raises: the lower of the scaled Jacobian and the shape of a hex (the
// scaled Jacobian alone lets hexes flatten into slabs with right angles), cubed where it is
// positive: shape^3 needs no cube root, whose last bit differs between libms, and cubing keeps
// the order. Negative when some frame is inverted, so raising it also untangles.
double cube(double x) { return x * x * x; }

double element_quality(const HexCorners& p) {
  double worst_sj = INFINITY;
  double worst_shape_cubed = INFINITY;  // shape^3 = 27 alpha^2 / (|a|^2+|b|^2+|c|^2)^3
  for (int k = 0; k < 8; ++k) {
    const Vec3 a = p[kHexCornerNeighbors[k][0]] - p[k];
    const Vec3 b = p[kHexCornerNeighbors[k][1]] - p[k];
    const Vec3 c = p[kHexCornerNeighbors[k][2]] - p[k];
    const double la = a.squaredNorm(), lb = b.squaredNorm(), lc = c.squaredNorm();
    const double alpha = a.dot(b.cross(c));
    const double length = std::sqrt(la * lb * lc);
    if (!(length > 0)) return -1;  // degenerate: a zero-length edge
    worst_sj = std::min(worst_sj, alpha / length);
    const double sum = la + lb + lc;
    worst_shape_cubed = std::min(worst_shape_cubed, 27 * alpha * alpha / (sum * sum * sum));
  }
  const auto [x1, x2, x3] = hex_principal_axes(p);
  const double length = std::sqrt(x1.squaredNorm() * x2.squaredNorm() * x3.squaredNorm());
  if (!(length > 0)) return -1;
  worst_sj = std::min(worst_sj, x1.dot(x2.cross(x3)) / length);
  return worst_sj <= 0 ? worst_sj : std::min(worst_sj * worst_sj * worst_sj, worst_shape_cubed);
}

// A smooth stand-in for the worst quality of a few hexes, so that a search does not stall
// where two hexes are equally bad: the sum over the hexes of 1/(1+q)^8 (q >= -1).
double hex_badness(double q) {
  const double t = 1.0 / (1.0 + q), t2 = t * t, t4 = t2 * t2;
  return t4 * t4;
}

// A change of a node's frame energy (about 1 per frame, 40 frames per node) too small to
// pursue.
constexpr double kEnergyChange = 1e-4;

class Smoother {
 public:
  Smoother(HexMesh& mesh, std::vector<NodeConstraint>& constraints,
           const ProjectionSurfaces& projection, const Box& box)
      : mesh_(mesh),
        constraints_(constraints),
        projection_(projection),
        surfaces_(projection.patches()),
        box_(box),
        node_hexes_(build_node_hexes(mesh)),
        quality_(mesh.num_hexes()),
        last_step_(mesh.num_nodes(), 0) {
    for (int32_t h = 0; h < mesh.num_hexes(); ++h) quality_[h] = element_quality(mesh.corners(h));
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

  // Worst quality of the hexes around `node` if it stood at `p` (cached quality at its
  // current position when `p` is its position).
  // Stops early, returning a value below `give_up`, once a hex is worse than it (the caller
  // rejects such a position anyway).
  double local_quality(int32_t node, const Vec3& p, double* scratch,
                       double give_up = -INFINITY) const {
    double worst = INFINITY;
    int slot = 0;
    for (int32_t i = node_hexes_.offsets[node]; i < node_hexes_.offsets[node + 1]; ++i, ++slot) {
      const int32_t h = node_hexes_.hexes[i];
      HexCorners corners = mesh_.corners(h);
      for (int k = 0; k < 8; ++k)
        if (mesh_.hex(h)[k] == node) corners[k] = p;
      const double q = element_quality(corners);
      if (scratch) scratch[slot] = q;
      worst = std::min(worst, q);
      if (worst < give_up) break;
    }
    return worst;
  }

  double current_quality(int32_t node) const {
    double worst = INFINITY;
    for (int32_t i = node_hexes_.offsets[node]; i < node_hexes_.offsets[node + 1]; ++i)
      worst = std::min(worst, quality_[node_hexes_.hexes[i]]);
    return worst;
  }

  void move(int32_t node, const Vec3& p, const double* hex_quality) {
    mesh_.set_node(node, p);
    int slot = 0;
    for (int32_t i = node_hexes_.offsets[node]; i < node_hexes_.offsets[node + 1]; ++i, ++slot)
      quality_[node_hexes_.hexes[i]] = hex_quality[slot];
  }

  // Average of the hex-edge neighbours that share every constraint of the node: surface
  // neighbours for a surface node, curve neighbours for a curve node, all for a free node.
  bool laplacian_target(int32_t node, Vec3& target) const {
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
    if (count == 0 || (count < 2 && constraints_[node].constrained_dimensions() > 0)) return false;
    Vec3 sum = Vec3::Zero();
    for (int i = 0; i < count; ++i) sum += mesh_.node(neighbours[i]);
    target = sum / count;
    return true;
  }

  // One sweep over the nodes marked active; marks for the next sweep the neighbourhoods of the
  // nodes that moved (the rest of the band has converged and is not visited again).
  void laplacian_sweep(const std::vector<int32_t>& nodes, double floor,
                       std::vector<uint8_t>& active, std::vector<uint8_t>& next_active) {
    std::vector<double> scratch(64);
    for (int32_t node : nodes) {
      if (!active[node]) continue;
      Vec3 target;
      if (!laplacian_target(node, target)) continue;
      const Vec3 current = mesh_.node(node);
      if ((target - current).squaredNorm() < 1e-10 * edge_scale_squared(node)) continue;
      const double before = current_quality(node);
      ensure_scratch(scratch, node);
      for (double step : {1.0, 0.5}) {
        Vec3 p;
        if (!project(node, current + step * (target - current), p)) continue;
        const double after = local_quality(node, p, scratch.data());
        if (after >= std::min(before, floor)) {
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
  // Jacobian of its hexes the most.
  bool optimise_node(int32_t node, bool soft, std::vector<double>& scratch) {
    ensure_scratch(scratch, node);
    const int n = node_hexes_.count(node);
    const Vec3 start = mesh_.node(node);
    std::vector<Vec3> directions = free_directions(node, start);
    if (directions.empty()) return false;
    // A node searched before starts at twice its last successful step: it is near its
    // optimum, and the coarse levels would be evaluated in vain.
    const double max_step = 0.25 * mean_edge_length(node), min_step = max_step / 32;
    double step = last_step_[node] > 0 ? std::min(max_step, 2.0 * last_step_[node]) : max_step;
    double last_success = min_step;
    auto badness = [n](const double* q) {
      double sum = 0;
      for (int i = 0; i < n; ++i) sum += hex_badness(q[i]);
      return sum;
    };
    double best_worst = current_quality(node);
    local_quality(node, start, scratch.data());
    double best = badness(scratch.data());
    const double initial = best, initial_worst = best_worst;
    Vec3 position = start;
    std::vector<double> best_scratch(scratch.begin(), scratch.end());
    for (; step >= min_step; step *= 0.5) {
      bool improved = true;
      for (int tries = 0; improved && tries < 4; ++tries) {
        improved = false;
        Vec3 best_p = position;
        for (const Vec3& d : directions)
          for (double sign : {1.0, -1.0}) {
            Vec3 p;
            if (!project(node, position + sign * step * d, p)) continue;
            const double worst = local_quality(node, p, scratch.data(), best_worst);
            if (worst < best_worst) continue;
            const double b = badness(scratch.data());
            // Raise the worst hex first; where it cannot rise, improve the rest without
            // lowering it.
            if (worst > best_worst + 1e-12 ||
                (soft && worst >= best_worst && b < best * (1 - 1e-3))) {
              best = b;
              best_worst = worst;
              best_p = p;
              last_success = step;
              best_scratch = scratch;
              improved = true;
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
  bool optimise_edge(int32_t a, int32_t b, std::vector<int32_t>& hexes) {
    hexes.clear();
    for (int32_t n : {a, b})
      for (int32_t i = node_hexes_.offsets[n]; i < node_hexes_.offsets[n + 1]; ++i)
        if (std::find(hexes.begin(), hexes.end(), node_hexes_.hexes[i]) == hexes.end())
          hexes.push_back(node_hexes_.hexes[i]);
    // Worst quality and badness of `hexes` with a at pa and b at pb; stops early, returning
    // a value below `give_up`, once a hex is worse than it (such a move is rejected anyway).
    auto evaluate = [&](const Vec3& pa, const Vec3& pb, double give_up, double& badness) {
      double worst = INFINITY;
      badness = 0;
      for (size_t i = 0; i < hexes.size(); ++i) {
        HexCorners corners = mesh_.corners(hexes[i]);
        const int32_t* hex = mesh_.hex(hexes[i]);
        for (int k = 0; k < 8; ++k) {
          if (hex[k] == a) corners[k] = pa;
          if (hex[k] == b) corners[k] = pb;
        }
        const double q = element_quality(corners);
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
    for (double step = 0.2 * length; step >= 0.01 * length; step *= 0.5) {
      bool improved = true;
      for (int tries = 0; improved && tries < 4; ++tries) {
        improved = false;
        for (int axis = 0; axis < 3; ++axis)
          for (double sign : {1.0, -1.0})
            for (double b_sign : {1.0, -1.0}) {
              const Vec3 d = sign * step * Vec3::Unit(axis);
              Vec3 qa, qb;
              if (!project(a, pa + d, qa) || !project(b, pb + b_sign * d, qb)) continue;
              double badness;
              const double worst = evaluate(qa, qb, best_worst, badness);
              if (!(worst > best_worst + 1e-12 ||
                    (worst >= best_worst && badness < best_badness * (1 - 1e-3))))
                continue;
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
    for (int32_t h : hexes) quality_[h] = element_quality(mesh_.corners(h));
    return true;
  }

  // One pass of edge searches over the edges of the hexes below `target` whose nodes both
  // may move; returns how many edges moved.
  int64_t optimise_edges(const std::vector<int32_t>& nodes, double target) {
    std::vector<uint8_t> movable(mesh_.num_nodes(), 0);
    for (int32_t n : nodes) movable[n] = 1;
    std::vector<std::pair<int32_t, int32_t>> edges;
    for (int32_t h = 0; h < mesh_.num_hexes(); ++h) {
      if (quality_[h] >= target) continue;
      const int32_t* hex = mesh_.hex(h);
      for (const auto& e : kHexEdges) {
        const int32_t a = hex[e[0]], b = hex[e[1]];
        if (movable[a] && movable[b]) edges.emplace_back(std::min(a, b), std::max(a, b));
      }
    }
    std::sort(edges.begin(), edges.end());
    edges.erase(std::unique(edges.begin(), edges.end()), edges.end());
    std::vector<int32_t> hexes;
    int64_t count = 0;
    for (const auto& [a, b] : edges) count += optimise_edge(a, b, hexes);
    return count;
  }

  // One Newton step on the frame energy of the node within its free directions (Hessian by
  // finite differences of the exact gradient; over-relaxed, since node-by-node sweeps converge
  // slowly), then a backtracking line search. A node whose frames are all valid stays valid;
  // one with an inverted frame lowers the regularised energy, which untangles it.
  // Returns how much the energy fell (infinity while untangling; 0 when it stayed).
  double newton_node(int32_t node, double over_relaxation, std::vector<double>& scratch) {
    const Vec3 x0 = mesh_.node(node);
    const std::vector<Vec3> directions = free_directions(node, x0);
    if (directions.empty()) return 0;
    const double length = mean_edge_length(node);
    const NodeEnergy plain = node_energy(mesh_, node_hexes_, node, x0, 0, true);
    const bool valid = plain.min_det > 0;
    // The regularisation of Escobar et al.: delta^2 = eps (eps - min det) below eps.
    const double epsilon = 1e-3 * length * length * length;
    const double delta =
        plain.min_det < epsilon ? std::sqrt(epsilon * (epsilon - plain.min_det)) : 0;
    const NodeEnergy start =
        delta > 0 ? node_energy(mesh_, node_hexes_, node, x0, delta, true) : plain;
    const int m = static_cast<int>(directions.size());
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
          (node_energy(mesh_, node_hexes_, node, x0 + h * directions[j], delta, true).gradient -
           start.gradient) /
          h;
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
      const NodeEnergy e = node_energy(mesh_, node_hexes_, node, p, valid ? 0 : delta, false);
      if (valid ? !(e.min_det > 0 && e.value < plain.value) : !(e.value < start.value)) continue;
      ensure_scratch(scratch, node);
      // Untangling, the regularised energy can prefer a collapsed hex to an inverted one:
      // the worst hex must not get worse.
      if (local_quality(node, p, scratch.data()) < (valid ? -INFINITY : current_quality(node)))
        continue;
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
      ensure_scratch(scratch, node);
      for (double way = 1; way >= 0.125; way *= 0.5) {
        const Vec3 p = current + way * (target - current);
        if (local_quality(node, p, scratch.data()) < std::min(before, floor)) continue;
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
      ensure_scratch(scratch, node);
      if (!(local_quality(node, p, scratch.data()) > 0)) continue;
      constraints_[node] = c;
      move(node, p, scratch.data());
    }
  }

  // One pass over the poor nodes marked active; marks the neighbourhoods of the nodes that
  // moved for the next pass (a node whose hexes did not change would search in vain again).
  int64_t optimise(const std::vector<int32_t>& nodes, double target, bool soft,
                   std::vector<uint8_t>& active, std::vector<uint8_t>& next_active) {
    std::vector<double> scratch(64);
    int64_t count = 0;
    for (int32_t node : nodes) {
      if (!active[node] || current_quality(node) >= target) continue;
      if (!optimise_node(node, soft, scratch)) continue;
      ++count;
      mark_neighbourhood(node, next_active);
    }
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
    return !(c.num_surfaces == 2 &&
             projection_.cutter_of(c.surfaces[0]) == projection_.cutter_of(c.surfaces[1]) &&
             projection_.at_corner(c.surfaces[0], surfaces_[c.surfaces[0]].closest(p)));
  }

  void ensure_scratch(std::vector<double>& scratch, int32_t node) const {
    const size_t n = static_cast<size_t>(node_hexes_.count(node));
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
  std::vector<Vec3> free_directions(int32_t node, const Vec3& p) const {
    const NodeConstraint& c = constraints_[node];
    std::vector<Vec3> normals;
    for (int axis = 0; axis < 3; ++axis)
      if (c.planes & (3 << (2 * axis))) normals.push_back(Vec3::Unit(axis));
    for (int s = 0; s < c.num_surfaces; ++s)
      normals.push_back(surfaces_[c.surfaces[s]].closest(p).normal);
    std::vector<Vec3> basis;
    for (const Vec3& n : normals) {
      Vec3 u = n;
      for (const Vec3& b : basis) u -= u.dot(b) * b;
      if (u.norm() > 1e-6) basis.push_back(u.normalized());
    }
    std::vector<Vec3> free;
    for (int axis = 0; axis < 3 && basis.size() + free.size() < 3; ++axis) {
      Vec3 u = Vec3::Unit(axis);
      for (const Vec3& b : basis) u -= u.dot(b) * b;
      for (const Vec3& f : free) u -= u.dot(f) * f;
      if (u.norm() > 1e-3) free.push_back(u.normalized());
    }
    return free;
  }

  HexMesh& mesh_;
  std::vector<NodeConstraint>& constraints_;
  const ProjectionSurfaces& projection_;
  const std::vector<SurfaceQuery>& surfaces_;  // the patches
  Box box_;
  NodeHexes node_hexes_;
  std::vector<double> quality_;
  std::vector<float> last_step_;  // per node: the compass step of its last improvement
};

}  // namespace

SmoothStats smooth_mesh(HexMesh& mesh, std::vector<NodeConstraint>& constraints,
                        const ProjectionSurfaces& projection, const UnionBoundary& unions,
                        const Box& box, const SmoothOptions& options, const ProgressFn& progress) {
  Smoother smoother(mesh, constraints, projection, box);
  SmoothStats stats;
  const std::vector<int32_t> nodes = smoother.band(options.band_layers);
  stats.band_nodes = static_cast<int64_t>(nodes.size());
  const int total = options.laplacian_iterations + options.newton_sweeps + options.optimize_passes +
                    options.edge_passes;
  int done = 0;
  std::vector<uint8_t> active(smoother.num_nodes(), 1), next_active(smoother.num_nodes(), 0);
  // The nodes marked during a sweep are the active ones of the next.
  auto start_next_sweep = [&] {
    active.swap(next_active);
    std::fill(next_active.begin(), next_active.end(), 0);
  };
  for (int i = 0; i < options.laplacian_iterations; ++i, ++done) {
    if (progress && !progress("smooth", static_cast<double>(done) / total)) break;
    smoother.laplacian_sweep(nodes, cube(options.laplacian_floor), active, next_active);
    start_next_sweep();
  }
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
    if (smoother.optimise_edges(nodes, cube(options.edge_target_quality)) == 0) break;
  }
  return stats;
}

}  // namespace hexcut
