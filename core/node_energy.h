// The frame energy of a hex mesh around one node, for the Newton smoother: the sum of
// frame_energy over the frames of the node's hexes that the node enters (its own corner, the
// corners of its three edge neighbours in the hex, and the hex's centre frame), with the node
// moved to a trial position.
#pragma once

#include <cstdint>
#include <vector>

#include "core/frame_energy.h"
#include "core/hex_mesh.h"
#include "core/mesh_topology.h"
#include "core/vec.h"

namespace hexcut {

struct NodeEnergy {
  double value = 0;
  double min_det = INFINITY;    // smallest unregularised determinant of those frames
  Vec3 gradient{0, 0, 0};       // of value, with respect to the node's position
  Mat3 hessian = Mat3::Zero();  // likewise, where asked for
};

// The hexes around a node, copied once for the many trial positions of the node: each trial
// puts the node into the copies (at `corner`), which therefore hold its last trial position.
struct NodeStar {
  struct Hex {
    HexCorners corners;
    int corner;  // the node's position among them
  };
  std::vector<Hex> hexes;
  void load(const HexMesh& mesh, const NodeHexes& node_hexes, int32_t node);
};

// Moves the node to x in the star.
NodeEnergy node_energy(NodeStar& star, const Vec3& x, double delta, EnergyDerivatives derivatives);

// Solves H s = -g for a symmetric positive definite H of size m <= 3 (Cholesky); false when H
// is not positive definite.
bool solve_newton_step(const double h[3][3], const double g[3], int m, double s[3]);

}  // namespace hexcut
