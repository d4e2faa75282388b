#include "core/tri_surface_components.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <string>
#include <utility>

#include "core/union_find.h"

namespace hexcut {
namespace {

// Calls visit(lo, hi, a, b) for each edge (vertex ids lo < hi) shared by triangles a and b.
template <class Visit>
void for_each_shared_edge(const TriSurface& surface, Visit visit) {
  struct Edge {
    int32_t lo, hi, triangle;
  };
  std::vector<Edge> edges;
  edges.reserve(3 * surface.triangles.size());
  for (int32_t t = 0; t < static_cast<int32_t>(surface.triangles.size()); ++t)
    for (int s = 0; s < 3; ++s) {
      const int32_t u = surface.triangles[t][s], v = surface.triangles[t][(s + 1) % 3];
      edges.push_back({std::min(u, v), std::max(u, v), t});
    }
  std::sort(edges.begin(), edges.end(), [](const Edge& a, const Edge& b) {
    return a.lo != b.lo ? a.lo < b.lo : (a.hi != b.hi ? a.hi < b.hi : a.triangle < b.triangle);
  });
  for (size_t i = 1; i < edges.size(); ++i)
    if (edges[i].lo == edges[i - 1].lo && edges[i].hi == edges[i - 1].hi)
      visit(edges[i].lo, edges[i].hi, edges[i - 1].triangle, edges[i].triangle);
}

// Labels 0..n-1 of the classes of triangles joined across the shared edges that `join(a, b)`
// accepts (a, b: the two triangles of the edge), numbered in order of first triangle.
template <class Join>
int32_t label_across_edges(const TriSurface& surface, Join join, std::vector<int32_t>& label) {
  const int32_t num_triangles = static_cast<int32_t>(surface.triangles.size());
  std::vector<int32_t> parent(num_triangles);
  std::iota(parent.begin(), parent.end(), 0);
  for_each_shared_edge(surface, [&](int32_t, int32_t, int32_t ta, int32_t tb) {
    if (!join(ta, tb)) return;
    const int32_t a = find_root(parent, tb), b = find_root(parent, ta);
    if (a != b) parent[std::max(a, b)] = std::min(a, b);
  });
  std::vector<int32_t> label_of_root(num_triangles, -1);
  label.assign(num_triangles, -1);
  int32_t count = 0;
  for (int32_t t = 0; t < num_triangles; ++t) {
    const int32_t root = find_root(parent, t);
    if (label_of_root[root] < 0) label_of_root[root] = count++;
    label[t] = label_of_root[root];
  }
  return count;
}

std::vector<Vec3> triangle_normals(const TriSurface& surface) {
  std::vector<Vec3> normal(surface.triangles.size());
  for (size_t t = 0; t < surface.triangles.size(); ++t) {
    const auto& tri = surface.triangles[t];
    const Vec3& a = surface.vertices[tri[0]];
    normal[t] = (surface.vertices[tri[1]] - a).cross(surface.vertices[tri[2]] - a).normalized();
  }
  return normal;
}

}  // namespace

std::vector<std::array<int32_t, 2>> boundary_edges(const TriSurface& surface) {
  std::vector<std::array<int32_t, 2>> edges;
  edges.reserve(3 * surface.triangles.size());
  for (const auto& t : surface.triangles)
    for (int s = 0; s < 3; ++s)
      edges.push_back({std::min(t[s], t[(s + 1) % 3]), std::max(t[s], t[(s + 1) % 3])});
  std::sort(edges.begin(), edges.end());
  std::vector<std::array<int32_t, 2>> boundary;
  for (size_t i = 0; i < edges.size();) {
    size_t j = i;
    while (j < edges.size() && edges[j] == edges[i]) ++j;
    if (j - i == 1) boundary.push_back(edges[i]);
    i = j;
  }
  return boundary;
}

bool is_closed_and_oriented(const TriSurface& surface) {
  // Directed edges sorted; each must appear once and its reverse once.
  std::vector<std::pair<int32_t, int32_t>> edges;
  edges.reserve(3 * surface.triangles.size());
  for (const auto& t : surface.triangles)
    for (int s = 0; s < 3; ++s) edges.emplace_back(t[s], t[(s + 1) % 3]);
  std::sort(edges.begin(), edges.end());
  if (std::adjacent_find(edges.begin(), edges.end()) != edges.end()) return false;
  for (const auto& [u, v] : edges)
    if (!std::binary_search(edges.begin(), edges.end(), std::make_pair(v, u))) return false;
  return !edges.empty();
}

std::vector<TriSurface> split_by_label(const TriSurface& surface, const std::vector<int32_t>& label,
                                       int32_t num_labels,
                                       std::vector<std::vector<int32_t>>* source_vertex) {
  // Triangles grouped by label, so one vertex map serves every piece in turn.
  const int32_t num_triangles = static_cast<int32_t>(surface.triangles.size());
  std::vector<int32_t> order(num_triangles);
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(),
                   [&](int32_t a, int32_t b) { return label[a] < label[b]; });
  std::vector<TriSurface> pieces(num_labels);
  if (source_vertex) source_vertex->assign(num_labels, {});
  std::vector<int32_t> new_index(surface.vertices.size(), -1);
  std::vector<int32_t> touched;
  int32_t current = -1;
  for (int32_t t : order) {
    const int32_t p = label[t];
    if (p != current) {
      for (int32_t v : touched) new_index[v] = -1;
      touched.clear();
      current = p;
      pieces[p].name = surface.name + "#" + std::to_string(p + 1);
    }
    TriSurface& piece = pieces[p];
    std::array<int32_t, 3> tri;
    for (int s = 0; s < 3; ++s) {
      const int32_t v = surface.triangles[t][s];
      if (new_index[v] < 0) {
        new_index[v] = static_cast<int32_t>(piece.vertices.size());
        piece.vertices.push_back(surface.vertices[v]);
        if (source_vertex) (*source_vertex)[p].push_back(v);
        touched.push_back(v);
      }
      tri[s] = new_index[v];
    }
    piece.triangles.push_back(tri);
  }
  for (TriSurface& piece : pieces) piece.closed = is_closed_and_oriented(piece);
  return pieces;
}

std::vector<TriSurface> split_components(const TriSurface& surface) {
  std::vector<int32_t> label;
  const int32_t count = label_across_edges(
      surface, [](int32_t, int32_t) { return true; }, label);
  if (count <= 1) return {surface};
  return split_by_label(surface, label, count);
}

int32_t crease_patches(const TriSurface& surface, double crease_degrees,
                       std::vector<int32_t>& patch_of_triangle) {
  if (crease_degrees >= 180) {  // no edge is sharper than a fold back
    patch_of_triangle.assign(surface.triangles.size(), 0);
    return 1;
  }
  const std::vector<Vec3> normal = triangle_normals(surface);
  const double min_cosine = std::cos(crease_degrees * M_PI / 180.0);
  return label_across_edges(
      surface, [&](int32_t a, int32_t b) { return normal[a].dot(normal[b]) >= min_cosine; },
      patch_of_triangle);
}

bool has_crease_in(const TriSurface& surface, const Box& box, double crease_degrees,
                   CreaseBend bend) {
  const std::vector<Vec3> normal = triangle_normals(surface);
  const double min_cosine = std::cos(crease_degrees * M_PI / 180.0);
  bool found = false;
  for_each_shared_edge(surface, [&](int32_t lo, int32_t hi, int32_t a, int32_t b) {
    if (found || normal[a].dot(normal[b]) >= min_cosine) return;
    const Vec3 mid = 0.5 * (surface.vertices[lo] + surface.vertices[hi]);
    if ((mid.array() <= box.lo.array()).any() || (mid.array() >= box.hi.array()).any()) return;
    // Convex where b's third vertex lies behind a's plane.
    int32_t far = surface.triangles[b][0];
    for (int32_t v : surface.triangles[b])
      if (v != lo && v != hi) far = v;
    const double height = normal[a].dot(surface.vertices[far] - surface.vertices[lo]);
    found = bend == CreaseBend::kConvex    ? height < 0
            : bend == CreaseBend::kConcave ? height > 0
                                           : height != 0;
  });
  return found;
}

}  // namespace hexcut
