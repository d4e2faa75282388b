#include "core/mesh_smooth.h"

#include "core/smoother.h"

namespace hexcut {
namespace {

double cube(double x) { return x * x * x; }

// The steps in order, on the smoother's band; adds the nodes the compass search moved.
void run_steps(smoothing::Smoother& smoother, const UnionBoundary& unions,
               const SmoothOptions& options, const ProgressFn& progress, SmoothStats& stats) {
  const std::vector<int32_t>& nodes = smoother.nodes();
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
    smoother.newton_sweep(cube(options.newton_skip_quality), options.over_relaxation,
                          options.lengthen_newton_steps, active, next_active);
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
        smoother.optimise(cube(options.target_quality), soft, active, next_active);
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
}

}  // namespace

std::vector<int32_t> other_sweep_counts(int32_t sweeps) {
  std::vector<int32_t> counts;
  for (const int32_t other : {sweeps * 3 / 2, sweeps / 2})
    if (other >= 1 && other != sweeps) counts.push_back(other);
  return counts;
}

SmoothStats smooth_mesh(HexMesh& mesh, std::vector<NodeConstraint>& constraints,
                        const ProjectionSurfaces& projection, const UnionBoundary& unions,
                        const Box& box, const SmoothOptions& options, const ProgressFn& progress) {
  SmoothStats stats;
  // The band's positions and constraints: where the nodes that move start, and are put back.
  std::vector<int32_t> band;
  auto save = [&](std::vector<Vec3>& positions, std::vector<NodeConstraint>& held) {
    positions.clear();
    held.clear();
    for (int32_t node : band) {
      positions.push_back(mesh.node(node));
      held.push_back(constraints[node]);
    }
  };
  auto restore = [&](const std::vector<Vec3>& positions, const std::vector<NodeConstraint>& held) {
    for (size_t i = 0; i < band.size(); ++i) {
      mesh.set_node(band[i], positions[i]);
      constraints[band[i]] = held[i];
    }
  };
  // The redos from the fitted mesh, run in turn after the first smoothing while the best result
  // has a hex below `redo_below`: with plain Newton steps, then, while it is still invalid, with
  // other sweep counts.
  std::vector<SmoothOptions> redos;
  if (options.lengthen_newton_steps) {
    redos.push_back(options);
    redos.back().lengthen_newton_steps = false;
  }
  if (options.retry_other_sweeps)
    for (const int32_t sweeps : other_sweep_counts(options.laplacian_iterations)) {
      redos.push_back(options);
      redos.back().laplacian_iterations = sweeps;
    }
  std::vector<Vec3> start, best;
  std::vector<NodeConstraint> start_constraints, best_constraints;
  double best_worst = 0;
  {
    smoothing::Smoother smoother(mesh, constraints, projection, box, options.band_layers,
                                 options.threads);
    band = smoother.nodes();
    stats.band_nodes = static_cast<int64_t>(band.size());
    stats.passes = 1;
    if (!redos.empty()) save(start, start_constraints);
    run_steps(smoother, unions, options, progress, stats);
    best_worst = smoother.worst_quality();
  }
  int64_t best_optimised = stats.optimised_nodes;
  bool redone = false;
  for (const SmoothOptions& redo : redos) {
    const bool other_sweeps = redo.laplacian_iterations != options.laplacian_iterations;
    if (best_worst >= cube(options.redo_below) || (other_sweeps && best_worst > 0)) break;
    if (progress && !progress("smooth", 0)) break;
    if (!redone) save(best, best_constraints);
    redone = true;
    restore(start, start_constraints);
    smoothing::Smoother smoother(mesh, constraints, projection, box, options.band_layers,
                                 options.threads);
    stats.optimised_nodes = 0;
    run_steps(smoother, unions, redo, progress, stats);
    ++stats.passes;
    if (smoother.worst_quality() >= best_worst) {
      best_worst = smoother.worst_quality();
      best_optimised = stats.optimised_nodes;
      save(best, best_constraints);
    }
  }
  if (redone) restore(best, best_constraints);
  stats.optimised_nodes = best_optimised;
  stats.worst_quality = best_worst;
  return stats;
}

void pull_onto_constraints(HexMesh& mesh, std::vector<NodeConstraint>& constraints,
                           const ProjectionSurfaces& projection, const Box& box,
                           const std::vector<int32_t>& nodes, const SmoothOptions& options) {
  smoothing::Smoother smoother(mesh, constraints, projection, box, 0);
  // Each round moves a node by up to the whole way; a step halved three times is the least.
  for (int round = 0; round < 8; ++round)
    smoother.reproject(nodes, cube(options.reprojection_floor));
}

}  // namespace hexcut
