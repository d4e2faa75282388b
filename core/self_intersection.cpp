#include "core/self_intersection.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <utility>

namespace hexcut {
namespace {

using Triangle = std::array<int32_t, 3>;

// Geometry of one surface with the contact tolerance.
struct Geometry {
  const std::vector<Vec3>& v;
  double tol;
};

// Signed distance of w from the line u->v inside the plane of unit normal n.
double side(const Vec3& u, const Vec3& v, const Vec3& w, const Vec3& n) {
  const Vec3 d = v - u;
  const double len = d.norm();
  return len > 0 ? d.cross(w - u).dot(n) / len : 0.0;
}

bool in_triangle(const Vec3& x, const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& n,
                 double tol) {
  return side(a, b, x, n) >= -tol && side(b, c, x, n) >= -tol && side(c, a, x, n) >= -tol;
}

// Segments pq and ab in the plane of unit normal n meet (collinear overlaps included).
bool segments_meet(const Vec3& p, const Vec3& q, const Vec3& a, const Vec3& b, const Vec3& n,
                   double tol) {
  const double sa = side(p, q, a, n), sb = side(p, q, b, n);
  if ((sa > tol && sb > tol) || (sa < -tol && sb < -tol)) return false;
  const double sp = side(a, b, p, n), sq = side(a, b, q, n);
  if ((sp > tol && sq > tol) || (sp < -tol && sq < -tol)) return false;
  if (std::abs(sa) > tol || std::abs(sb) > tol || std::abs(sp) > tol || std::abs(sq) > tol)
    return true;
  // Collinear: the intervals along pq overlap.
  const Vec3 d = (q - p).normalized();
  const double ta = d.dot(a - p), tb = d.dot(b - p), len = d.dot(q - p);
  return std::max(ta, tb) >= -tol && std::min(ta, tb) <= len + tol;
}

// Segment pq meets triangle abc (closed, within tol).
bool segment_meets_triangle(const Vec3& p, const Vec3& q, const Vec3& a, const Vec3& b,
                            const Vec3& c, double tol) {
  const Vec3 n = (b - a).cross(c - a).normalized();
  const double dp = n.dot(p - a), dq = n.dot(q - a);
  if ((dp > tol && dq > tol) || (dp < -tol && dq < -tol)) return false;
  const bool p_on = std::abs(dp) <= tol, q_on = std::abs(dq) <= tol;
  if (p_on && q_on) {
    return in_triangle(p, a, b, c, n, tol) || in_triangle(q, a, b, c, n, tol) ||
           segments_meet(p, q, a, b, n, tol) || segments_meet(p, q, b, c, n, tol) ||
           segments_meet(p, q, c, a, n, tol);
  }
  const double t = p_on ? 0.0 : q_on ? 1.0 : dp / (dp - dq);
  return in_triangle(p + t * (q - p), a, b, c, n, tol);
}

// Some edge of triangle s meets triangle t.
bool edge_meets(const Geometry& g, const Triangle& s, const Triangle& t) {
  for (int e = 0; e < 3; ++e)
    if (segment_meets_triangle(g.v[s[e]], g.v[s[(e + 1) % 3]], g.v[t[0]], g.v[t[1]], g.v[t[2]],
                               g.tol))
      return true;
  return false;
}

// The slot of vertex id in t, or -1.
int slot_of(const Triangle& t, int32_t id) {
  for (int k = 0; k < 3; ++k)
    if (t[k] == id) return k;
  return -1;
}

bool triangles_meet(const Geometry& g, const Triangle& s, const Triangle& t) {
  int shared = 0, s_slot = -1, t_slot = -1;
  for (int k = 0; k < 3; ++k) {
    const int j = slot_of(t, s[k]);
    if (j < 0) continue;
    ++shared;
    s_slot = k;
    t_slot = j;
  }
  if (shared == 3) return true;  // the same triangle twice
  if (shared == 0) return edge_meets(g, s, t) || edge_meets(g, t, s);
  if (shared == 1) {
    // Beyond the shared vertex they meet iff the edge opposite it in one meets the other.
    const Vec3 &p = g.v[s[(s_slot + 1) % 3]], &q = g.v[s[(s_slot + 2) % 3]];
    const Vec3 &a = g.v[t[(t_slot + 1) % 3]], &b = g.v[t[(t_slot + 2) % 3]];
    return segment_meets_triangle(p, q, g.v[t[0]], g.v[t[1]], g.v[t[2]], g.tol) ||
           segment_meets_triangle(a, b, g.v[s[0]], g.v[s[1]], g.v[s[2]], g.tol);
  }
  // A shared edge: folded when the far vertices lie in one plane on the same side of it.
  int32_t far_s = -1, far_t = -1;
  for (int32_t id : s)
    if (slot_of(t, id) < 0) far_s = id;
  for (int32_t id : t)
    if (slot_of(s, id) < 0) far_t = id;
  const Vec3 &a = g.v[s[0]], &b = g.v[s[1]], &c = g.v[s[2]];
  const Vec3 n = (b - a).cross(c - a).normalized();
  if (std::abs(n.dot(g.v[far_t] - a)) > g.tol) return false;
  int32_t e0 = -1, e1 = -1;
  for (int32_t id : s)
    if (id != far_s) (e0 < 0 ? e0 : e1) = id;
  return side(g.v[e0], g.v[e1], g.v[far_s], n) * side(g.v[e0], g.v[e1], g.v[far_t], n) > 0;
}

struct Node {
  Box box;
  int32_t first = 0, count = 0;   // triangles order[first, first + count)
  int32_t left = -1, right = -1;  // children; -1 for a leaf
};

constexpr int32_t kLeafSize = 4;

class Search {
 public:
  Search(const TriSurface& s, double tol) : g_{s.vertices, tol}, tris_(s.triangles) {
    order_.resize(tris_.size());
    std::iota(order_.begin(), order_.end(), 0);
    centroids_.reserve(tris_.size());
    for (const Triangle& t : tris_)
      centroids_.push_back((g_.v[t[0]] + g_.v[t[1]] + g_.v[t[2]]) / 3.0);
    build(0, static_cast<int32_t>(tris_.size()));
    budget_ = kSelfIntersectionWork * static_cast<int64_t>(tris_.size());
  }

  SelfIntersections run() {
    std::vector<std::pair<int32_t, int32_t>> stack{{0, 0}};
    while (!stack.empty() && result_.complete) {
      const auto [i, j] = stack.back();
      stack.pop_back();
      const Node &a = nodes_[i], &b = nodes_[j];
      if (i != j && !overlap(a.box, b.box)) continue;
      if (a.left < 0 && b.left < 0) {
        test_leaves(a, b, i == j);
      } else if (i == j) {
        stack.push_back({a.left, a.left});
        stack.push_back({a.right, a.right});
        stack.push_back({a.left, a.right});
      } else if (b.left < 0 || (a.left >= 0 && a.count >= b.count)) {
        stack.push_back({a.left, j});
        stack.push_back({a.right, j});
      } else {
        stack.push_back({i, b.left});
        stack.push_back({i, b.right});
      }
    }
    return result_;
  }

 private:
  int32_t build(int32_t first, int32_t end) {
    const int32_t id = static_cast<int32_t>(nodes_.size());
    nodes_.push_back({});
    Box box = Box::empty();
    for (int32_t k = first; k < end; ++k)
      for (int32_t vid : tris_[order_[k]]) box.include(g_.v[vid]);
    nodes_[id].box = box;
    nodes_[id].first = first;
    nodes_[id].count = end - first;
    // Ties broken and leaves ordered by triangle index: std::nth_element leaves the order of
    // equal and of same-side elements to the library, and the pairs found first (reported by
    // name in messages) must be the same natively and in wasm.
    if (end - first <= kLeafSize) {
      std::sort(order_.begin() + first, order_.begin() + end);
      return id;
    }
    int axis = 0;
    box.size().maxCoeff(&axis);
    const int32_t mid = first + (end - first) / 2;
    std::nth_element(order_.begin() + first, order_.begin() + mid, order_.begin() + end,
                     [&](int32_t x, int32_t y) {
                       return centroids_[x][axis] < centroids_[y][axis] ||
                              (centroids_[x][axis] == centroids_[y][axis] && x < y);
                     });
    const int32_t left = build(first, mid);
    const int32_t right = build(mid, end);
    nodes_[id].left = left;
    nodes_[id].right = right;
    return id;
  }

  bool overlap(const Box& a, const Box& b) const {
    return ((a.lo.array() - g_.tol) <= b.hi.array()).all() &&
           ((b.lo.array() - g_.tol) <= a.hi.array()).all();
  }

  void test_leaves(const Node& a, const Node& b, bool same) {
    for (int32_t x = a.first; x < a.first + a.count; ++x)
      for (int32_t y = same ? x + 1 : b.first; y < b.first + b.count; ++y) {
        if (--budget_ < 0) {
          result_.complete = false;
          return;
        }
        const int32_t s = order_[x], t = order_[y];
        if (!triangles_meet(g_, tris_[s], tris_[t])) continue;
        if (result_.first.size() < kMaxReportedPairs)
          result_.first.push_back({std::min(s, t), std::max(s, t)});
        if (++result_.pairs >= kMaxSelfIntersectionPairs) {
          result_.complete = false;
          return;
        }
      }
  }

  Geometry g_;
  const std::vector<Triangle>& tris_;
  std::vector<int32_t> order_;
  std::vector<Vec3> centroids_;
  std::vector<Node> nodes_;
  int64_t budget_ = 0;
  SelfIntersections result_;
};

double contact_tolerance(const TriSurface& surface) {
  return 1e-10 * bounds_of(surface.vertices).size().norm();
}

}  // namespace

SelfIntersections find_self_intersections(const TriSurface& surface) {
  if (surface.triangles.size() < 2) return {};
  return Search(surface, contact_tolerance(surface)).run();
}

bool triangles_intersect(const TriSurface& surface, int32_t a, int32_t b) {
  const Geometry g{surface.vertices, contact_tolerance(surface)};
  return triangles_meet(g, surface.triangles[a], surface.triangles[b]);
}

}  // namespace hexcut
