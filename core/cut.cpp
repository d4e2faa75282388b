#include "core/cut.h"

#include <cmath>
#include <functional>
#include <string>

#include "core/cavities.h"
#include "core/cell_labels.h"
#include "core/cut_guards.h"
#include "core/cut_report.h"
#include "core/grid.h"
#include "core/grid_field.h"
#include "core/kept_part_meshing.h"
#include "core/narrow_parts.h"
#include "core/projection_surfaces.h"
#include "core/quality_fields.h"
#include "core/surface_query.h"
#include "core/touching_solids.h"
#include "core/tri_surface_components.h"
#include "core/union_boundary.h"

namespace hexcut {
namespace {

Box bounding_box(const std::vector<TriSurface>& surfaces) {
  Box box = Box::empty();
  for (const TriSurface& s : surfaces)
    for (const Vec3& v : s.vertices) box.include(v);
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
  // Cutters: one per connected piece (closed ones that touch along shared faces as one, see
  // core/touching_solids.h), with the cavities it holds (core/cavities.h); closed pieces form a
  // union, open ones split the block.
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
  merge_touching_solids(cutters, source, result.warnings);
  merge_cavities(cutters, source, result.warnings);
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
  const std::vector<uint8_t> changing = pieces_changing_cells(pieces, grid, fields);
  if (Status s = check_cutters_change_cells(pieces, grid, changing, result.warnings); !s) return s;
  warn_touching_closed_cutters(pieces, grid, fields, result.warnings);
  warn_cutters_touching_box(pieces, grid, fields, result.warnings);
  const std::vector<NarrowPart> narrow_parts =
      find_narrow_parts(pieces, changing, grid, fields, queries);
  clock.end("classify");

  const ProjectionSurfaces projection(cutters, options.crease_degrees);
  const UnionBoundary unions(sides, queries, projection, 1e-6 * grid.spacing().minCoeff());
  // Two ways to mesh the kept part: alone, or with the other side while smoothing (so that
  // hexes on both sides hold the surface nodes), the other side going afterwards. Keeping the
  // inside of overlapping closed cutters, the curve where they meet is re-entrant in the part:
  // meshed alone, the smoother folded the boundary quads along it into fins (inverted hexes at
  // 8 of 35 resolutions of the two cylinders) while the cell labels cut notches along it;
  // since de2c64a alone is as good (two cylinders, 16-48 cells in two boxes: all 66 valid,
  // mean min scaled Jacobian 0.626 with the outside, 0.630 alone) at half the time, and the
  // other way is tried where alone is poor.
  const bool inside_overlaps =
      options.keep == Keep::kInside && closed_cutters_overlap(fields, sides);
  // The sharp edges of a closed cutter that bend into the kept part are re-entrant too: its
  // convex ones keeping the outside (the cylinders' rims), its concave ones keeping the inside
  // (the flange's shoulders). Meshed with the other side they fare better where the kept side
  // alone is poor (min scaled Jacobian 0.32 -> 0.64 for the cylinder's outside in its
  // bounding box at 40 cells, 0.33 -> 0.62 for the flange's inside at 160), but elsewhere
  // mostly worse (the two cylinders' outside at 40 cells: 0.56 -> 0.44; the flange's inside at
  // 40: 0.49 -> 0.30). So the other way is tried only where the first is poor, and the better
  // of the two is kept (the two cylinders' inside at 19 cells, with the notch the cell labels
  // then cut along their curve: INVALID with the outside, valid alone). Not with crease capture:
  // there the other side can cost the kept one its creases, which the worst hex does not show (an
  // L-shaped block inside at 17 cells: min 0.49 -> 0.57, but two convex edges lost, volume 2 %
  // short).
  const bool may_try_other_way =
      options.smooth_iterations > 0 && options.crease_degrees >= 180 &&
      (inside_overlaps ||
       (options.keep == Keep::kOutside &&
        closed_cutter_has_crease(cutters, grid.box, CreaseBend::kConvex)) ||
       (options.keep == Keep::kInside &&
        closed_cutter_has_crease(cutters, grid.box, CreaseBend::kConcave)));
  const MeshingInputs inputs{grid,    sides,  queries,   unions, projection,
                             options, report, cancelled, clock};
  int64_t meshings = 0;
  KeptPart kept = mesh_best_way(inputs, may_try_other_way, fields, result, meshings);
  if (cancelled) return Status::error("cancelled");
  if (kept.fitted.mesh.num_hexes() == 0)
    return Status::error(
        "cut: no hexes are left (every cell is on the removed side; check --keep and the box)");
  // A part poor with a sheet per crossing cutter is meshed again the other way first.
  const bool meshed_again =
      kept.fitted.crossing_sheets
          ? mesh_with_one_sheet_if_poor(inputs, may_try_other_way, classify, result, kept, meshings)
          : mesh_again_if_poor(inputs, may_try_other_way, classify, result, kept, meshings);
  if (!meshed_again ||
      !mesh_with_creases_if_invalid(inputs, cutters, classify, result, kept, meshings))
    return Status::error("cancelled");
  result.stats = kept.stats;
  result.stats.meshings = meshings;
  result.warnings = kept.warnings;

  if (!report("check", 0)) return Status::error("cancelled");
  result.mesh = std::move(kept.fitted.mesh);
  // Done with, the nodes' constraints give their memory back to the check (16 bytes a node).
  kept.fitted.constraints = std::vector<NodeConstraint>();
  CheckedQuality checked = check_with_quality(result.mesh, options.threads);
  result.check = std::move(checked.check);
  result.quality = checked.quality.report;
  result.cell_fields = cut_cell_fields(std::move(checked.quality));
  explain_poor_hexes(narrow_parts, grid, result.mesh, result.cell_fields, result.warnings);
  result.stats.final_hexes = result.mesh.num_hexes();
  result.stats.final_nodes = result.mesh.num_nodes();
  clock.end("check");
  report("done", 1);
  return result;
}

}  // namespace hexcut
