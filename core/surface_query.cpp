#include "core/surface_query.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

#include "core/portable_math.h"

namespace hexcut {
namespace {

constexpr int kLeafSize = 4;

// Written out (summed as Eigen's squaredNorm sums three terms, d0 + (d1 + d2)) so that the
// compiler inlines it in the traversal.
double box_distance_squared(const Box& box, const Vec3& p) {
  double d[3];
  for (int i = 0; i < 3; ++i) d[i] = std::max(std::max(box.lo[i] - p[i], p[i] - box.hi[i]), 0.0);
  return d[0] * d[0] + (d[1] * d[1] + d[2] * d[2]);
}

double corner_angle(const Vec3& at, const Vec3& u, const Vec3& v) {
  return portable_angle(u - at, v - at);
}

}  // namespace

SurfaceQuery::SurfaceQuery(const TriSurface& surface) : surface_(&surface) {
  build_pseudonormals();
  build_bvh();
}

void SurfaceQuery::build_pseudonormals() {
  const auto& verts = surface_->vertices;
  const auto& tris = surface_->triangles;
  face_normals_.resize(tris.size());
  vertex_normals_.assign(verts.size(), Vec3::Zero());
  for (size_t t = 0; t < tris.size(); ++t) {
    const Vec3 &a = verts[tris[t][0]], &b = verts[tris[t][1]], &c = verts[tris[t][2]];
    Vec3 n = (b - a).cross(c - a);
    const double len = n.norm();
    face_normals_[t] = len > 0 ? Vec3(n / len) : Vec3::Zero();
    vertex_normals_[tris[t][0]] += corner_angle(a, b, c) * face_normals_[t];
    vertex_normals_[tris[t][1]] += corner_angle(b, c, a) * face_normals_[t];
    vertex_normals_[tris[t][2]] += corner_angle(c, a, b) * face_normals_[t];
  }
  for (Vec3& n : vertex_normals_) n.normalize();

  // Edges: sort the 3T directed half-edges by their undirected key.
  struct HalfEdge {
    int32_t lo, hi, triangle, slot;
  };
  std::vector<HalfEdge> half(3 * tris.size());
  for (size_t t = 0; t < tris.size(); ++t)
    for (int s = 0; s < 3; ++s) {
      const int32_t u = tris[t][s], v = tris[t][(s + 1) % 3];
      half[3 * t + s] = {std::min(u, v), std::max(u, v), static_cast<int32_t>(t), s};
    }
  std::sort(half.begin(), half.end(), [](const HalfEdge& x, const HalfEdge& y) {
    return x.lo != y.lo ? x.lo < y.lo : x.hi < y.hi;
  });
  triangle_edges_.resize(tris.size());
  edge_normals_.clear();
  for (size_t i = 0; i < half.size();) {
    size_t j = i;
    Vec3 n = Vec3::Zero();
    while (j < half.size() && half[j].lo == half[i].lo && half[j].hi == half[i].hi) {
      n += face_normals_[half[j].triangle];
      triangle_edges_[half[j].triangle][half[j].slot] = static_cast<int32_t>(edge_normals_.size());
      ++j;
    }
    edge_normals_.push_back(n.normalized());
    i = j;
  }
}

void SurfaceQuery::build_bvh() {
  const auto& verts = surface_->vertices;
  const auto& tris = surface_->triangles;
  const int32_t n = static_cast<int32_t>(tris.size());
  order_.resize(n);
  std::iota(order_.begin(), order_.end(), 0);
  std::vector<Vec3> centroid(n);
  std::vector<Box> tri_box(n);
  for (int32_t t = 0; t < n; ++t) {
    const Vec3 &a = verts[tris[t][0]], &b = verts[tris[t][1]], &c = verts[tris[t][2]];
    centroid[t] = (a + b + c) / 3.0;
    tri_box[t] = {a.cwiseMin(b).cwiseMin(c), a.cwiseMax(b).cwiseMax(c)};
  }
  nodes_.clear();
  if (n == 0) return;
  nodes_.reserve(2 * (n / kLeafSize + 1));
  struct Task {
    int32_t node, begin, end;
  };
  std::vector<Task> stack;
  nodes_.push_back({});
  stack.push_back({0, 0, n});
  while (!stack.empty()) {
    const Task task = stack.back();
    stack.pop_back();
    Box box{tri_box[order_[task.begin]].lo, tri_box[order_[task.begin]].hi};
    Box cbox{centroid[order_[task.begin]], centroid[order_[task.begin]]};
    for (int32_t i = task.begin; i < task.end; ++i) {
      const int32_t t = order_[i];
      box.lo = box.lo.cwiseMin(tri_box[t].lo);
      box.hi = box.hi.cwiseMax(tri_box[t].hi);
      cbox.lo = cbox.lo.cwiseMin(centroid[t]);
      cbox.hi = cbox.hi.cwiseMax(centroid[t]);
    }
    nodes_[task.node].box = box;
    if (task.end - task.begin <= kLeafSize) {
      // In index order, so that equally near triangles are met in the same order everywhere.
      std::sort(order_.begin() + task.begin, order_.begin() + task.end);
      nodes_[task.node].first = task.begin;
      nodes_[task.node].count = task.end - task.begin;
      continue;
    }
    int axis = 0;
    cbox.size().maxCoeff(&axis);
    const int32_t mid = (task.begin + task.end) / 2;
    // Ties broken by index: libstdc++ and libc++ (native and wasm) then split alike.
    std::nth_element(order_.begin() + task.begin, order_.begin() + mid, order_.begin() + task.end,
                     [&](int32_t x, int32_t y) {
                       return centroid[x][axis] < centroid[y][axis] ||
                              (centroid[x][axis] == centroid[y][axis] && x < y);
                     });
    const int32_t left = static_cast<int32_t>(nodes_.size());
    nodes_.push_back({});
    nodes_.push_back({});
    nodes_[task.node].first = left;
    nodes_[task.node].count = 0;
    stack.push_back({left, task.begin, mid});
    stack.push_back({left + 1, mid, task.end});
  }
}

Vec3 SurfaceQuery::feature_normal(int32_t triangle, TriFeature feature) const {
  if (const int v = feature_vertex(feature); v >= 0)
    return vertex_normals_[surface_->triangles[triangle][v]];
  if (const int e = feature_edge(feature); e >= 0)
    return edge_normals_[triangle_edges_[triangle][e]];
  return face_normals_[triangle];
}

SurfacePoint SurfaceQuery::closest_on_triangle(const Vec3& p, int32_t triangle) const {
  const auto& verts = surface_->vertices;
  const auto& tri = surface_->triangles[triangle];
  const TriClosest c = closest_point_on_triangle(p, verts[tri[0]], verts[tri[1]], verts[tri[2]]);
  SurfacePoint sp;
  sp.point = c.point;
  sp.feature = c.feature;
  sp.triangle = triangle;
  sp.distance = (p - c.point).norm();
  sp.normal = feature_normal(triangle, c.feature);
  return sp;
}

SurfacePoint SurfaceQuery::closest(const Vec3& p) const {
  if (nodes_.empty()) {
    SurfacePoint none;
    none.point = none.normal = Vec3::Zero();
    none.distance = std::numeric_limits<double>::infinity();
    return none;
  }
  double best_d2 = std::numeric_limits<double>::infinity();
  int32_t best_tri = -1;
  const auto& verts = surface_->vertices;
  // Nodes to visit with the squared distance to their box, computed once when pushed.
  struct Pending {
    int32_t node;
    double d2;
  };
  Pending stack[128];
  int top = 0;
  stack[top++] = {0, box_distance_squared(nodes_[0].box, p)};
  while (top > 0) {
    const Pending pending = stack[--top];
    if (pending.d2 >= best_d2) continue;
    const BvhNode& node = nodes_[pending.node];
    if (node.count > 0) {
      for (int32_t i = node.first; i < node.first + node.count; ++i) {
        const int32_t t = order_[i];
        const auto& tri = surface_->triangles[t];
        const TriClosest c =
            closest_point_on_triangle(p, verts[tri[0]], verts[tri[1]], verts[tri[2]]);
        const double d2 = (p - c.point).squaredNorm();
        if (d2 < best_d2) {
          best_d2 = d2;
          best_tri = t;
        }
      }
      continue;
    }
    // Visit the nearer child first: push it last.
    const int32_t l = node.first, r = node.first + 1;
    const double dl = box_distance_squared(nodes_[l].box, p);
    const double dr = box_distance_squared(nodes_[r].box, p);
    if (top + 2 > 128) continue;  // depth is O(log n); never reached for int32 sizes
    if (dl < dr) {
      stack[top++] = {r, dr};
      stack[top++] = {l, dl};
    } else {
      stack[top++] = {l, dl};
      stack[top++] = {r, dr};
    }
  }
  return closest_on_triangle(p, best_tri);
}

double winding_number(const TriSurface& surface, const Vec3& p) {
  // Van Oosterom & Strackee's solid angle of each triangle.
  const auto& verts = surface.vertices;
  double total = 0;
  for (const auto& tri : surface.triangles) {
    const Vec3 a = verts[tri[0]] - p, b = verts[tri[1]] - p, c = verts[tri[2]] - p;
    const double la = a.norm(), lb = b.norm(), lc = c.norm();
    const double numer = a.dot(b.cross(c));
    const double denom = la * lb * lc + a.dot(b) * lc + b.dot(c) * la + c.dot(a) * lb;
    total += 2.0 * portable_atan2(numer, denom);
  }
  return total / (4.0 * M_PI);
}

}  // namespace hexcut
