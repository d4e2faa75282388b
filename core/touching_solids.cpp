#include "core/touching_solids.h"

#include <algorithm>
#include <array>
#include <numeric>
#include <utility>

#include "core/surface_repair.h"
#include "core/union_find.h"

namespace hexcut {
namespace {

// A triangle by the positions of its corners, in ascending order: the same for a triangle and
// its reverse.
using CornerKey = std::array<double, 9>;

CornerKey corner_key(const TriSurface& s, const std::array<int32_t, 3>& t) {
  std::array<std::array<double, 3>, 3> corners;
  for (int k = 0; k < 3; ++k) {
    const Vec3& p = s.vertices[t[k]];
    corners[k] = {p.x() + 0.0, p.y() + 0.0, p.z() + 0.0};  // -0.0 is 0.0
  }
  std::sort(corners.begin(), corners.end());
  CornerKey key;
  for (int k = 0; k < 9; ++k) key[k] = corners[k / 3][k % 3];
  return key;
}

}  // namespace

void merge_touching_solids(std::vector<TriSurface>& cutters, std::vector<int32_t>& source,
                           std::vector<std::string>& warnings) {
  const int32_t n = static_cast<int32_t>(cutters.size());
  const auto closed = [](const TriSurface& c) { return c.closed; };
  if (std::count_if(cutters.begin(), cutters.end(), closed) < 2) return;
  std::vector<std::pair<CornerKey, int32_t>> keys;  // per triangle of a closed cutter
  for (int32_t c = 0; c < n; ++c)
    if (cutters[c].closed)
      for (const auto& t : cutters[c].triangles) keys.emplace_back(corner_key(cutters[c], t), c);
  std::sort(keys.begin(), keys.end());
  std::vector<int32_t> parent(n);
  std::iota(parent.begin(), parent.end(), 0);
  bool any = false;
  for (size_t i = 1; i < keys.size(); ++i)
    if (keys[i].first == keys[i - 1].first && keys[i].second != keys[i - 1].second) {
      parent[find_root(parent, keys[i].second)] = find_root(parent, keys[i - 1].second);
      any = true;
    }
  if (!any) return;

  std::vector<std::vector<int32_t>> groups(n);
  for (int32_t c = 0; c < n; ++c) groups[find_root(parent, c)].push_back(c);
  std::vector<TriSurface> merged;
  std::vector<int32_t> merged_source;
  for (int32_t c = 0; c < n; ++c) {
    const std::vector<int32_t>& group = groups[find_root(parent, c)];
    if (group.size() > 1 && group[0] != c) continue;  // merged into the group's first
    if (group.size() > 1) {
      RawSurface raw{cutters[c].name, {}, {}};
      for (int32_t g : group) append_surface(cutters[g], raw.positions, raw.triangles);
      CheckedSurface solid = repair_surface(raw);
      if (solid.report.closed) {
        std::string names;
        for (int32_t g : group) names += (names.empty() ? "'" : ", '") + cutters[g].name + "'";
        warnings.push_back("cutters " + names + " touch along faces they share (" +
                           std::to_string(solid.report.internal_dropped) +
                           " triangles): cut as one solid, their union");
        merged.push_back(std::move(solid.surface));
        merged_source.push_back(source[c]);
        continue;
      }
      for (int32_t g : group) {  // not one closed surface: as they were
        merged.push_back(std::move(cutters[g]));
        merged_source.push_back(source[g]);
      }
      continue;
    }
    merged.push_back(std::move(cutters[c]));
    merged_source.push_back(source[c]);
  }
  cutters = std::move(merged);
  source = std::move(merged_source);
}

}  // namespace hexcut
