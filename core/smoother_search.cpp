// The smoother's sweeps and searches: guarded Laplacian, Newton on the frame energy, compass
// search per node, pattern search per edge, reprojection (see core/smoother.h).
#include "core/parallel.h"
#include "core/smoother.h"

namespace hexcut {
namespace smoothing {
namespace {

// A change of a node's frame energy (about 1 per frame, 40 frames per node) too small to
// pursue.
constexpr double kEnergyChange = 1e-4;

}  // namespace

bool Smoother::laplacian_node(Visit& visit, size_t b, const QualityBound& floor) {
  const int32_t node = nodes_[b];
  const int32_t first = laplacian_offsets_[b], count = laplacian_offsets_[b + 1] - first;
  if (count == 0) return false;
  Vec3 sum = Vec3::Zero();
  for (int32_t i = 0; i < count; ++i) sum += mesh_.node(laplacian_neighbours_[first + i]);
  const Vec3 target = sum / count;
  const Vec3 current = mesh_.node(node);
  if ((target - current).squaredNorm() < 1e-10 * edge_scale_squared(node)) return false;
  const double before = current_quality(node);
  load_star(visit, node);
  for (double step : {1.0, 0.5}) {
    Vec3 p;
    if (!project(node, current + step * (target - current), p)) continue;
    const double lowest = std::min(before, floor.value);
    if (local_quality(visit, p, visit.scratch.data(), lowest, &floor) >= lowest) {
      move(node, p, visit.scratch.data());
      return true;
    }
  }
  return false;
}

void Smoother::laplacian_sweep(const QualityBound& floor, std::vector<uint8_t>& active,
                               std::vector<uint8_t>& next_active) {
  sweep(active, next_active, INFINITY,
        [&](Visit& visit, size_t b) { return laplacian_node(visit, b, floor); });
}

bool Smoother::optimise_node(Visit& visit, int32_t node, bool soft) {
  const int n = node_hexes_.count(node);
  const Vec3 start = mesh_.node(node);
  const Directions directions = free_directions(node, start);
  if (directions.empty()) return false;
  load_star(visit, node);
  std::vector<double>& scratch = visit.scratch;
  std::vector<double>& best_scratch = visit.best_scratch;
  ensure_scratch(best_scratch, node);
  // A node searched before starts at twice its last successful step: it is near its
  // optimum, and the coarse levels would be evaluated in vain.
  const double max_step = 0.25 * mean_edge_length(node), min_step = max_step / 32;
  if (!is_step_scale(max_step)) return false;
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
  for (double kept : visit.kept) {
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
          const double worst = local_quality(visit, p, scratch.data(), best_worst);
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

bool Smoother::optimise_edge(int32_t a, int32_t b) { return optimise_edge(visits_[0], a, b); }

bool Smoother::optimise_edge(Visit& visit, int32_t a, int32_t b) {
  load_edge_star(visit, a, b);
  const std::vector<EdgeHex>& edge_star = visit.edge_star;
  // Worst quality and badness of the hexes with a at pa and b at pb; stops early, returning
  // a value below `give_up`, once a hex is worse than it (such a move is rejected anyway).
  auto evaluate = [&](const Vec3& pa, const Vec3& pb, double give_up, double& badness) {
    double worst = INFINITY;
    badness = 0;
    for (const EdgeHex& e : edge_star) {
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
  if (!is_step_scale(length)) return false;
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
  for (const EdgeHex& e : edge_star) frames_[slot_[e.hex]] = hex_frames(mesh_.corners(e.hex));
  return true;
}

int64_t Smoother::optimise_edges(double target) {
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
  if (threads_ == 1) {
    int64_t count = 0;
    for (const auto& [a, b] : edges) count += optimise_edge(visits_[0], a, b);
    return count;
  }
  // As the sweeps do (see sweep()): a search reads and writes only the two nodes, their hexes
  // and those hexes' corners.
  const Levels levels = find_levels(edges.size(), [&](size_t i, std::vector<int32_t>& out) {
    for (int32_t n : {edges[i].first, edges[i].second})
      out.insert(out.end(), node_hexes_.begin(n), node_hexes_.end(n));
  });
  std::vector<int64_t> counts(threads_, 0);
  parallel_levels(levels.offsets, threads_, [&](int thread, int64_t item) {
    const auto& [a, b] = edges[levels.items[item]];
    counts[thread] += optimise_edge(visits_[thread], a, b);
  });
  int64_t count = 0;
  for (int64_t c : counts) count += c;
  return count;
}

double Smoother::newton_node(Visit& visit, int32_t node, double over_relaxation, bool lengthen) {
  const Vec3 x0 = mesh_.node(node);
  const Directions directions = free_directions(node, x0);
  if (directions.empty()) return 0;
  const double length = mean_edge_length(node);
  load_star(visit, node);
  NodeStar& star = visit.star;
  const NodeEnergy plain = node_energy(star, x0, 0, EnergyDerivatives::kHessian);
  const bool valid = plain.min_det > 0;
  // The regularisation of Escobar et al.: delta^2 = eps (eps - min det) below eps.
  const double epsilon = 1e-3 * length * length * length;
  const double delta = plain.min_det < epsilon ? std::sqrt(epsilon * (epsilon - plain.min_det)) : 0;
  const NodeEnergy start =
      delta > 0 ? node_energy(star, x0, delta, EnergyDerivatives::kHessian) : plain;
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
  for (int i = 0; i < m; ++i)
    for (int j = 0; j < m; ++j) hessian[i][j] = directions[i].dot(start.hessian * directions[j]);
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
    NodeEnergy e = node_energy(star, p, valid ? 0 : delta, EnergyDerivatives::kNone);
    if (valid ? !(e.min_det > 0 && e.value < plain.value) : !(e.value < start.value)) continue;
    // Accepted in full, the step may still fall far short: near the energy's barrier (a frame
    // going flat, an energy like 1 / det^2) a Newton step lengthens det by only a third.
    // Longer steps are tried while they lower the energy further.
    if (lengthen && tries == 0 && valid)
      for (double grow = 2; grow * s.norm() <= 0.5 * length; grow *= 2) {
        Vec3 q;
        if (!project(node, x0 + grow * s, q)) break;
        const NodeEnergy longer = node_energy(star, q, 0, EnergyDerivatives::kNone);
        if (!(longer.min_det > 0 && longer.value < e.value)) break;
        p = q;
        e = longer;
      }
    // Untangling, the regularised energy can prefer a collapsed hex to an inverted one:
    // the worst hex must not get worse.
    const double lowest = valid ? -INFINITY : current_quality(node);
    if (local_quality(visit, p, visit.scratch.data(), lowest) < lowest) continue;
    move(node, p, visit.scratch.data());
    return valid ? plain.value - e.value : INFINITY;
  }
  return 0;
}

void Smoother::newton_sweep(double skip_quality, double over_relaxation, bool lengthen,
                            std::vector<uint8_t>& active, std::vector<uint8_t>& next_active) {
  sweep(active, next_active, skip_quality, [&](Visit& visit, size_t b) {
    const int32_t node = nodes_[b];
    return current_quality(node) < skip_quality &&
           newton_node(visit, node, over_relaxation, lengthen) > kEnergyChange;
  });
}

void Smoother::reproject(const std::vector<int32_t>& nodes, double floor) {
  Visit& visit = visits_[0];
  for (int32_t node : nodes) {
    if (!constraints_[node].on_surface()) continue;
    const Vec3 current = mesh_.node(node);
    Vec3 target;
    if (!project(node, current, target)) continue;
    if ((target - current).squaredNorm() < 1e-20 * edge_scale_squared(node)) continue;
    const double before = current_quality(node);
    load_star(visit, node);
    for (double way = 1; way >= 0.125; way *= 0.5) {
      const Vec3 p = current + way * (target - current);
      const double lowest = std::min(before, floor);
      if (local_quality(visit, p, visit.scratch.data(), lowest) < lowest) continue;
      move(node, p, visit.scratch.data());
      break;
    }
  }
}

void Smoother::move_onto_union_boundary(const std::vector<int32_t>& nodes,
                                        const UnionBoundary& unions) {
  Visit& visit = visits_[0];
  for (int32_t node : nodes) {
    NodeConstraint c = constraints_[node];
    Vec3 p = mesh_.node(node);
    if (!unions.move_onto_boundary(c, p, box_)) continue;
    load_star(visit, node);
    if (!(local_quality(visit, p, visit.scratch.data()) > 0)) continue;
    constraints_[node] = c;
    move(node, p, visit.scratch.data());
  }
}

int64_t Smoother::optimise(double target, bool soft, std::vector<uint8_t>& active,
                           std::vector<uint8_t>& next_active) {
  return sweep(active, next_active, target, [&](Visit& visit, size_t b) {
    const int32_t node = nodes_[b];
    return current_quality(node) < target && optimise_node(visit, node, soft);
  });
}

}  // namespace smoothing
}  // namespace hexcut
