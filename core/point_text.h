// Numbers and points as the messages print them: six significant digits.
#pragma once

#include <cstdio>
#include <string>

#include "core/vec.h"

namespace hexcut {

inline std::string number_text(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%.6g", v);
  return text;
}

inline std::string point_text(const Vec3& p) {
  return "(" + number_text(p.x()) + ", " + number_text(p.y()) + ", " + number_text(p.z()) + ")";
}

}  // namespace hexcut
