// Crease capture (--crease-angle) on blocks with sharp edges, meshed inside: the mesh must be
// valid, keep the block's volume and follow its edges and corners with mesh nodes. Without
// crease capture the same meshes round the edges off (volume 3.8 % short for the cube).
#include <algorithm>
#include <catch2/catch.hpp>
#include <vector>

#include "core/cut.h"
#include "core/mesh_volume.h"
#include "surface_builders.h"

using namespace hexcut;
using Approx = Catch::Detail::Approx;

namespace {

// 17 cells across a box of side 1.1 from `lo` (on every axis).
constexpr double kCellsAcross = 17;
const double kCell = 1.1 / kCellsAcross;

CutResult cut_inside(const TriSurface& block, double lo) {
  CutOptions options;
  options.box = Box{Vec3::Constant(lo), Vec3::Constant(lo + 1.1)};
  options.cells = static_cast<int64_t>(kCellsAcross);
  options.keep = Keep::kInside;
  options.crease_degrees = 35;
  auto result = cut({block}, options);
  REQUIRE(result.ok());
  return std::move(result.value());
}

// A prism over a polygon (counter-clockwise in x, y; its fan from vertex 0 must lie inside
// it) between z0 and z1, outward.
TriSurface prism(const std::vector<Vec3>& polygon, double z0, double z1) {
  TriSurface s;
  s.name = "prism";
  const int32_t n = static_cast<int32_t>(polygon.size());
  for (const Vec3& p : polygon) s.vertices.emplace_back(p.x(), p.y(), z0);
  for (const Vec3& p : polygon) s.vertices.emplace_back(p.x(), p.y(), z1);
  for (int32_t i = 0; i < n; ++i) {
    const int32_t j = (i + 1) % n;
    s.triangles.push_back({i, j, n + j});
    s.triangles.push_back({i, n + j, n + i});
  }
  for (int32_t i = 1; i + 1 < n; ++i) {
    s.triangles.push_back({0, i + 1, i});
    s.triangles.push_back({n, n + i, n + i + 1});
  }
  s.closed = true;
  return s;
}

// Largest gap between consecutive mesh nodes on the segment [a, b] (its ends included), in
// cell sizes; infinity when an end has no node on it.
double largest_gap_along(const HexMesh& mesh, const Vec3& a, const Vec3& b) {
  const Vec3 axis = (b - a).normalized();
  const double length = (b - a).norm(), tolerance = 1e-6 * kCell;
  std::vector<double> at;
  for (int32_t n = 0; n < mesh.num_nodes(); ++n) {
    const Vec3 p = mesh.node(n);
    const double t = (p - a).dot(axis);
    if (t < -tolerance || t > length + tolerance) continue;
    if ((p - a - t * axis).norm() <= tolerance) at.push_back(t);
  }
  std::sort(at.begin(), at.end());
  if (at.empty() || at.front() > tolerance || at.back() < length - tolerance) return INFINITY;
  double gap = 0;
  for (size_t i = 1; i < at.size(); ++i) gap = std::max(gap, at[i] - at[i - 1]);
  return gap / kCell;
}

}  // namespace

TEST_CASE("crease capture: a cube keeps its edges and corners") {
  // Its faces 0.86 cells past a grid plane. (Shifted so that they lie 0.55 cells past one,
  // corner nodes are lost and the chains have gaps of up to 1.9 cells: still open.)
  const CutResult result =
      cut_inside(test::axis_box(Vec3::Constant(-0.3), Vec3::Constant(0.3)), -0.55);
  CHECK(result.check.valid());
  CHECK(mesh_volume(result.mesh) == Approx(0.216).epsilon(0.01));
  // Each of the 12 edges, corner to corner, is a chain of mesh nodes at most 1.5 cells apart.
  for (int corner = 0; corner < 8; ++corner)
    for (int axis = 0; axis < 3; ++axis) {
      if (corner & (1 << axis)) continue;
      auto point = [](int c) {
        return Vec3(c & 1 ? 0.3 : -0.3, c & 2 ? 0.3 : -0.3, c & 4 ? 0.3 : -0.3);
      };
      INFO("edge from corner " << corner << " along axis " << axis);
      CHECK(largest_gap_along(result.mesh, point(corner), point(corner | (1 << axis))) <= 1.5);
    }
}

TEST_CASE("crease capture: an L-shaped block keeps its concave edge") {
  // The concave edge 0.19 cells past a grid plane. (On a mid-cell plane, -0.55, the cells
  // along it cannot be folded around it: its nodes stay short of it; still open.)
  const CutResult result = cut_inside(
      prism({{-0.3, -0.3, 0}, {0.3, -0.3, 0}, {0.3, 0, 0}, {0, 0, 0}, {0, 0.3, 0}, {-0.3, 0.3, 0}},
            -0.2, 0.2),
      -0.53);
  CHECK(result.check.valid());
  CHECK(mesh_volume(result.mesh) == Approx(0.108).epsilon(0.01));
  CHECK(largest_gap_along(result.mesh, {0, 0, -0.2}, {0, 0, 0.2}) <= 1.5);
}

TEST_CASE("crease capture: a cube turned off the grid axes stays valid") {
  const CutResult result = cut_inside(test::turned_cube(0.3), -0.55);
  // Where the edges cross the grid diagonally the fit cannot hold every crease node with valid
  // hexes; those let go (the edge is rounded there), and the mesh is valid.
  CHECK(result.check.valid());
  CHECK(mesh_volume(result.mesh) == Approx(0.216).epsilon(0.01));
}

TEST_CASE("crease capture: a turned cube that is INVALID without it is meshed with it") {
  // A cube of side 0.4 turned by arbitrary angles, its corners as a binary STL holds them
  // (floats), inside at 15 cells in the paper's block: without crease capture the nodes near a
  // corner project onto it from three sides, and every way of meshing it (20, 30 and 10
  // Laplacian sweeps, each then letting the nodes there go of the surface) leaves a flat hex.
  // (Should a change mend it without crease capture, another such cube is needed here.)
  TriSurface cube;
  cube.name = "turned_cube";
  const float corners[8][3] = {
      {0.0292927809f, 0.207385376f, 0.275922537f},    {0.307188451f, 0.15991807f, -0.00783942174f},
      {0.0245708916f, 0.188740999f, -0.289435834f},   {-0.253324807f, 0.23620829f, -0.00567389745f},
      {-0.0245708916f, -0.188740999f, 0.289435834f},  {-0.307188451f, -0.15991807f, 0.00783942174f},
      {-0.0292927809f, -0.207385376f, -0.275922537f}, {0.253324807f, -0.23620829f, 0.00567389745f}};
  for (const auto& c : corners) cube.vertices.emplace_back(c[0], c[1], c[2]);
  cube.triangles = {{0, 1, 2}, {0, 2, 3}, {4, 5, 6}, {4, 6, 7}, {0, 3, 5}, {0, 5, 4},
                    {2, 1, 7}, {2, 7, 6}, {3, 2, 6}, {3, 6, 5}, {0, 4, 7}, {0, 7, 1}};
  cube.closed = true;
  CutOptions options;
  options.box = Box{Vec3::Constant(-0.5), Vec3::Constant(0.5)};
  options.cells = 15;
  options.keep = Keep::kInside;
  auto result = cut({cube}, options);
  REQUIRE(result.ok());
  CHECK(result->check.valid());
  // The three ways without, then the one with crease capture.
  CHECK(result->stats.meshings == 4);
  REQUIRE(result->warnings.size() == 1);
  CHECK(result->warnings[0].find("without crease capture the mesh stayed INVALID; meshed again "
                                 "with crease capture at 35 degrees: worst scaled Jacobian 0.") ==
        0);
  // 1.5 % short, the cube 6 cells across.
  CHECK(mesh_volume(result->mesh) == Approx(0.064).epsilon(0.02));
}
