// Parts too narrow for the hexes: cutters that meet each other or the box at a shallow angle,
// parts thinner than two cells; and the poor hexes near them.
#include <catch2/catch.hpp>
#include <cmath>
#include <string>
#include <vector>

#include "core/cut.h"
#include "core/grid.h"
#include "core/grid_field.h"
#include "core/narrow_parts.h"
#include "core/surface_query.h"
#include "surface_builders.h"

using namespace hexcut;
using Approx = Catch::Detail::Approx;

namespace {

const double kPi = 3.14159265358979323846;
const Box kBlock{Vec3::Constant(-0.5), Vec3::Constant(0.5)};

// The contacts of `surfaces` (each its own piece) in the block at `cells`.
std::vector<NarrowPart> narrow_parts_of(const std::vector<TriSurface>& surfaces, int64_t cells) {
  const GridSpec grid = grid_spec_from_cells(kBlock, cells).value();
  std::vector<SurfaceQuery> queries;
  std::vector<GridField> fields;
  std::vector<int32_t> source;
  for (const TriSurface& s : surfaces) queries.emplace_back(s);
  for (const SurfaceQuery& q : queries) {
    fields.push_back(compute_grid_field(grid, q, 1.05 * grid.spacing().norm()));
    source.push_back(static_cast<int32_t>(source.size()));
  }
  const CutterPieces pieces{surfaces, surfaces, source};
  return find_narrow_parts(pieces, pieces_changing_cells(pieces, grid, fields), grid, fields,
                           queries);
}

// The sheet z = slope x + height over [-0.8, 0.8]^2, normal up.
TriSurface sloped_sheet(const std::string& name, double slope, double height) {
  TriSurface s = test::z_sheet(height, 0.8, 8);
  for (Vec3& p : s.vertices) p.z() += slope * p.x();
  s.name = name;
  return s;
}

}  // namespace

TEST_CASE("narrow parts: two sheets crossing at 10 degrees, not at 60") {
  for (const double degrees : {10.0, 60.0}) {
    INFO(degrees);
    const std::vector<NarrowPart> contacts = narrow_parts_of(
        {sloped_sheet("a", 0, 0.01), sloped_sheet("b", std::tan(degrees * kPi / 180), 0.01)}, 20);
    if (degrees == 60) {
      CHECK(contacts.empty());
      continue;
    }
    // The sheets cross the faces x0, x1 at 80 degrees or more, y0 and y1 at 90.
    REQUIRE(contacts.size() == 1);
    CHECK(contacts[0].where == "cutters 'a' and 'b'");
    CHECK(contacts[0].narrowest() == Approx(10).margin(1e-6));
    CHECK(contacts[0].kind == NarrowPart::Kind::kWedge);
    CHECK_FALSE(contacts[0].nodes.empty());
  }
}

TEST_CASE("narrow parts: the wedge outside two spheres that barely overlap") {
  // Radius 0.3, centres 0.59 apart: along the circle where they cross, the outward normals
  // are 158.9 degrees apart, so the part outside both narrows to 21.1 degrees there (less
  // towards the gap beside it); centres 0.3 apart cross at 120 degrees.
  for (const double apart : {0.59, 0.3}) {
    INFO(apart);
    const std::vector<NarrowPart> contacts =
        narrow_parts_of({test::icosphere(Vec3(-apart / 2, 0, 0), 0.3, 4),
                         test::icosphere(Vec3(apart / 2, 0, 0), 0.3, 4)},
                        24);
    if (apart == 0.3) {
      CHECK(contacts.empty());
      continue;
    }
    for (auto& c : contacts)
      UNSCOPED_INFO(c.where << " " << c.narrowest() << " " << c.nodes.size());
    REQUIRE(contacts.size() == 1);
    CHECK(contacts[0].where.find("cutters '") == 0);
    CHECK(contacts[0].narrowest() < 21.1);
  }
}

TEST_CASE("narrow parts: a sheet leaving the block through a face at 10 degrees") {
  // z = 0.45 + tan(10) x reaches the face z = 0.5 at x = 0.284 and leaves the block there.
  const std::vector<NarrowPart> contacts =
      narrow_parts_of({sloped_sheet("s", std::tan(10 * kPi / 180), 0.45)}, 20);
  REQUIRE(contacts.size() == 1);
  CHECK(contacts[0].where == "cutter 's' and the box face z1");
  CHECK(contacts[0].narrowest() == Approx(10).margin(1e-6));
}

TEST_CASE("narrow parts: the poor hexes of a cut are counted where the sheets meet") {
  CutOptions options;
  options.box = kBlock;
  options.cells = 16;
  options.keep = Keep::kAll;
  options.smooth_iterations = 0;  // smoothed, the cut at 10 degrees is meshed three times (12 s)
  for (const double degrees : {10.0, 60.0}) {
    INFO(degrees);
    Result<CutResult> r =
        cut({sloped_sheet("a", 0, 0.01), sloped_sheet("b", std::tan(degrees * kPi / 180), 0.01)},
            options);
    REQUIRE(r.ok());
    int64_t invalid = 0;
    for (const CellField& f : r->cell_fields)
      if (f.name == "invalid")
        for (double v : f.values) invalid += v != 0;
    std::string named;
    for (const std::string& w : r->warnings)
      if (w.find("meet at a shallow angle") != std::string::npos) named = w;
    if (degrees == 60) {
      CHECK(named.empty());
      continue;
    }
    INFO(named);
    // Unsmoothed, the block's other hexes are cubes: the invalid ones lie along the line where
    // the sheets cross, where they are within a cell of both (at half a cell, 176 of the 192:
    // the wedge is thinner than a cell up to 5.7 cells from the line).
    REQUIRE(invalid > 0);
    const std::string tail = " of the " + std::to_string(invalid) +
                             " invalid hexes lie within 2 cells of where cutters 'a' and 'b' "
                             "meet at a shallow angle: the part between them narrows to a wedge "
                             "of 10.0 degrees near (";
    CHECK(named.find(std::to_string(invalid) + tail) == 0);
  }
}

TEST_CASE("narrow parts: a slab thinner than two cells, not one of three") {
  // Boxes across the block, 1.5 and then 3 cells thick (cells of 0.05): the first holds two
  // nodes along z between nodes outside it, the second three.
  for (const double cells : {1.5, 3.0}) {
    INFO(cells);
    const double half = 0.025 * cells;
    TriSurface slab = test::axis_box(Vec3(-0.8, -0.8, 0.013 - half), Vec3(0.8, 0.8, 0.013 + half));
    slab.name = "slab";
    const std::vector<NarrowPart> parts = narrow_parts_of({slab}, 20);
    if (cells == 3) {
      CHECK(parts.empty());
      continue;
    }
    REQUIRE(parts.size() == 1);
    CHECK(parts[0].kind == NarrowPart::Kind::kThin);
    CHECK(parts[0].where == "inside cutter 'slab'");
    // Along z, the run of nodes inside it (two) and the distances of the nodes across from it:
    // its 1.5 cells, exactly.
    CHECK(parts[0].narrowest() == Approx(1.5).margin(1e-9));
  }
}
