#include "core/node_energy.h"

#include <cmath>

#include "core/frame_energy.h"

namespace hexcut {
namespace {

// Sign of each corner in the hex's principal axes x1, x2, x3 (the centre frame).
constexpr double kAxisSign[8][3] = {{-1, -1, -1}, {1, -1, -1}, {1, 1, -1}, {-1, 1, -1},
                                    {-1, -1, 1},  {1, -1, 1},  {1, 1, 1},  {-1, 1, 1}};

}  // namespace

void NodeStar::load(const HexMesh& mesh, const NodeHexes& node_hexes, int32_t node) {
  // Written in place: the smoother loads a star for every node it visits.
  hexes.resize(node_hexes.count(node));
  Hex* out = hexes.data();
  for (const int32_t* h = node_hexes.begin(node); h != node_hexes.end(node); ++h, ++out) {
    const int32_t* hex = mesh.hex(*h);
    for (int k = 0; k < 8; ++k) out->corners[k] = mesh.node(hex[k]);
    out->corner = local_corner(hex, node);
  }
}

namespace {

template <EnergyDerivatives kDerivatives>
NodeEnergy star_energy(NodeStar& star, const Vec3& x, double delta) {
  NodeEnergy out;
  // g: how the node enters the frame's columns.
  auto add = [&](const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& g) {
    const FrameEnergy e = frame_energy_impl<kDerivatives>(a, b, c, delta, g);
    out.value += e.value;
    out.min_det = std::min(out.min_det, e.det);
    if (kDerivatives != EnergyDerivatives::kNone) out.gradient += e.gradient;
    if (kDerivatives == EnergyDerivatives::kHessian) out.hessian += e.hessian;
  };
  for (NodeStar::Hex& hex : star.hexes) {
    HexCorners& p = hex.corners;
    const int k = hex.corner;
    p[k] = x;
    const int* n = kHexCornerNeighbors[k];
    add(p[n[0]] - x, p[n[1]] - x, p[n[2]] - x, Vec3(-1, -1, -1));
    for (int e = 0; e < 3; ++e) {
      const int* nm = kHexCornerNeighbors[n[e]];
      const Vec3 g(nm[0] == k, nm[1] == k, nm[2] == k);
      add(p[nm[0]] - p[n[e]], p[nm[1]] - p[n[e]], p[nm[2]] - p[n[e]], g);
    }
    const auto [x1, x2, x3] = hex_principal_axes(p);
    add(x1, x2, x3, Vec3(kAxisSign[k][0], kAxisSign[k][1], kAxisSign[k][2]));
  }
  return out;
}

}  // namespace

NodeEnergy node_energy(NodeStar& star, const Vec3& x, double delta, EnergyDerivatives derivatives) {
  switch (derivatives) {
    case EnergyDerivatives::kNone:
      return star_energy<EnergyDerivatives::kNone>(star, x, delta);
    case EnergyDerivatives::kGradient:
      return star_energy<EnergyDerivatives::kGradient>(star, x, delta);
    case EnergyDerivatives::kHessian:
      break;
  }
  return star_energy<EnergyDerivatives::kHessian>(star, x, delta);
}

bool solve_newton_step(const double h[3][3], const double g[3], int m, double s[3]) {
  double l[3][3] = {};
  for (int i = 0; i < m; ++i)
    for (int j = 0; j <= i; ++j) {
      double sum = h[i][j];
      for (int k = 0; k < j; ++k) sum -= l[i][k] * l[j][k];
      if (i == j) {
        if (!(sum > 0)) return false;
        l[i][i] = std::sqrt(sum);
      } else {
        l[i][j] = sum / l[j][j];
      }
    }
  double y[3];
  for (int i = 0; i < m; ++i) {
    double sum = -g[i];
    for (int k = 0; k < i; ++k) sum -= l[i][k] * y[k];
    y[i] = sum / l[i][i];
  }
  for (int i = m - 1; i >= 0; --i) {
    double sum = y[i];
    for (int k = i + 1; k < m; ++k) sum -= l[k][i] * s[k];
    s[i] = sum / l[i][i];
  }
  return true;
}

}  // namespace hexcut
