#include "core/cavities.h"

#include <algorithm>
#include <utility>

#include "core/surface_query.h"

namespace hexcut {

double signed_volume(const std::vector<Vec3>& vertices,
                     const std::vector<std::array<int32_t, 3>>& triangles) {
  if (vertices.empty()) return 0;
  // Tets from the box centre rather than the origin: the same volume for a closed surface,
  // with less cancellation when the surface lies far from the origin.
  const Box box = bounds_of(vertices);
  const Vec3 c = 0.5 * (box.lo + box.hi);
  double volume = 0;
  for (const auto& t : triangles) {
    const Vec3 a = vertices[t[0]] - c, b = vertices[t[1]] - c, d = vertices[t[2]] - c;
    volume += a.dot(b.cross(d));
  }
  return volume / 6;
}

std::vector<SurfaceWinding> surface_windings(const std::vector<const TriSurface*>& surfaces) {
  const size_t n = surfaces.size();
  std::vector<double> volume(n, 0);
  std::vector<Box> box(n);
  for (size_t i = 0; i < n; ++i) {
    const TriSurface& s = *surfaces[i];
    if (!s.closed || s.vertices.empty()) continue;
    volume[i] = signed_volume(s.vertices, s.triangles);
    box[i] = bounds_of(s.vertices);
  }
  std::vector<SurfaceWinding> windings(n);
  for (size_t i = 0; i < n; ++i) {
    if (!(volume[i] < 0)) continue;
    SurfaceWinding& w = windings[i];
    w.inward = true;
    const Vec3& probe = surfaces[i]->vertices[0];
    for (size_t j = 0; j < n; ++j) {
      if (!(volume[j] > 0) || !(box[j].contains(box[i].lo) && box[j].contains(box[i].hi))) continue;
      if (w.host >= 0 && volume[j] >= volume[w.host]) continue;  // not the innermost
      if (winding_number(*surfaces[j], probe) > 0.5) w.host = static_cast<int32_t>(j);
    }
  }
  return windings;
}

void merge_cavities(std::vector<TriSurface>& cutters, std::vector<int32_t>& source,
                    std::vector<std::string>& warnings) {
  std::vector<const TriSurface*> all;
  for (const TriSurface& c : cutters) all.push_back(&c);
  const std::vector<SurfaceWinding> windings = surface_windings(all);
  for (size_t i = 0; i < cutters.size(); ++i) {
    const SurfaceWinding& w = windings[i];
    if (w.inward && w.host >= 0) {
      TriSurface& host = cutters[w.host];
      append_surface(cutters[i], host.vertices, host.triangles);
      continue;
    }
    if (w.inward) {
      reverse_winding(cutters[i].triangles);
      warnings.push_back("cutter '" + cutters[i].name +
                         "': a closed piece wound inward inside no other closed cutter; turned "
                         "outward");
    }
  }
  std::vector<TriSurface> merged;
  std::vector<int32_t> merged_source;
  for (size_t i = 0; i < cutters.size(); ++i) {
    if (windings[i].inward && windings[i].host >= 0) continue;
    merged.push_back(std::move(cutters[i]));
    merged_source.push_back(source[i]);
  }
  cutters = std::move(merged);
  source = std::move(merged_source);
}

}  // namespace hexcut
