// Distortion energy of one Jacobian frame J = [a b c] (the three edge vectors at a hex corner,
// or the hex's three principal axes), the objective of the Newton smoother.
//
// The energy is the inverse mean ratio cubed, |J|^6 / (27 det(J)^2) with |J| the Frobenius
// norm: 1 for a cube's frame, growing without bound as the frame flattens; the Verdict shape
// of a corner is its inverse cube root. Cubed so that no cube root is taken (libms differ in its
// last bit, and native and wasm must decide alike). With delta > 0 the determinant d is
// replaced by h(d) = (d + sqrt(d^2 + 4 delta^2)) / 2 > 0 (Escobar et al. 2003, "Simultaneous
// untangling and smoothing"), so the energy stays finite and smooth across inverted frames and
// minimising it untangles them.
#pragma once

#include <cmath>

#include "core/vec.h"

namespace hexcut {

struct FrameEnergy {
  double value = 0;             // +infinity for a frame with det <= 0 when delta is 0
  double det = 0;               // det(J), unregularised
  Vec3 gradient{0, 0, 0};       // d value / d x, for a node x entering column i of J as g[i] * x
  Mat3 hessian = Mat3::Zero();  // d^2 value / d x^2 (only where asked for)
};

enum class EnergyDerivatives { kNone, kGradient, kHessian };

// With F = |J|^2 and r = sqrt(d^2 + 4 delta^2): value = F^3 / (27 h^2) and
// d value / dJ = value * (6 J / F - 2 cof(J) / r), since dh/dd = h / r; contracted with g it
// is the derivative along the node: value * (6 u / F - 2 w / r) with u = J g, w = cof(J) g.
// The determinant is affine in the node (x enters each column at most linearly and
// x . (x cross y) = 0), so w is constant along it, and the second derivative is
// gradient gradient^T / value + value (6 |g|^2 / F I - 12 u u^T / F^2 + 2 d w w^T / r^3).
// Inline: the smoother evaluates it in its innermost loop.
template <EnergyDerivatives kDerivatives>
inline FrameEnergy frame_energy_impl(const Vec3& a, const Vec3& b, const Vec3& c, double delta,
                                     const Vec3& g) {
  FrameEnergy e;
  const Vec3 bc = b.cross(c);
  e.det = a.dot(bc);
  const double f = a.squaredNorm() + b.squaredNorm() + c.squaredNorm();
  // Without regularisation h = r = d (the square root of d^2 need not be taken).
  const double r = delta == 0 ? e.det : std::sqrt(e.det * e.det + 4 * delta * delta);
  const double h = delta == 0 ? e.det : 0.5 * (e.det + r);
  if (!(h > 0) || !(f > 0)) {
    e.value = INFINITY;
    return e;
  }
  e.value = f * f * f / (27 * h * h);
  if (kDerivatives == EnergyDerivatives::kNone) return e;
  const Vec3 u = g[0] * a + g[1] * b + g[2] * c;
  const Vec3 w = g[0] * bc + g[1] * c.cross(a) + g[2] * a.cross(b);
  e.gradient = e.value * ((6 / f) * u - (2 / r) * w);
  if (kDerivatives == EnergyDerivatives::kHessian)
    e.hessian = e.gradient * (e.gradient.transpose() / e.value) +
                e.value * ((6 * g.squaredNorm() / f) * Mat3::Identity() -
                           (12 / (f * f)) * u * u.transpose() +
                           (2 * e.det / (r * r * r)) * w * w.transpose());
  return e;
}

inline FrameEnergy frame_energy(const Vec3& a, const Vec3& b, const Vec3& c, double delta) {
  return frame_energy_impl<EnergyDerivatives::kNone>(a, b, c, delta, Vec3::Zero());
}

inline FrameEnergy frame_energy(const Vec3& a, const Vec3& b, const Vec3& c, double delta,
                                const Vec3& g,
                                EnergyDerivatives derivatives = EnergyDerivatives::kGradient) {
  return derivatives == EnergyDerivatives::kHessian
             ? frame_energy_impl<EnergyDerivatives::kHessian>(a, b, c, delta, g)
             : frame_energy_impl<EnergyDerivatives::kGradient>(a, b, c, delta, g);
}

}  // namespace hexcut
