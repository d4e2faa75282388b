// Analytic cutting surfaces built in tests: exact shapes with known volumes.
#pragma once

#include "core/tri_surface.h"

namespace hexcut::test {

// Icosphere: an icosahedron subdivided `levels` times, outward, closed.
TriSurface icosphere(const Vec3& centre, double radius, int levels);
// Axis-aligned open square sheet {z = height} over [-half, half]^2 (x, y), normal +z.
TriSurface z_sheet(double height, double half, int divisions);
// Axis-aligned box [lo, hi], 12 outward triangles, closed.
TriSurface axis_box(const Vec3& lo, const Vec3& hi);
// The cube [-half, half]^3 turned off the grid axes, about x then z by Pythagorean angles
// (cosines 12/13 and 4/5: no libm in the input).
TriSurface turned_cube(double half);
// Both surfaces as one (no welding): what a soup of two parts looks like.
TriSurface merged(const TriSurface& a, const TriSurface& b);

}  // namespace hexcut::test
