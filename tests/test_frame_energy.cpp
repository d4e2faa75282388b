// The Newton smoother's objective: the frame energy (inverse mean ratio cubed) and its sum
// around a node with their gradients and Hessians, checked against hand values and finite
// differences; the patch ascent's frame quality gradient likewise.
#include <array>
#include <catch2/catch.hpp>
#include <cmath>

#include "core/frame_energy.h"
#include "core/grid.h"
#include "core/node_energy.h"
#include "core/smooth_quality.h"

using namespace hexcut;

namespace {

// Central differences of f(a', b', c') along each axis, the frame's columns moved as by a
// node entering them as g: the derivatives of f along the node.
template <typename F>
auto along_node(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& g, F f) {
  const double h = 1e-6;
  std::array<decltype(f(a, b, c)), 3> result;
  for (int d = 0; d < 3; ++d) {
    const Vec3 dx = h * Vec3::Unit(d);
    auto at = [&](double s) { return f(a + s * g[0] * dx, b + s * g[1] * dx, c + s * g[2] * dx); };
    result[d] = (at(1) - at(-1)) / (2 * h);
  }
  return result;
}

Vec3 numeric_gradient(const Vec3& a, const Vec3& b, const Vec3& c, double delta, const Vec3& g) {
  const auto d = along_node(a, b, c, g, [&](const Vec3& a2, const Vec3& b2, const Vec3& c2) {
    return frame_energy(a2, b2, c2, delta).value;
  });
  return Vec3(d[0], d[1], d[2]);
}

// Column j: the derivative of the exact gradient along axis j.
Mat3 numeric_hessian(const Vec3& a, const Vec3& b, const Vec3& c, double delta, const Vec3& g) {
  const auto d = along_node(a, b, c, g, [&](const Vec3& a2, const Vec3& b2, const Vec3& c2) {
    return Vec3(frame_energy(a2, b2, c2, delta, g).gradient);
  });
  Mat3 result;
  for (int j = 0; j < 3; ++j) result.col(j) = d[j];
  return result;
}

}  // namespace

TEST_CASE("frame energy: 1 for a cube's corner at any size, |J|^6 / (27 det^2) otherwise") {
  CHECK(frame_energy(Vec3(2, 0, 0), Vec3(0, 2, 0), Vec3(0, 0, 2), 0).value == Approx(1));
  // A 1 x 1 x 2 box corner: |J|^2 = 6, det = 2: 216 / 108 = 2.
  const FrameEnergy e = frame_energy(Vec3(1, 0, 0), Vec3(0, 1, 0), Vec3(0, 0, 2), 0);
  CHECK(e.value == Approx(2));
  CHECK(e.det == Approx(2));
  // Flat and inverted frames have no finite energy unless regularised.
  CHECK(std::isinf(frame_energy(Vec3(1, 0, 0), Vec3(0, 1, 0), Vec3(0, 0, -1), 0).value));
  const double regularised = frame_energy(Vec3(1, 0, 0), Vec3(0, 1, 0), Vec3(0, 0, -1), 0.1).value;
  // h(-1) = (-1 + sqrt(1 + 0.04)) / 2 = 0.0099...: 27 / (27 h^2).
  const double h = 0.5 * (-1 + std::sqrt(1.04));
  CHECK(regularised == Approx(1 / (h * h)));
}

TEST_CASE("frame energy: the gradient along a node agrees with finite differences") {
  const Vec3 a(1, 0.1, 0.2), b(0.3, 1.2, -0.1), c(0.1, 0.2, 0.9);
  for (double delta : {0.0, 0.3})
    for (const Vec3& g : {Vec3(1, 0, 0), Vec3(0, 1, 0), Vec3(0, 0, 1), Vec3(-1, -1, -1)}) {
      const Vec3 exact = frame_energy(a, b, c, delta, g).gradient;
      const Vec3 numeric = numeric_gradient(a, b, c, delta, g);
      for (int d = 0; d < 3; ++d) CHECK(exact[d] == Approx(numeric[d]).epsilon(1e-6));
    }
}

TEST_CASE("frame energy: the Hessian along a node agrees with finite differences") {
  // g: the node in one column, in two, and in all three with both signs (the own corner, the
  // centre frame).
  const Vec3 a(1, 0.1, 0.2), b(0.3, 1.2, -0.1), c(0.1, 0.2, 0.9);
  for (double delta : {0.0, 0.3})
    for (const Vec3& g : {Vec3(1, 0, 0), Vec3(0, 1, 1), Vec3(-1, -1, -1), Vec3(1, -1, 1)}) {
      const FrameEnergy e = frame_energy(a, b, c, delta, g, EnergyDerivatives::kHessian);
      const Mat3 numeric = numeric_hessian(a, b, c, delta, g);
      CHECK((e.hessian - numeric).norm() <= 1e-6 * numeric.norm());
      CHECK((e.hessian - e.hessian.transpose()).norm() <= 1e-12 * numeric.norm());
      // Asking for the Hessian leaves the value and the gradient as they are.
      const FrameEnergy plain = frame_energy(a, b, c, delta, g);
      CHECK(e.value == plain.value);
      CHECK(e.gradient == plain.gradient);
    }
  // A unit cube corner with the node at the origin (g = -1, -1, -1): the energy is at its
  // minimum along the node, the Hessian positive definite; by hand, u = -(1, 1, 1), w = -(1, 1, 1),
  // F = 3, d = r = 1: 1 * (6 * 3 / 3 I - 12 / 9 u u^T + 2 w w^T) = 6 I + (2/3) 1 1^T.
  const FrameEnergy cube = frame_energy(Vec3(1, 0, 0), Vec3(0, 1, 0), Vec3(0, 0, 1), 0,
                                        Vec3(-1, -1, -1), EnergyDerivatives::kHessian);
  CHECK(cube.gradient.norm() < 1e-12);
  const Mat3 expected = 6 * Mat3::Identity() + (2.0 / 3.0) * Mat3::Ones();
  CHECK((cube.hessian - expected).norm() < 1e-12);
}

TEST_CASE("node energy: 40 unit frames around an interior node of a cube grid, zero gradient") {
  const HexMesh mesh = make_grid_mesh(GridSpec{Box{Vec3(0, 0, 0), Vec3(2, 2, 2)}, 2, 2, 2});
  const NodeHexes node_hexes = build_node_hexes(mesh);
  const int32_t centre = 13;  // node (1, 1, 1)
  REQUIRE(mesh.node(centre).isApprox(Vec3(1, 1, 1)));
  NodeStar star;
  star.load(mesh, node_hexes, centre);
  REQUIRE(star.hexes.size() == 8);
  const NodeEnergy e = node_energy(star, mesh.node(centre), 0, EnergyDerivatives::kGradient);
  CHECK(e.value == Approx(8 * 5));
  CHECK(e.gradient.norm() < 1e-12);
  CHECK(e.min_det == Approx(1));
  // Moved off centre, the energy rises and its gradient matches finite differences.
  const Vec3 x(1.2, 0.9, 1.05);
  const NodeEnergy moved = node_energy(star, x, 0, EnergyDerivatives::kHessian);
  CHECK(moved.value > e.value);
  for (int d = 0; d < 3; ++d) {
    const double h = 1e-6;
    const double numeric =
        (node_energy(star, x + h * Vec3::Unit(d), 0, EnergyDerivatives::kNone).value -
         node_energy(star, x - h * Vec3::Unit(d), 0, EnergyDerivatives::kNone).value) /
        (2 * h);
    CHECK(moved.gradient[d] == Approx(numeric).epsilon(1e-6));
    const Vec3 column =
        (node_energy(star, x + h * Vec3::Unit(d), 0, EnergyDerivatives::kGradient).gradient -
         node_energy(star, x - h * Vec3::Unit(d), 0, EnergyDerivatives::kGradient).gradient) /
        (2 * h);
    CHECK((moved.hessian.col(d) - column).norm() <= 1e-6 * moved.hessian.norm());
  }
}

TEST_CASE("Newton step: solves H s = -g for positive definite H, refuses an indefinite one") {
  const double h[3][3] = {{4, 1, 0}, {1, 3, 1}, {0, 1, 2}};
  const double g[3] = {1, 2, 3};
  double s[3];
  REQUIRE(solve_newton_step(h, g, 3, s));
  for (int i = 0; i < 3; ++i)
    CHECK(h[i][0] * s[0] + h[i][1] * s[1] + h[i][2] * s[2] == Approx(-g[i]));
  double s2[3];
  REQUIRE(solve_newton_step(h, g, 2, s2));  // the leading 2 x 2 block only
  CHECK(4 * s2[0] + 1 * s2[1] == Approx(-1));
  CHECK(1 * s2[0] + 3 * s2[1] == Approx(-2));
  const double indefinite[3][3] = {{1, 2, 0}, {2, 1, 0}, {0, 0, 1}};
  CHECK_FALSE(solve_newton_step(indefinite, g, 3, s));
}

TEST_CASE("frame quality gradient: the value of frame_quality, derivatives by finite differences") {
  // A sheared frame (sj^3 = 0.894^3 below shape^3 = 0.923^3), a stretched box corner (shape^3
  // below sj^3 = 1), and the stretched box without the shape term (the centre frame).
  struct Frame {
    Vec3 a, b, c;
    bool with_shape;
  };
  const Frame frames[] = {{Vec3(1, 0, 0), Vec3(0.5, 1, 0), Vec3(0, 0, 1), true},
                          {Vec3(1, 0, 0), Vec3(0, 1, 0), Vec3(0, 0, 2), true},
                          {Vec3(1, 0, 0), Vec3(0, 1, 0), Vec3(0, 0, 2), false}};
  const double expected[] = {std::pow(1 / std::sqrt(1.25), 3), 27.0 * 4 / (6 * 6 * 6), 1.0};
  for (int f = 0; f < 3; ++f) {
    const Frame& fr = frames[f];
    Vec3 gradient[3];
    const double value = frame_quality_gradient(fr.a, fr.b, fr.c, fr.with_shape, gradient);
    CHECK(value == Approx(expected[f]).epsilon(1e-12));
    CHECK(value == Approx(frame_quality(fr.a, fr.b, fr.c, fr.with_shape)).epsilon(1e-14));
    const double h = 1e-6;
    for (int edge = 0; edge < 3; ++edge)
      for (int d = 0; d < 3; ++d) {
        auto at = [&](double s) {
          Vec3 e[3] = {fr.a, fr.b, fr.c};
          e[edge][d] += s * h;
          return frame_quality(e[0], e[1], e[2], fr.with_shape);
        };
        CHECK(gradient[edge][d] == Approx((at(1) - at(-1)) / (2 * h)).margin(1e-7));
      }
  }
}
