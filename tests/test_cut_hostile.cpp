// Hostile options and cutters for the cutting pipeline: each is a clear error, or a warning
// where the cut can still be honest.
#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <limits>

#include "core/cut.h"
#include "core/self_intersection.h"
#include "core/vtk_io.h"
#include "tests/surface_builders.h"

using namespace hexcut;
using namespace hexcut::test;

namespace {

const double kNaN = std::numeric_limits<double>::quiet_NaN();
const double kInf = std::numeric_limits<double>::infinity();

TriSurface sphere() { return icosphere(Vec3::Zero(), 0.35, 2); }

CutOptions small(int64_t cells = 8) {
  CutOptions o;
  o.cells = cells;
  o.smooth_iterations = 0;
  return o;
}

// The cut fails with a message holding `part`.
void check_refused(const std::vector<TriSurface>& cutters, const CutOptions& options,
                   const std::string& part) {
  Result<CutResult> r = cut(cutters, options);
  REQUIRE_FALSE(r.ok());
  INFO(r.message());
  CHECK(r.message().find(part) != std::string::npos);
}

int64_t count_has(const std::vector<std::string>& lines, const std::string& part) {
  return std::count_if(lines.begin(), lines.end(),
                       [&](const std::string& l) { return l.find(part) != std::string::npos; });
}

bool any_has(const std::vector<std::string>& lines, const std::string& part) {
  return count_has(lines, part) > 0;
}

// The warnings that name a pinch (unsmoothed, the hexes near the surfaces are poor, and the
// shallow contacts near them are named too).
int64_t pinches(const std::vector<std::string>& warnings) {
  return count_has(warnings, "within half a cell");
}

}  // namespace

TEST_CASE("hostile cut: no cutters, or a cutter without triangles") {
  check_refused({}, small(), "no cutting surfaces");
  TriSurface empty;
  empty.name = "hollow";
  check_refused({empty}, small(), "cutter 'hollow': no triangles");
}

TEST_CASE("hostile cut: zero-volume, inverted and non-finite boxes") {
  CutOptions o = small();
  o.box = Box{Vec3(-0.5, -0.5, 0), Vec3(0.5, 0.5, 0)};
  check_refused({sphere()}, o, "axis z has zero or negative extent");
  o.box = Box{Vec3(0.5, -0.5, -0.5), Vec3(-0.5, 0.5, 0.5)};
  check_refused({sphere()}, o, "axis x has zero or negative extent");
  o.box = Box{Vec3(-0.5, -0.5, -0.5), Vec3(0.5, kNaN, 0.5)};
  check_refused({sphere()}, o, "finite");
  o.box = Box{Vec3(-kInf, -0.5, -0.5), Vec3(0.5, 0.5, 0.5)};
  check_refused({sphere()}, o, "finite");
  // Finite corners whose distance is not: node positions would be NaN.
  o.box = Box{Vec3(-1e308, -0.5, -0.5), Vec3(1e308, 0.5, 0.5)};
  check_refused({sphere()}, o, "extent is too large");
  // So thin that every cell is numerically flat.
  o.box = Box{Vec3(-0.5, -0.5, -0.5), Vec3(0.5, 0.5, -0.5 + 1e-13)};
  check_refused({sphere()}, o, "axis z is too thin");
}

TEST_CASE("hostile cut: cell counts of zero, below zero, absurd, or too big for memory") {
  // The cell count is checked before the default box's margin is measured in cells.
  for (int64_t cells : {0, -7}) {
    CutOptions o = small(cells);
    check_refused({sphere()}, o, "cells: must be at least 1 (got " + std::to_string(cells) + ")");
    o.box = Box{Vec3::Constant(-0.5), Vec3::Constant(0.5)};
    check_refused({sphere()}, o, "cells: must be at least 1 (got " + std::to_string(cells) + ")");
  }
  check_refused({sphere()}, small(int64_t{1} << 40),
                "cells: 1099511627776 along the longest side is absurd");
  // 500^3 cells: within the grid limit, far beyond the default 8 GB of memory.
  CutOptions o = small(500);
  o.box = Box{Vec3::Constant(-0.5), Vec3::Constant(0.5)};
  check_refused({sphere()}, o, "would need about");
  o = small(20);
  o.memory_limit_bytes = 1e5;
  check_refused({sphere()}, o, "more than the limit of 0 MB");
  CHECK(estimate_cut_memory(20 * 20 * 20, 1, 320) > 1e5);
}

TEST_CASE("hostile cut: NaN and negative margins") {
  for (double margin : {kNaN, -1.0, kInf}) {
    CutOptions o = small();
    o.margin_cells = margin;
    check_refused({sphere()}, o, "margin");
  }
  CutOptions o = small(4);
  o.margin_cells = 2;  // 2 cells on each side of 4 leave nothing for the cutters
  check_refused({sphere()}, o, "leave no room");
}

TEST_CASE("hostile cut: a NaN, infinite, zero or negative memory limit is refused as such") {
  for (const auto& [limit, text] :
       {std::pair{kNaN, "nan"}, {kInf, "inf"}, {0.0, "0"}, {-1.0, "-1"}}) {
    CutOptions o = small();
    o.memory_limit_bytes = limit;
    check_refused({sphere()}, o,
                  std::string("memory_limit_bytes: must be a positive, finite number of bytes "
                              "(got ") +
                      text + ")");
  }
}

TEST_CASE("hostile cut: negative smoothing sweeps, and crease angles not in 0 < angle <= 180") {
  CutOptions o = small();
  o.smooth_iterations = -1;
  check_refused({sphere()}, o, "smooth_iterations: must not be negative (got -1)");
  for (const auto& [angle, text] : {std::pair{kNaN, "nan"}, {0.0, "0"}, {181.0, "181"}}) {
    o = small();
    o.crease_degrees = angle;
    check_refused({sphere()}, o,
                  std::string("crease_degrees: expected degrees in (0, 180] (got ") + text + ")");
  }
}

TEST_CASE("hostile cut: a cutter that misses the box is named, and if none meets it, refused") {
  CutOptions o = small();
  o.box = Box{Vec3::Constant(-0.5), Vec3::Constant(0.5)};
  TriSurface far = icosphere(Vec3(3, 0, 0), 0.35, 1);
  far.name = "far";
  check_refused({far}, o,
                "cut: no cutter meets the box (-0.5, -0.5, -0.5)..(0.5, 0.5, 0.5), so nothing "
                "would be cut; cutter 'far' does not intersect the box (it lies entirely outside)");
  // A closed cutter around the whole box does not cut it either.
  TriSurface around = icosphere(Vec3::Zero(), 2, 1);
  around.name = "around";
  check_refused({around}, o, "cutter 'around' does not intersect the box (the box lies inside it)");
  // Beside one that meets it, the cut goes on: the same mesh, with a warning.
  TriSurface inner = sphere();
  inner.name = "inner";
  Result<CutResult> alone = cut({inner}, o);
  Result<CutResult> both = cut({far, inner}, o);
  REQUIRE(alone.ok());
  REQUIRE(both.ok());
  CHECK(both->warnings ==
        std::vector<std::string>{"cutter 'far' does not intersect the box (it lies entirely "
                                 "outside); it is ignored"});
  CHECK(alone->warnings.empty());
  CHECK(both->mesh.positions == alone->mesh.positions);
  CHECK(both->mesh.hex_verts == alone->mesh.hex_verts);
  // Touching the box counts as meeting it, but changes no cell: a sheet in its top face is
  // refused as such, a sphere touching a side beside one that cuts is a warning.
  CutOptions all = o;
  all.keep = Keep::kAll;
  TriSurface top = z_sheet(0.5, 0.6, 3);
  top.name = "top";
  check_refused({top}, all,
                "cut: no cutter changes any cell, so nothing would be cut; cutter 'top' changes "
                "no cell at this resolution (no cell is mostly on its inner side: where it meets "
                "the box it is too small or thin for cells of 0.125, or only touches the box); "
                "use more cells");
  TriSurface touching = icosphere(Vec3(0.85, 0, 0), 0.35, 1);
  touching.name = "touching";
  Result<CutResult> touch = cut({touching, inner}, o);
  REQUIRE(touch.ok());
  CHECK(touch->warnings ==
        std::vector<std::string>{"cutter 'touching' changes no cell at this resolution (no cell "
                                 "is mostly on its inner side: where it meets the box it is too "
                                 "small or thin for cells of 0.125, or only touches the box); "
                                 "use more cells; it is ignored"});
  CHECK(touch->mesh.positions == alone->mesh.positions);
}

TEST_CASE("hostile cut: a cutter thinner than a cell is named, not silently lost") {
  // A 0.6 x 0.6 x 0.008 plate in a block of 0.125 cells: no cell centre lies inside it.
  TriSurface plate = axis_box(Vec3(-0.3, -0.3, -0.004), Vec3(0.3, 0.3, 0.004));
  plate.name = "plate";
  CutOptions o = small();
  o.box = Box{Vec3::Constant(-0.5), Vec3::Constant(0.5)};
  for (Keep keep : {Keep::kOutside, Keep::kInside, Keep::kAll}) {
    o.keep = keep;
    check_refused({plate}, o, "cutter 'plate' changes no cell at this resolution");
  }
  // Beside a cutter that cuts, the plate is a warning and the cut is the other cutter's.
  o.keep = Keep::kOutside;
  Result<CutResult> r = cut({plate, sphere()}, o);
  REQUIRE(r.ok());
  CHECK(any_has(r->warnings, "cutter 'plate' changes no cell"));
  // With cells finer than the plate, it cuts.
  o.box = Box{Vec3(-0.4, -0.4, -0.02), Vec3(0.4, 0.4, 0.02)};
  o.cells = 200;  // 0.004 cells
  Result<CutResult> fine = cut({plate}, o);
  REQUIRE(fine.ok());
  CHECK(fine->warnings.empty());
  CHECK(fine->stats.removed_hexes > 0);
}

TEST_CASE("hostile cut: an open cutter whose rim runs inside the box is refused, named") {
  CutOptions o = small();
  o.keep = Keep::kAll;
  o.box = Box{Vec3::Constant(-0.5), Vec3::Constant(0.5)};
  // A sheet ending at x, y = +-0.4 inside the block: beyond its rim it has no sides.
  TriSurface short_sheet = z_sheet(0.1, 0.4, 4);
  short_sheet.name = "short";
  check_refused({short_sheet}, o,
                "cutter 'short': an open surface splits the block only if it reaches past the box "
                "on every side, but its rim runs inside the box near (");
  check_refused({short_sheet}, o, "give a box within its rim, extend the surface or close it");
  // The default box holds the whole sheet, rim and all: the message says so.
  CutOptions default_box = small();
  default_box.keep = Keep::kAll;
  check_refused({short_sheet}, default_box,
                "the default box holds the whole cutter, so give a --box within its rim");
  // Reaching past the box, or ending in its faces (or within a tenth of a cell of them), splits.
  for (double half : {0.6, 0.5, 0.49}) {
    INFO(half);
    TriSurface sheet = z_sheet(0.1, half, 4);
    Result<CutResult> r = cut({sheet}, o);
    REQUIRE(r.ok());
    CHECK(r->check.valid());
    CHECK(r->mesh.num_hexes() == 8 * 8 * 8 + r->stats.buffer_hexes);
  }
}

TEST_CASE("hostile cut: a surface neither closed nor with a rim is refused, named") {
  // A sphere with the triangles of one half wound the other way, not closed (as given to the
  // library; the readers turn such triangles back): every edge in two triangles, so it has no
  // rim, and no inside either.
  TriSurface mixed = sphere();
  for (auto& t : mixed.triangles)
    if (mixed.vertices[t[0]].x() > 0) std::swap(t[1], t[2]);
  mixed.closed = false;
  mixed.name = "mixed";
  check_refused({mixed}, small(), "cutter 'mixed': its surface has no rim but is not closed");
}

TEST_CASE("hostile cut: a self-intersecting closed cutter is refused for keep inside/outside") {
  TriSurface dented = sphere();
  dented.vertices[0] = -1.6 * dented.vertices[0];
  dented.name = "dented";
  const SelfIntersections found = find_self_intersections(dented);
  REQUIRE(found.pairs > 0);
  const std::string where = "cutter 'dented' is self-intersecting: its triangles " +
                            std::to_string(found.first[0][0]) + " and " +
                            std::to_string(found.first[0][1]) + " cross near (";
  const std::string count = " (" + std::to_string(found.pairs) + " pairs in all)";
  for (Keep keep : {Keep::kOutside, Keep::kInside}) {
    CutOptions o = small();
    o.keep = keep;
    check_refused({dented}, o, where);
    check_refused({dented}, o, count + ": a closed cutter that crosses itself has no well-defined");
  }
  // Keep all meshes it, and says where the regions may be wrong (first; unsmoothed, its spike
  // is named as a thin part too).
  CutOptions o = small();
  o.keep = Keep::kAll;
  Result<CutResult> r = cut({dented}, o);
  REQUIRE(r.ok());
  REQUIRE(count_has(r->warnings, "is self-intersecting") == 1);
  CHECK(r->warnings[0].rfind(where, 0) == 0);
  CHECK(r->warnings[0].find(count + "; its inside is ambiguous") != std::string::npos);
  // Triangles are numbered in the cutter as given, also when it has several components.
  TriSurface two = merged(icosphere(Vec3(0.2, 0.2, 0.2), 0.1, 1), dented);
  two.name = "dented";
  const int32_t offset = static_cast<int32_t>(two.triangles.size() - dented.triangles.size());
  Result<CutResult> r2 = cut({two}, small());
  REQUIRE_FALSE(r2.ok());
  CHECK(r2.message().rfind("cutter 'dented' is self-intersecting: its triangles " +
                               std::to_string(found.first[0][0] + offset) + " and " +
                               std::to_string(found.first[0][1] + offset) + " cross near (",
                           0) == 0);
}

TEST_CASE("hostile cut: two closed cutters crossing each other are a union, not refused") {
  TriSurface a = sphere(), b = icosphere(Vec3(0.2, 0, 0), 0.3, 2);
  a.name = "a";
  b.name = "b";
  Result<CutResult> r = cut({merged(a, b)}, small());
  REQUIRE(r.ok());
  CHECK(r->warnings.empty());
}

TEST_CASE("hostile cut: closed cutters that touch without overlapping are named, with the point") {
  CutOptions o = small(20);
  o.box = Box{Vec3::Constant(-0.5), Vec3::Constant(0.5)};
  o.keep = Keep::kInside;
  for (const double centre : {0.2, 0.1}) {  // tangent at the origin, then overlapping
    TriSurface a = icosphere(Vec3(-centre, 0, 0), 0.2, 3),
               b = icosphere(Vec3(centre, 0, 0), 0.2, 3);
    a.name = "a";
    b.name = "b";
    Result<CutResult> r = cut({a, b}, o);
    REQUIRE(r.ok());
    INFO(centre);
    CHECK(any_has(r->warnings,
                  "cutters 'a' and 'b' come within half a cell of each other near "
                  "(0, 0, 0) without overlapping") == (centre == 0.2));
  }
}

TEST_CASE("hostile cut: a closed cutter that touches a box face from inside is named") {
  CutOptions o = small(20);
  o.box = Box{Vec3::Constant(-0.5), Vec3::Constant(0.5)};
  // Tangent to the face z = 0.5 at (0, 0, 0.5), then a cell below it, then through it.
  for (const double top : {0.5, 0.45, 0.55}) {
    TriSurface s = icosphere(Vec3(0, 0, top - 0.35), 0.35, 3);
    s.name = "s";
    Result<CutResult> r = cut({s}, o);
    REQUIRE(r.ok());
    INFO(top);
    CHECK(any_has(r->warnings,
                  "cutter 's' comes within half a cell of the box without crossing it (touching "
                  "it, or apart by less than the cells resolve) at face z1 near (0, 0, 0.5): "
                  "the block is pinched there") == (top == 0.5));
    CHECK(pinches(r->warnings) == (top == 0.5 ? 1 : 0));
  }
}

TEST_CASE("hostile cut: an open sheet that bulges towards a box face it does not cross is named") {
  CutOptions o = small(20);
  o.box = Box{Vec3::Constant(-0.5), Vec3::Constant(0.5)};
  o.keep = Keep::kAll;
  // A ridge along y, its crest at x = 0 a fifth of a cell from the face z = +-0.5, then 1.2
  // cells from it; normals up, so the face z0 lies behind it.
  for (const double crest : {0.49, 0.44})
    for (const double up : {1.0, -1.0}) {
      TriSurface s = z_sheet(0, 0.6, 2);
      for (Vec3& v : s.vertices) v.z() = up * (crest - 0.3 * std::abs(v.x()));
      s.name = "s";
      Result<CutResult> r = cut({s}, o);
      REQUIRE(r.ok());
      INFO(crest << " " << up);
      CHECK(any_has(r->warnings, std::string("cutter 's' comes within half a cell of the box "
                                             "without crossing it (touching it, or apart by "
                                             "less than the cells resolve) at face z") +
                                     (up > 0 ? "1" : "0") + " near (0, ") == (crest == 0.49));
      CHECK(pinches(r->warnings) == (crest == 0.49 ? 1 : 0));
    }
}

TEST_CASE("hostile cut: a closed cutter touching several box faces is named once, with each") {
  // The sphere of radius 0.35 in the box of half-width 0.35 touches all six faces.
  CutOptions o = small(14);
  o.box = Box{Vec3::Constant(-0.35), Vec3::Constant(0.35)};
  TriSurface s = sphere();
  s.name = "s";
  Result<CutResult> r = cut({s}, o);
  REQUIRE(r.ok());
  int named = 0;
  for (const std::string& w : r->warnings) {
    if (w.find("cutter 's' comes within half a cell of the box") == std::string::npos) continue;
    ++named;
    for (const char* face : {"face x0 near (-0.35, ", "face x1 near (0.35, ", "face y0 near (",
                             "face y1 near (", "face z0 near (", "face z1 near ("})
      CHECK(w.find(face) != std::string::npos);
  }
  CHECK(named == 1);
}

TEST_CASE("hostile cut: a closed cutter that passes by a box edge, crossing its faces, is named") {
  // The edge x = -0.2, y = -0.3 lies 0.0106 outside the sphere (a third of a cell at 31 cells),
  // which crosses both faces and the face z = -0.1 (and the edges between those).
  CutOptions o = small(31);
  o.box = Box{Vec3(-0.2, -0.3, -0.1), Vec3(0.8, 0.7, 0.9)};
  TriSurface s = icosphere(Vec3::Zero(), 0.35, 3);
  s.name = "s";
  Result<CutResult> r = cut({s}, o);
  REQUIRE(r.ok());
  REQUIRE(pinches(r->warnings) == 1);
  INFO(r->warnings[0]);
  CHECK(r->warnings[0].find("cutter 's' comes within half a cell of the box without crossing it "
                            "(touching it, or apart by less than the cells resolve) at edge x0y0 "
                            "near (-0.2, -0.3, ") == 0);
  CHECK(r->warnings[0].find("face") == std::string::npos);
}

TEST_CASE("determinism: the same cut twice writes the same bytes") {
  CutOptions o = small(8);
  o.smooth_iterations = 3;
  o.box = Box{Vec3::Constant(-0.5), Vec3::Constant(0.5)};  // the sheet reaches past it
  const auto written = [&](const CutOptions& options) {
    Result<CutResult> r = cut({sphere(), z_sheet(0.1, 0.6, 7)}, options);
    REQUIRE(r.ok());
    return write_vtk(r->mesh, {}, VtkFormat::kLegacyBinary);
  };
  const std::string first = written(o);
  CHECK(written(o) == first);
  o.keep = Keep::kAll;
  CHECK(written(o) != first);  // the comparison sees a difference when there is one
}
