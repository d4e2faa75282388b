// Transcendental functions built only from IEEE-exact operations (+ - * / sqrt), so the native
// and WebAssembly builds compute the same bits: their libm's atan2, cbrt and cos differ in the
// last bit, which is enough to send the smoother down different paths.
#pragma once

#include "core/vec.h"

namespace hexcut {

// atan2(y, x), accurate to about 1e-15.
double portable_atan2(double y, double x);

// The angle between two vectors, in radians in [0, pi], from portable_atan2 (no acos: its
// last bit differs between libms, and it loses accuracy near 0 and pi).
double portable_angle(const Vec3& a, const Vec3& b);

// The cube root, correctly rounded (to nearest): the one double nearest the exact root, so the
// same in every build. ±0, ±infinity and NaN come back as they are.
double portable_cbrt(double x);

}  // namespace hexcut
