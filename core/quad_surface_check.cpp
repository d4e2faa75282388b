#include "core/quad_surface_check.h"

#include <algorithm>
#include <numeric>

#include "core/node_set_groups.h"
#include "core/union_find.h"

namespace hexcut {

QuadSurfaceDefects quad_surface_defects(const std::vector<int32_t>& quads,
                                        const std::vector<int32_t>& patch, int32_t num_nodes) {
  const int64_t num_quads = static_cast<int64_t>(quads.size() / 4);
  auto patch_of = [&](int64_t q) { return patch.empty() ? 0 : patch[q]; };
  QuadSurfaceDefects out;

  // Edges: item = 4 * quad + k is the edge from corner k to corner k+1.
  auto edge_key = [&](int32_t item, std::array<int32_t, 2>& ids, int32_t& tag) {
    const int32_t q = item / 4, k = item % 4;
    ids = {quads[4 * q + k], quads[4 * q + (k + 1) % 4]};
    tag = patch_of(q);
    return true;
  };
  group_by_node_set<2>(num_nodes, 4 * num_quads, edge_key,
                       [&](const KeyedItem<2>* first, const KeyedItem<2>* last) {
                         if (last - first == 1) out.open_edges.push_back(first->ids);
                         if (last - first > 2) out.nonmanifold_edges.push_back(first->ids);
                       });

  // Fans: the corners (quad, k) at a vertex are joined when their quads share an edge at it,
  // i.e. the same other endpoint in the same patch; more than one component per patch is a
  // non-manifold vertex.
  std::vector<int32_t> offsets, corners;
  bucket_sort(
      num_nodes, 4 * num_quads, [&](int64_t item) { return quads[item]; }, offsets, corners);
  struct Spoke {
    int32_t patch, other, corner;
    bool operator<(const Spoke& o) const {
      return patch != o.patch   ? patch < o.patch
             : other != o.other ? other < o.other
                                : corner < o.corner;
    }
  };
  std::vector<Spoke> spokes;  // reused across vertices
  std::vector<int32_t> parent;
  std::vector<std::pair<int32_t, int32_t>> fans;  // (patch, root)
  for (int32_t v = 0; v < num_nodes; ++v) {
    const int32_t n = offsets[v + 1] - offsets[v];
    if (n < 2) continue;
    spokes.clear();
    for (int32_t i = 0; i < n; ++i) {
      const int32_t item = corners[offsets[v] + i], q = item / 4, k = item % 4;
      spokes.push_back({patch_of(q), quads[4 * q + (k + 1) % 4], i});
      spokes.push_back({patch_of(q), quads[4 * q + (k + 3) % 4], i});
    }
    std::sort(spokes.begin(), spokes.end());
    parent.resize(n);
    std::iota(parent.begin(), parent.end(), 0);
    for (size_t s = 1; s < spokes.size(); ++s) {
      if (spokes[s].patch == spokes[s - 1].patch && spokes[s].other == spokes[s - 1].other) {
        parent[find_root(parent, spokes[s].corner)] = find_root(parent, spokes[s - 1].corner);
      }
    }
    fans.clear();
    for (const Spoke& s : spokes) fans.push_back({s.patch, find_root(parent, s.corner)});
    std::sort(fans.begin(), fans.end());
    fans.erase(std::unique(fans.begin(), fans.end()), fans.end());
    for (size_t f = 1; f < fans.size(); ++f) {
      if (fans[f].first == fans[f - 1].first) {
        out.nonmanifold_vertices.push_back(v);
        break;
      }
    }
  }
  return out;
}

}  // namespace hexcut
