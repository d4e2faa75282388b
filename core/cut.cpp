#include "core/cut.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <functional>
#include <limits>
#include <string>

#include "core/cell_labels.h"
#include "core/constraint_release.h"
#include "core/cut_guards.h"
#include "core/cut_report.h"
#include "core/fit_mesh.h"
#include "core/grid.h"
#include "core/grid_field.h"
#include "core/mesh_smooth.h"
#include "core/projection_surfaces.h"
#include "core/quality_fields.h"
#include "core/quality_metrics.h"
#include "core/surface_query.h"
#include "core/tri_surface_components.h"
#include "core/union_boundary.h"

namespace hexcut {
namespace {

using Clock = std::chrono::steady_clock;

Box bounding_box(const std::vector<TriSurface>& surfaces) {
  Box box{Vec3::Constant(INFINITY), Vec3::Constant(-INFINITY)};
  for (const TriSurface& s : surfaces)
    for (const Vec3& v : s.vertices) {
      box.lo = box.lo.cwiseMin(v);
      box.hi = box.hi.cwiseMax(v);
    }
  return box;
}

// The cutters' bounding box grown by `margin` cells, with `cells` along its longest side.
Result<Box> default_box(const std::vector<TriSurface>& surfaces, double margin, int64_t cells) {
  if (!(margin >= 0) || !std::isfinite(margin))
    return Status::error("margin: must be a non-negative number of cells");
  if (cells <= 2 * margin)
    return Status::error("margin: " + std::to_string(margin) + " cells on each side leave no " +
                         "room in " + std::to_string(cells) + " cells");
  const Box bbox = bounding_box(surfaces);
  const double extent = bbox.size().maxCoeff();
  if (!(extent > 0)) return Status::error("cutters: their bounding box is a single point");
  const double h = extent / (static_cast<double>(cells) - 2 * margin);
  Box box{bbox.lo.array() - margin * h, bbox.hi.array() + margin * h};
  // Flat cutters (a plane) still need a box of some thickness.
  for (int a = 0; a < 3; ++a)
    if (box.hi[a] - box.lo[a] < h) {
      box.lo[a] -= h / 2;
      box.hi[a] += h / 2;
    }
  return box;
}

class StageClock {
 public:
  explicit StageClock(std::vector<StageTiming>& timings) : timings_(timings) {}
  // A stage run again (the kept part meshed a second way) adds to its time.
  void end(const std::string& stage) {
    const auto now = Clock::now();
    const double seconds = std::chrono::duration<double>(now - start_).count();
    start_ = now;
    for (StageTiming& t : timings_)
      if (t.stage == stage) {
        t.seconds += seconds;
        return;
      }
    timings_.push_back({stage, seconds});
  }

 private:
  std::vector<StageTiming>& timings_;
  Clock::time_point start_ = Clock::now();
};

// Whether a grid node lies inside two closed cutters (of the union, the first side field).
bool closed_cutters_overlap(const std::vector<GridField>& fields,
                            const std::vector<SideField>& sides) {
  if (sides.empty() || sides[0].cutters.size() < 2) return false;
  const std::vector<int32_t>& closed = sides[0].cutters;
  for (size_t n = 0; n < fields[closed[0]].sdf.size(); ++n) {
    int inside = 0;
    for (int32_t c : closed) inside += fields[c].sdf[n] < 0;
    if (inside >= 2) return true;
  }
  return false;
}

// Whether a closed cutter has an edge in the box sharper than 45 degrees (between the normals)
// bending as `bend`. (The cylinders' rims are 90 degrees; the torus's triangulation turns by 11
// degrees between neighbours.)
bool closed_cutter_has_crease(const std::vector<TriSurface>& cutters, const Box& box,
                              CreaseBend bend) {
  for (const TriSurface& c : cutters)
    if (c.closed && has_crease_in(c, box, 45.0, bend)) return true;
  return false;
}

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

struct KeptPart {
  FittedMesh fitted;  // the hexes kept, smoothed
  CutStats stats;
  std::vector<std::string> warnings;
  bool had_bad_hexes = false;  // after the smoothing, before the releases (either side)
};

struct MeshingInputs {
  const GridSpec& grid;
  const std::vector<SideField>& sides;
  const UnionBoundary& unions;
  const ProjectionSurfaces& projection;
  const CutOptions& options;
  const ProgressFn& report;
  const bool& cancelled;
  StageClock& clock;
};

// The grid's cells labelled, fitted to the cutters and smoothed as `mesh_keep` (the side kept,
// or all), then the side options.keep; its counts and warnings add to those of `so_far`.
// `fields` are cleared once fitted when this is their `last_fit`. Stops when cancelled.
KeptPart mesh_kept_part(const MeshingInputs& in, Keep mesh_keep, std::vector<GridField>& fields,
                        bool last_fit, const CutResult& so_far) {
  KeptPart part;
  part.stats = so_far.stats;
  part.warnings = so_far.warnings;
  if (!in.report("label", 0)) return part;
  const CellLabels labels = label_cells(in.grid, fields, in.sides, mesh_keep);
  part.stats.relabelled_cells = labels.relabelled;
  part.stats.nonmanifold_vertices = labels.unresolved;
  if (labels.unresolved > 0)
    part.warnings.push_back(std::to_string(labels.unresolved) +
                            " grid vertices stay non-manifold after the repair");
  in.clock.end("label");

  if (!in.report("move", 0)) return part;
  FitOptions fit_options;
  fit_options.keep = mesh_keep;
  fit_options.buffer = in.options.buffer;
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
    const SmoothStats s = smooth_mesh(part.fitted.mesh, part.fitted.constraints, in.projection,
                                      in.unions, in.grid.box, smooth, in.report);
    if (in.cancelled) return part;
    part.stats.smoothed_nodes = s.band_nodes;
    part.stats.smoothing_passes = s.passes;
    part.had_bad_hexes = release_and_resmooth(part.fitted, in.projection, in.unions, in.grid,
                                              smooth, in.report, part.stats, part.warnings);
  }
  if (mesh_keep != in.options.keep) remove_unkept_hexes(part.fitted, in.options.keep);
  part.stats.buffer_hexes = part.fitted.buffer_hexes;
  part.stats.removed_hexes = part.fitted.removed_hexes;
  in.clock.end("smooth");
  return part;
}

// How the kept part may be meshed (see cut()): first `first_way`; where `may_try_other_way`
// and the first is poor, the other way too.
struct Ways {
  Keep first_way;
  bool may_try_other_way;
};

// The kept part meshed the first way and, where that is poor and the other way may be tried,
// the other way too: the better of the two by the worst hex. Uses up `fields`; adds the ways
// tried to `meshings`.
KeptPart mesh_best_way(const MeshingInputs& in, const Ways& ways, std::vector<GridField>& fields,
                       const CutResult& so_far, int64_t& meshings) {
  KeptPart kept = mesh_kept_part(in, ways.first_way, fields, !ways.may_try_other_way, so_far);
  ++meshings;
  // A pass over every hex: only where another way may be tried.
  const double first = in.cancelled || !ways.may_try_other_way ? INFINITY : grade(kept.fitted.mesh);
  // The second meshing costs up to five times the first: every gain measured was from below
  // 0.35, and the flange's inside at 40 cells (0.49) got worse (0.30).
  constexpr double kTryOtherWayBelow = 0.45;
  if (first >= kTryOtherWayBelow) {
    fields.clear();
    return kept;
  }
  const Keep other_way = ways.first_way == Keep::kAll ? in.options.keep : Keep::kAll;
  KeptPart other = mesh_kept_part(in, other_way, fields, true, so_far);
  ++meshings;
  if (!in.cancelled && other.fitted.mesh.num_hexes() > 0 && grade(other.fitted.mesh) > first)
    return other;
  return kept;
}

// The smoother's path is fragile where a cut is hard: a mesh it leaves invalid, or with flat
// hexes that only their nodes let go of the surface could mend, is often better with another
// number of Laplacian sweeps (the two cylinders at 19 cells: kept whole INVALID with 20, valid
// with 5, 10, 15, 25, 30 or 40, 0.40 at 30; their inside 0.048 with 20, 0.41 with 30). Such a
// `kept` part is meshed again, its cutters classified anew (their fields are gone once
// fitted), with 1.5 times the sweeps, then half, until one is above kMeshAgainBelow; the best
// by the worst hex is kept, with a warning that gives each result. False when cancelled.
bool mesh_again_if_poor(const MeshingInputs& in, const Ways& ways,
                        const std::function<std::vector<GridField>()>& classify,
                        const CutResult& so_far, KeptPart& kept, int64_t& meshings) {
  constexpr double kMeshAgainBelow = 0.2;
  if (!kept.had_bad_hexes) return true;
  double best = grade(kept.fitted.mesh);
  auto worst_text = [](double g) {
    if (g < 0) return std::string("INVALID");
    char text[40];
    std::snprintf(text, sizeof text, "worst scaled Jacobian %.3f", g);
    return std::string(text);
  };
  const int32_t sweeps_given = in.options.smooth_iterations;
  std::string note = "smoothing with " + std::to_string(sweeps_given) +
                     " Laplacian sweeps left inverted or flat hexes (in the end " +
                     worst_text(best) + ")";
  bool again = false;
  for (const int32_t sweeps : {sweeps_given * 3 / 2, sweeps_given / 2}) {
    if (best >= kMeshAgainBelow || sweeps < 1 || sweeps == sweeps_given) continue;
    CutOptions options = in.options;
    options.smooth_iterations = sweeps;
    const MeshingInputs inputs{in.grid, in.sides,  in.unions,    in.projection,
                               options, in.report, in.cancelled, in.clock};
    std::vector<GridField> fields = classify();
    in.clock.end("classify");
    KeptPart part = mesh_best_way(inputs, ways, fields, so_far, meshings);
    if (in.cancelled) return false;
    const double g = part.fitted.mesh.num_hexes() > 0 ? grade(part.fitted.mesh) : -1;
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

}  // namespace

double estimate_cut_memory(int64_t cells, int64_t cutters, int64_t triangles) {
  // Per grid node: a distance field per cutter plus the rasteriser's scratch; per cell: code,
  // cost and the hex itself (8 ids + region) with its quality; topology for the checker.
  const double nodes = static_cast<double>(cells) * 1.05;
  return nodes * (8.0 * cutters + 12 + 24 + 40) + static_cast<double>(cells) * (5 + 36 + 80 + 64) +
         static_cast<double>(triangles) * 200;
}

Result<CutResult> cut(const std::vector<TriSurface>& input_cutters, const CutOptions& options,
                      const ProgressFn& progress) {
  CutResult result;
  StageClock clock(result.timings);
  bool cancelled = false;
  const ProgressFn report = [&](const std::string& stage, double fraction) {
    if (progress && !progress(stage, fraction)) cancelled = true;
    return !cancelled;
  };

  if (Status s = check_cut_options(options); !s) return s;
  // Cutters: one per connected piece; closed pieces form a union, open ones split the block.
  std::vector<TriSurface> cutters;
  std::vector<int32_t> source;  // per piece: its input cutter
  int64_t triangles = 0;
  for (const TriSurface& surface : input_cutters) {
    if (surface.triangles.empty())
      return Status::error("cutter '" + surface.name + "': no triangles");
    for (TriSurface& piece : split_components(surface)) {
      triangles += static_cast<int64_t>(piece.triangles.size());
      cutters.push_back(std::move(piece));
      source.push_back(static_cast<int32_t>(&surface - input_cutters.data()));
    }
  }
  if (cutters.empty()) return Status::error("cut: no cutting surfaces given");
  if (cutters.size() > 127) return Status::error("cut: more than 127 cutting surfaces");
  std::vector<SideField> sides;
  SideField closed_union;
  for (size_t c = 0; c < cutters.size(); ++c)
    if (cutters[c].closed) closed_union.cutters.push_back(static_cast<int32_t>(c));
  if (!closed_union.cutters.empty()) sides.push_back(closed_union);
  for (size_t c = 0; c < cutters.size(); ++c)
    if (!cutters[c].closed) sides.push_back({{static_cast<int32_t>(c)}});
  if (sides.size() > static_cast<size_t>(kMaxSideFields))
    return Status::error("cut: at most " + std::to_string(kMaxSideFields - 1) +
                         " open cutting surfaces are supported");

  // Base grid.
  Box box;
  if (options.box) {
    box = *options.box;
  } else {
    Result<Box> b = default_box(cutters, options.margin_cells, options.cells);
    if (!b) return b.status();
    box = b.value();
  }
  Result<GridSpec> spec = grid_spec_from_cells(box, options.cells);
  if (!spec) return spec.status();
  const GridSpec& grid = spec.value();
  const double memory =
      estimate_cut_memory(grid.num_cells(), static_cast<int64_t>(cutters.size()), triangles);
  if (memory > options.memory_limit_bytes)
    return Status::error(
        "cells: " + std::to_string(grid.nx) + "x" + std::to_string(grid.ny) + "x" +
        std::to_string(grid.nz) + " would need about " +
        std::to_string(static_cast<int64_t>(memory / 1e6)) + " MB, more than the limit of " +
        std::to_string(static_cast<int64_t>(options.memory_limit_bytes / 1e6)) + " MB");
  const CutterPieces pieces{input_cutters, cutters, source};
  if (Status s = check_cutters_meet_box(pieces, grid.box, result.warnings); !s) return s;
  if (Status s = check_open_cutters_span_box(pieces, grid, !options.box); !s) return s;
  if (Status s = check_self_intersections(pieces, options.keep, result.warnings); !s) return s;
  result.stats.grid_hexes = grid.num_cells();
  result.stats.box = grid.box;
  result.stats.nx = grid.nx;
  result.stats.ny = grid.ny;
  result.stats.nz = grid.nz;
  result.stats.cell_size = grid.spacing().maxCoeff();

  // Node signs and distances.
  std::vector<SurfaceQuery> queries;
  queries.reserve(cutters.size());
  for (const TriSurface& c : cutters) queries.emplace_back(c);
  const double band = 1.05 * grid.spacing().norm();
  auto classify = [&] {
    std::vector<GridField> fields;
    for (size_t c = 0; c < cutters.size(); ++c) {
      if (!report("classify", static_cast<double>(c) / cutters.size())) break;
      fields.push_back(compute_grid_field(grid, queries[c], band));
    }
    return fields;
  };
  std::vector<GridField> fields = classify();
  if (cancelled) return Status::error("cancelled");
  if (Status s = check_cutters_change_cells(pieces, grid, fields, result.warnings); !s) return s;
  clock.end("classify");

  const ProjectionSurfaces projection(cutters, options.crease_degrees);
  const UnionBoundary unions(sides, queries, projection, 1e-6 * grid.spacing().minCoeff());
  // Two ways to mesh the kept part: alone, or with the other side while smoothing (so that
  // hexes on both sides hold the surface nodes), the other side going afterwards. Keeping the
  // inside of overlapping closed cutters, the curve where they meet is re-entrant in the part:
  // meshed alone, the smoother folded the boundary quads along it into fins (inverted hexes at
  // 8 of 35 resolutions of the two cylinders), so those are meshed with the outside first.
  const bool inside_overlaps =
      options.keep == Keep::kInside && closed_cutters_overlap(fields, sides);
  const Keep first_way = inside_overlaps ? Keep::kAll : options.keep;
  // The sharp edges of a closed cutter that bend into the kept part are re-entrant too: its
  // convex ones keeping the outside (the cylinders' rims), its concave ones keeping the inside
  // (the flange's shoulders). Meshed with the other side they fare better where the kept side
  // alone is poor (min scaled Jacobian 0.32 -> 0.64 for the cylinder's outside in its
  // bounding box at 40 cells, 0.33 -> 0.62 for the flange's inside at 160), but elsewhere
  // mostly worse (the two cylinders' outside at 40 cells: 0.56 -> 0.44; the flange's inside at
  // 40: 0.49 -> 0.30). So the other way is tried only where the first is poor, and the better
  // of the two is kept (the two cylinders' inside at 19 cells: INVALID with the outside, valid
  // alone). Not with crease capture: there the other side can cost the kept one its creases,
  // which the worst hex does not show (an L-shaped block inside at 17 cells: min 0.49 -> 0.57,
  // but two convex edges lost, volume 2 % short).
  const bool may_try_other_way =
      options.smooth_iterations > 0 && options.crease_degrees >= 180 &&
      (inside_overlaps ||
       (options.keep == Keep::kOutside &&
        closed_cutter_has_crease(cutters, grid.box, CreaseBend::kConvex)) ||
       (options.keep == Keep::kInside &&
        closed_cutter_has_crease(cutters, grid.box, CreaseBend::kConcave)));
  const MeshingInputs inputs{grid, sides, unions, projection, options, report, cancelled, clock};
  const Ways ways{first_way, may_try_other_way};
  int64_t meshings = 0;
  KeptPart kept = mesh_best_way(inputs, ways, fields, result, meshings);
  if (cancelled) return Status::error("cancelled");
  if (kept.fitted.mesh.num_hexes() == 0)
    return Status::error(
        "cut: no hexes are left (every cell is on the removed side; check --keep and the box)");
  if (!mesh_again_if_poor(inputs, ways, classify, result, kept, meshings))
    return Status::error("cancelled");
  result.stats = kept.stats;
  result.stats.meshings = meshings;
  result.warnings = kept.warnings;

  if (!report("check", 0)) return Status::error("cancelled");
  result.mesh = std::move(kept.fitted.mesh);
  CheckedQuality checked = check_with_quality(result.mesh, options.threads);
  result.check = std::move(checked.check);
  result.quality = checked.quality.report;
  result.cell_fields = cut_cell_fields(std::move(checked.quality));
  result.stats.final_hexes = result.mesh.num_hexes();
  result.stats.final_nodes = result.mesh.num_nodes();
  clock.end("check");
  report("done", 1);
  return result;
}

}  // namespace hexcut
