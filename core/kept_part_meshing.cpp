#include "core/kept_part_meshing.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "core/constraint_release.h"
#include "core/mesh_smooth.h"
#include "core/quality_metrics.h"
#include "core/tri_surface_components.h"

namespace hexcut {
namespace {

// Where the smoothed mesh keeps inverted or degenerate hexes, the nodes around them let go of
// their creases (the edge is rounded off there), and where hexes are still bad, of their
// surfaces; the mesh is smoothed again after each (also for hexes of a side to be removed: it
// holds the kept one while smoothing).
// Returns whether the smoothing left bad hexes (which the releases may or may not have mended).
bool release_and_resmooth(FittedMesh& fitted, const ProjectionSurfaces& projection,
                          const UnionBoundary& unions, const GridSpec& grid,
                          const SmoothOptions& smooth, const ProgressFn& report, CutStats& stats,
                          std::vector<std::string>& warnings) {
  auto resmooth = [&] {
    stats.smoothing_passes +=
        smooth_mesh(fitted.mesh, fitted.constraints, projection, unions, grid.box, smooth, report)
            .passes;
  };
  bool had_bad_hexes = false;
  if (projection.has_creases()) {
    const std::vector<int32_t> near_bad = nodes_near_bad_hexes(fitted.mesh, 2);
    had_bad_hexes = !near_bad.empty();
    const int64_t released = release_creases(near_bad, projection, fitted.constraints);
    if (released > 0) {
      warnings.push_back(std::to_string(released) +
                         " nodes near invalid hexes let go of their crease (the edge is rounded "
                         "off there)");
      resmooth();
    }
  }
  // Then the nodes of the bad hexes let go of their surfaces; back on their constraints after
  // the smoothing, they come as close to the surface as the hexes allow. (Releasing the ring of
  // nodes around them too untangled none of the cuts that this leaves invalid.)
  const std::vector<int32_t> near_bad = nodes_near_bad_hexes(fitted.mesh, 0);
  had_bad_hexes |= !near_bad.empty();
  const std::vector<ReleasedNode> released = release_surfaces(near_bad, fitted.constraints);
  if (released.empty()) return had_bad_hexes;
  resmooth();
  std::vector<int32_t> nodes;
  for (const ReleasedNode& r : released) {
    fitted.constraints[r.node] = r.held;
    nodes.push_back(r.node);
  }
  pull_onto_constraints(fitted.mesh, fitted.constraints, projection, grid.box, nodes, smooth);
  stats.released_nodes = static_cast<int64_t>(released.size());
  stats.released_departure_cells =
      greatest_departure(fitted.mesh, released, projection) / grid.spacing().maxCoeff();
  char text[160];
  std::snprintf(text, sizeof text,
                "%zu nodes near invalid hexes let go of the cutting surface (the mesh departs "
                "from it there by up to %.2g cells)",
                released.size(), stats.released_departure_cells);
  warnings.push_back(text);
  return true;
}

// The worst scaled Jacobian of `mesh`, or -1 with an inverted or degenerate hex (whose scaled
// Jacobian can still be positive); +inf for no hexes.
double grade(const HexMesh& mesh) {
  double worst = INFINITY;
  for (int32_t h = 0; h < mesh.num_hexes(); ++h) {
    const HexQuality q = hex_quality(mesh.corners(h));
    if (q.inverted() || q.degenerate) return -1;
    worst = std::min(worst, q.scaled_jacobian);
  }
  return worst;
}

// `in` with other options and the projection they call for.
MeshingInputs inputs_with(const MeshingInputs& in, const CutOptions& options,
                          const UnionBoundary& unions, const ProjectionSurfaces& projection) {
  return {in.grid, in.sides,  in.cutters,   unions,  projection,
          options, in.report, in.cancelled, in.clock};
}

// A grade for people.
std::string worst_text(double grade) {
  if (grade < 0) return "INVALID";
  char text[40];
  std::snprintf(text, sizeof text, "worst scaled Jacobian %.3f", grade);
  return text;
}

// The grid's cells labelled, fitted to the cutters and smoothed as `mesh_keep` (the side kept,
// or all), then the side options.keep; its counts and warnings add to those of `so_far`.
// `fields` are cleared once fitted when this is their `last_fit`. Stops when cancelled.
KeptPart mesh_kept_part(const MeshingInputs& in, Keep mesh_keep, std::vector<GridField>& fields,
                        bool last_fit, const CutResult& so_far) {
  KeptPart part;
  part.stats = so_far.stats;
  part.warnings = so_far.warnings;
  if (!in.report("label", 0)) return part;
  const CellLabels labels = label_cells(in.grid, fields, in.sides, mesh_keep, &in.cutters);
  part.stats.relabelled_cells = labels.relabelled;
  part.stats.nonmanifold_vertices = labels.unresolved;
  if (!part.can_be_valid())
    part.warnings.push_back(std::to_string(labels.unresolved) +
                            " grid vertices stay non-manifold after the repair: the mesh is "
                            "invalid there, which no smoothing mends (smoothed once, not meshed "
                            "again)");
  in.clock.end("label");

  if (!in.report("move", 0)) return part;
  FitOptions fit_options;
  fit_options.keep = mesh_keep;
  fit_options.buffer = in.options.buffer;
  fit_options.sheet_per_crossing_cutter = in.options.sheet_per_crossing_cutter;
  part.fitted =
      fit_mesh(in.grid, labels, fields, in.sides, in.unions, in.projection, fit_options, [&] {
        in.clock.end("move");
        in.report("buffer", 0);
      });
  if (last_fit) fields.clear();
  part.stats.moved_nodes = part.fitted.moved_nodes;
  in.clock.end("buffer");
  if (in.cancelled || part.fitted.mesh.num_hexes() == 0) return part;

  if (in.options.smooth_iterations > 0) {
    SmoothOptions smooth;
    smooth.laplacian_iterations = in.options.smooth_iterations;
    smooth.threads = in.options.threads;
    // Other sweep counts only for the kept side's first smoothing: with both sides meshed or
    // after the surfaces let go they mended no tangle (the elephant at 42 to 120 cells: every
    // minimum the same but at 54 cells, 0.238 -> 0.212) and doubled the time of those cuts (51
    // cells: 28 -> 52 s).
    smooth.retry_other_sweeps = mesh_keep == in.options.keep && part.can_be_valid();
    if (!part.can_be_valid()) smooth.redo_below = -INFINITY;  // never redone
    const SmoothStats s = smooth_mesh(part.fitted.mesh, part.fitted.constraints, in.projection,
                                      in.unions, in.grid.box, smooth, in.report);
    if (in.cancelled) return part;
    smooth.retry_other_sweeps = false;
    part.stats.smoothed_nodes = s.band_nodes;
    part.stats.smoothing_passes = s.passes;
    part.nearly_flat = s.worst_quality < kNearlyFlat * kNearlyFlat * kNearlyFlat;
    if (part.can_be_valid())
      part.had_bad_hexes = release_and_resmooth(part.fitted, in.projection, in.unions, in.grid,
                                                smooth, in.report, part.stats, part.warnings);
  }
  if (mesh_keep != in.options.keep) remove_unkept_hexes(part.fitted, in.options.keep);
  part.stats.buffer_hexes = part.fitted.buffer_hexes;
  part.stats.removed_hexes = part.fitted.removed_hexes;
  in.clock.end("smooth");
  return part;
}

}  // namespace

KeptPart mesh_best_way(const MeshingInputs& in, bool may_try_other_way,
                       std::vector<GridField>& fields, const CutResult& so_far, int64_t& meshings) {
  KeptPart kept = mesh_kept_part(in, in.options.keep, fields, !may_try_other_way, so_far);
  ++meshings;
  // A pass over every hex: only where another way may be tried.
  const double first = in.cancelled || !may_try_other_way ? INFINITY : grade(kept.fitted.mesh);
  // The second meshing costs up to five times the first: every gain measured was from below
  // 0.35, and the flange's inside at 40 cells (0.49) got worse (0.30).
  constexpr double kTryOtherWayBelow = 0.45;
  if (first >= kTryOtherWayBelow) {
    fields.clear();
    return kept;
  }
  KeptPart other = mesh_kept_part(in, Keep::kAll, fields, true, so_far);
  ++meshings;
  if (!in.cancelled && other.fitted.mesh.num_hexes() > 0 && grade(other.fitted.mesh) > first)
    return other;
  return kept;
}

namespace {

// The part meshed again with `options`, its cutters classified anew (their fields are gone
// once fitted).
KeptPart mesh_again_with(const MeshingInputs& in, const CutOptions& options, bool may_try_other_way,
                         const std::function<std::vector<GridField>()>& classify,
                         const CutResult& so_far, int64_t& meshings) {
  const MeshingInputs inputs = inputs_with(in, options, in.unions, in.projection);
  std::vector<GridField> fields = classify();
  in.clock.end("classify");
  return mesh_best_way(inputs, may_try_other_way, fields, so_far, meshings);
}

// grade() of a part meshed again; -1 without hexes.
double grade_of(const KeptPart& part) {
  return part.fitted.mesh.num_hexes() > 0 ? grade(part.fitted.mesh) : -1;
}

}  // namespace

bool mesh_again_if_poor(const MeshingInputs& in, bool may_try_other_way,
                        const std::function<std::vector<GridField>()>& classify,
                        const CutResult& so_far, KeptPart& kept, int64_t& meshings) {
  if ((!kept.had_bad_hexes && !kept.nearly_flat) || !kept.can_be_valid()) return true;
  double best = grade(kept.fitted.mesh);
  const int32_t sweeps_given = in.options.smooth_iterations;
  std::string note = "smoothing with " + std::to_string(sweeps_given) +
                     " Laplacian sweeps left inverted or flat hexes (in the end " +
                     worst_text(best) + ")";
  bool again = false;
  for (const int32_t sweeps : other_sweep_counts(sweeps_given)) {
    if (best >= kMeshAgainBelow) continue;
    CutOptions options = in.options;
    options.smooth_iterations = sweeps;
    KeptPart part = mesh_again_with(in, options, may_try_other_way, classify, so_far, meshings);
    if (in.cancelled) return false;
    const double g = grade_of(part);
    note += std::string(again ? ", " : "; meshed again ") + "with " + std::to_string(sweeps) +
            ": " + worst_text(g);
    again = true;
    if (g > best) {
      best = g;
      kept = std::move(part);
      note += ", kept";
    }
  }
  if (again) kept.warnings.push_back(note);
  return true;
}

bool mesh_with_one_sheet_if_poor(const MeshingInputs& in, bool may_try_other_way,
                                 const std::function<std::vector<GridField>()>& classify,
                                 const CutResult& so_far, KeptPart& kept, int64_t& meshings) {
  const double best = grade(kept.fitted.mesh);
  if (best >= kMeshAgainBelow || !kept.can_be_valid()) return true;
  CutOptions options = in.options;
  options.sheet_per_crossing_cutter = false;
  const MeshingInputs one_sheet = inputs_with(in, options, in.unions, in.projection);
  KeptPart part = mesh_again_with(in, options, may_try_other_way, classify, so_far, meshings);
  if (in.cancelled ||
      !mesh_again_if_poor(one_sheet, may_try_other_way, classify, so_far, part, meshings))
    return false;
  const double g = grade_of(part);
  const std::string note = "with a buffer sheet per crossing cutter the mesh was poor (" +
                           worst_text(best) +
                           "); meshed again with one sheet per region: " + worst_text(g);
  if (g > best) {
    part.warnings.push_back(note + ", kept");
    kept = std::move(part);
  } else {
    kept.warnings.push_back(note);
  }
  return true;
}

bool mesh_with_creases_if_invalid(const MeshingInputs& in, const std::vector<TriSurface>& surfaces,
                                  const std::function<std::vector<GridField>()>& classify,
                                  const CutResult& so_far, KeptPart& kept, int64_t& meshings) {
  if (!kept.had_bad_hexes || !kept.can_be_valid() || in.options.crease_degrees < 180 ||
      in.options.smooth_iterations == 0)
    return true;
  const bool sharp = std::any_of(surfaces.begin(), surfaces.end(), [&](const TriSurface& s) {
    return has_crease_in(s, in.grid.box, kFallbackCreaseDegrees, CreaseBend::kEither);
  });
  if (!sharp || grade(kept.fitted.mesh) >= 0) return true;
  CutOptions options = in.options;
  options.crease_degrees = kFallbackCreaseDegrees;
  const ProjectionSurfaces projection(surfaces, options.crease_degrees);
  const UnionBoundary unions(in.sides, in.cutters, projection, in.unions.tolerance());
  const MeshingInputs inputs = inputs_with(in, options, unions, projection);
  std::vector<GridField> fields = classify();
  in.clock.end("classify");
  KeptPart part = mesh_best_way(inputs, false, fields, so_far, meshings);
  if (in.cancelled) return false;
  const double g = grade_of(part);
  char tried[120];
  std::snprintf(tried, sizeof tried,
                "without crease capture the mesh stayed INVALID; meshed again with crease "
                "capture at %g degrees: ",
                kFallbackCreaseDegrees);
  if (g < 0) {
    kept.warnings.push_back(tried + worst_text(g) + " too");
    return true;
  }
  part.warnings.push_back(tried + worst_text(g) + ", kept");
  kept = std::move(part);
  return true;
}

}  // namespace hexcut
