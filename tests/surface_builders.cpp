#include "tests/surface_builders.h"

#include <cmath>
#include <map>
#include <utility>

namespace hexcut::test {

TriSurface icosphere(const Vec3& centre, double radius, int levels) {
  const double t = (1.0 + std::sqrt(5.0)) / 2.0;
  std::vector<Vec3> v = {{-1, t, 0},  {1, t, 0},  {-1, -t, 0}, {1, -t, 0}, {0, -1, t},  {0, 1, t},
                         {0, -1, -t}, {0, 1, -t}, {t, 0, -1},  {t, 0, 1},  {-t, 0, -1}, {-t, 0, 1}};
  std::vector<std::array<int32_t, 3>> f = {
      {0, 11, 5},  {0, 5, 1},  {0, 1, 7},  {0, 7, 10}, {0, 10, 11}, {1, 5, 9}, {5, 11, 4},
      {11, 10, 2}, {10, 7, 6}, {7, 1, 8},  {3, 9, 4},  {3, 4, 2},   {3, 2, 6}, {3, 6, 8},
      {3, 8, 9},   {4, 9, 5},  {2, 4, 11}, {6, 2, 10}, {8, 6, 7},   {9, 8, 1}};
  for (Vec3& p : v) p.normalize();
  for (int level = 0; level < levels; ++level) {
    std::map<std::pair<int32_t, int32_t>, int32_t> middle;
    auto mid = [&](int32_t a, int32_t b) {
      const auto key = std::minmax(a, b);
      auto it = middle.find(key);
      if (it != middle.end()) return it->second;
      v.push_back((v[a] + v[b]).normalized());
      return middle[key] = static_cast<int32_t>(v.size() - 1);
    };
    std::vector<std::array<int32_t, 3>> next;
    for (const auto& tri : f) {
      const int32_t a = mid(tri[0], tri[1]), b = mid(tri[1], tri[2]), c = mid(tri[2], tri[0]);
      next.push_back({tri[0], a, c});
      next.push_back({tri[1], b, a});
      next.push_back({tri[2], c, b});
      next.push_back({a, b, c});
    }
    f.swap(next);
  }
  TriSurface s;
  s.name = "icosphere";
  for (const Vec3& p : v) s.vertices.push_back(centre + radius * p);
  s.triangles = f;
  s.closed = true;
  return s;
}

TriSurface z_sheet(double height, double half, int divisions) {
  TriSurface s;
  s.name = "z_sheet";
  const int n = divisions;
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i)
      s.vertices.emplace_back(-half + 2 * half * i / n, -half + 2 * half * j / n, height);
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const int32_t a = j * (n + 1) + i, b = a + 1, c = a + n + 2, d = a + n + 1;
      s.triangles.push_back({a, b, c});
      s.triangles.push_back({a, c, d});
    }
  return s;
}

TriSurface axis_box(const Vec3& lo, const Vec3& hi) {
  TriSurface s;
  s.name = "axis_box";
  for (int k = 0; k < 8; ++k)
    s.vertices.emplace_back(k & 1 ? hi.x() : lo.x(), k & 2 ? hi.y() : lo.y(),
                            k & 4 ? hi.z() : lo.z());
  // Two triangles per face, counter-clockwise seen from outside.
  s.triangles = {{0, 2, 1}, {1, 2, 3}, {4, 5, 6}, {5, 7, 6}, {0, 1, 4}, {1, 5, 4},
                 {2, 6, 3}, {3, 6, 7}, {0, 4, 2}, {2, 4, 6}, {1, 3, 5}, {3, 7, 5}};
  s.closed = true;
  return s;
}

TriSurface turned_cube(double half) {
  TriSurface cube = axis_box(Vec3::Constant(-half), Vec3::Constant(half));
  Eigen::Matrix3d about_z, about_x;
  about_z << 0.8, -0.6, 0, 0.6, 0.8, 0, 0, 0, 1;
  about_x << 1, 0, 0, 0, 12.0 / 13, -5.0 / 13, 0, 5.0 / 13, 12.0 / 13;
  for (Vec3& v : cube.vertices) v = about_z * (about_x * v);
  return cube;
}

TriSurface merged(const TriSurface& a, const TriSurface& b) {
  TriSurface s = a;
  append_surface(b, s.vertices, s.triangles);
  return s;
}

}  // namespace hexcut::test
