// Whether a triangle meets an axis-aligned box (the closed box: touching counts).
#pragma once

#include "core/vec.h"

namespace hexcut {

// Separating-axis test (Akenine-Moeller 2001): the box's three axes, the triangle's normal and
// the nine cross products of box axes and triangle edges. Exact for finite input up to the
// rounding of the projections, which errs towards "meets".
bool triangle_meets_box(const Vec3& a, const Vec3& b, const Vec3& c, const Box& box);

}  // namespace hexcut
