#include "core/surface_repair.h"

#include <algorithm>
#include <cstring>
#include <numeric>
#include <unordered_map>

#include "core/cavities.h"
#include "core/union_find.h"

namespace hexcut {
namespace {

using Triangle = std::array<int32_t, 3>;

// Exact position as bits; adding 0.0 turns -0.0 into 0.0, which is the same position.
struct PositionKey {
  uint64_t bits[3];
  explicit PositionKey(const Vec3& p) {
    for (int k = 0; k < 3; ++k) {
      const double v = p[k] + 0.0;
      std::memcpy(&bits[k], &v, sizeof v);
    }
  }
  bool operator==(const PositionKey& o) const {
    return bits[0] == o.bits[0] && bits[1] == o.bits[1] && bits[2] == o.bits[2];
  }
};

struct PositionHash {
  size_t operator()(const PositionKey& k) const {
    uint64_t h = 0x9E3779B97F4A7C15ull;
    for (uint64_t b : k.bits) {
      h = (h ^ b) * 0xFF51AFD7ED558CCDull;
      h ^= h >> 32;
    }
    return static_cast<size_t>(h);
  }
};

struct Welded {
  std::vector<Vec3> vertices;  // not yet compacted: a dropped triangle may leave some unused
  std::vector<Triangle> kept;
  std::vector<Triangle> degenerate, internal, duplicate;  // dropped, see drop_coincident
};

bool is_degenerate(const Triangle& t, const std::vector<Vec3>& v) {
  if (t[0] == t[1] || t[1] == t[2] || t[2] == t[0]) return true;
  return (v[t[1]] - v[t[0]]).cross(v[t[2]] - v[t[0]]).isZero(0.0);
}

// Welds the positions the triangles use, keeping their order, then sorts out degenerate ones.
Welded weld(const RawSurface& raw) {
  std::vector<char> used(raw.positions.size(), 0);
  for (const Triangle& t : raw.triangles) used[t[0]] = used[t[1]] = used[t[2]] = 1;
  Welded w;
  std::vector<int32_t> id(raw.positions.size(), -1);
  std::unordered_map<PositionKey, int32_t, PositionHash> index;
  index.reserve(raw.positions.size());
  for (size_t i = 0; i < raw.positions.size(); ++i) {
    if (!used[i]) continue;
    const auto [it, inserted] =
        index.emplace(PositionKey(raw.positions[i]), static_cast<int32_t>(w.vertices.size()));
    if (inserted) w.vertices.push_back(raw.positions[i]);
    id[i] = it->second;
  }
  for (const Triangle& t : raw.triangles) {
    const Triangle u{id[t[0]], id[t[1]], id[t[2]]};
    (is_degenerate(u, w.vertices) ? w.degenerate : w.kept).push_back(u);
  }
  return w;
}

// One use of an undirected edge by a triangle; `forward` when the triangle runs lo -> hi.
struct EdgeUse {
  uint64_t key;
  int32_t triangle;
  bool forward;
};

// Every triangle's three edges, grouped by edge (sorted by key, then by triangle).
std::vector<EdgeUse> edge_uses(const std::vector<Triangle>& triangles) {
  std::vector<EdgeUse> uses;
  uses.reserve(3 * triangles.size());
  for (size_t t = 0; t < triangles.size(); ++t) {
    for (int k = 0; k < 3; ++k) {
      const uint32_t a = triangles[t][k], b = triangles[t][(k + 1) % 3];
      const uint64_t lo = std::min(a, b), hi = std::max(a, b);
      uses.push_back({(lo << 32) | hi, static_cast<int32_t>(t), a < b});
    }
  }
  std::sort(uses.begin(), uses.end(), [](const EdgeUse& x, const EdgeUse& y) {
    return x.key != y.key ? x.key < y.key : x.triangle < y.triangle;
  });
  return uses;
}

// Calls f(first, last) for each run of uses of one edge.
template <class F>
void for_each_edge(const std::vector<EdgeUse>& uses, F&& f) {
  size_t first = 0;
  while (first < uses.size()) {
    size_t last = first + 1;
    while (last < uses.size() && uses[last].key == uses[first].key) ++last;
    f(first, last);
    first = last;
  }
}

void count_edges(const std::vector<EdgeUse>& uses, SurfaceReport* r) {
  for_each_edge(uses, [&](size_t first, size_t last) {
    const size_t n = last - first;
    if (n == 1) {
      ++r->open_edges;
    } else if (n > 2) {
      ++r->nonmanifold_edges;
    } else if (uses[first].forward == uses[first + 1].forward) {
      ++r->inconsistent_edges;
    }
  });
}

// Reverses triangles so that the two triangles of each edge run through it opposite ways, in
// every part joined by such edges that allows it (an orientable one; a Moebius strip does
// not, and stays as it is), keeping the winding of the greater number of its triangles.
// Returns how many it reversed (`uses`, the triangles' edge_uses(), then need making again).
int64_t rewind_consistently(std::vector<Triangle>& triangles, const std::vector<EdgeUse>& uses) {
  const int32_t n = static_cast<int32_t>(triangles.size());
  // Per triangle, up to three neighbours across edges of two triangles, and whether the two
  // run through that edge the same way (one of them must be reversed relative to the other).
  std::vector<int32_t> neighbour(3 * static_cast<size_t>(n), -1);
  std::vector<uint8_t> same(3 * static_cast<size_t>(n), 0), used(n, 0);
  bool any_same = false;
  for_each_edge(uses, [&](size_t first, size_t last) {
    if (last - first != 2) return;
    const EdgeUse &a = uses[first], &b = uses[first + 1];
    const bool alike = a.forward == b.forward;
    any_same = any_same || alike;
    for (const auto& [from, to] : {std::pair{a.triangle, b.triangle}, {b.triangle, a.triangle}}) {
      const size_t slot = 3 * static_cast<size_t>(from) + used[from]++;
      neighbour[slot] = to;
      same[slot] = alike;
    }
  });
  if (!any_same) return 0;
  std::vector<int8_t> reverse(n, -1);
  std::vector<int32_t> part;
  int64_t reversed = 0;
  for (int32_t seed = 0; seed < n; ++seed) {
    if (reverse[seed] >= 0) continue;
    part.assign(1, seed);
    reverse[seed] = 0;
    bool orientable = true;
    for (size_t i = 0; i < part.size(); ++i) {
      const int32_t t = part[i];
      for (int k = 0; k < 3; ++k) {
        const int32_t u = neighbour[3 * static_cast<size_t>(t) + k];
        if (u < 0) continue;
        const int8_t wanted =
            static_cast<int8_t>(reverse[t] ^ same[3 * static_cast<size_t>(t) + k]);
        if (reverse[u] < 0) {
          reverse[u] = wanted;
          part.push_back(u);
        } else if (reverse[u] != wanted) {
          orientable = false;
        }
      }
    }
    if (!orientable) continue;
    const size_t marked = static_cast<size_t>(
        std::count_if(part.begin(), part.end(), [&](int32_t t) { return reverse[t] == 1; }));
    const int8_t reversed_mark = 2 * marked > part.size() ? 0 : 1;
    for (int32_t t : part)
      if (reverse[t] == reversed_mark) {
        std::swap(triangles[t][1], triangles[t][2]);
        ++reversed;
      }
  }
  return reversed;
}

void measure(const std::vector<Vec3>& v, const std::vector<Triangle>& triangles, SurfaceReport* r) {
  if (v.empty()) return;
  r->bbox = bounds_of(v);
  double area = 0;
  for (const Triangle& t : triangles) area += (v[t[1]] - v[t[0]]).cross(v[t[2]] - v[t[0]]).norm();
  r->signed_volume = signed_volume(v, triangles);
  r->area = area / 2;
}

// Of triangles on the same three vertices, a pair wound opposite ways whose edges all have other
// triangles too on both sides (four uses at least) is a face between two solids that touch
// there: inside their union, so both go (two boxes sharing a face become one closed box, not a
// non-manifold surface). Elsewhere such a pair is a fold of the surface, and stays. Of the
// copies wound the same way, the first stays.
void drop_coincident(Welded& w) {
  struct Entry {
    Triangle corners;  // ascending
    bool forward;      // wound as the ascending order is
    int32_t index;
  };
  std::vector<int32_t> least_edge_uses(w.kept.size(), INT32_MAX);
  const std::vector<EdgeUse> uses = edge_uses(w.kept);
  for_each_edge(uses, [&](size_t first, size_t last) {
    for (size_t i = first; i < last; ++i) {
      int32_t& least = least_edge_uses[uses[i].triangle];
      least = std::min(least, static_cast<int32_t>(last - first));
    }
  });
  std::vector<Entry> entries;
  entries.reserve(w.kept.size());
  for (size_t i = 0; i < w.kept.size(); ++i) {
    const Triangle& t = w.kept[i];
    Triangle sorted = t;
    std::sort(sorted.begin(), sorted.end());
    const int first = static_cast<int>(std::min_element(t.begin(), t.end()) - t.begin());
    entries.push_back({sorted, t[(first + 1) % 3] == sorted[1], static_cast<int32_t>(i)});
  }
  std::sort(entries.begin(), entries.end(), [](const Entry& a, const Entry& b) {
    return a.corners != b.corners ? a.corners < b.corners : a.index < b.index;
  });
  enum Fate : uint8_t { kKept, kInternal, kDuplicate };
  std::vector<uint8_t> fate(w.kept.size(), kKept);
  for (size_t first = 0, last; first < entries.size(); first = last) {
    std::vector<int32_t> forward, backward;
    for (last = first; last < entries.size() && entries[last].corners == entries[first].corners;
         ++last)
      (entries[last].forward ? forward : backward).push_back(entries[last].index);
    const bool between_solids = least_edge_uses[entries[first].index] >= 4;
    const size_t pairs = between_solids ? std::min(forward.size(), backward.size()) : 0;
    for (size_t k = 0; k < pairs; ++k) fate[forward[k]] = fate[backward[k]] = kInternal;
    for (const std::vector<int32_t>* same : {&forward, &backward})
      for (size_t k = pairs + 1; k < same->size(); ++k) fate[(*same)[k]] = kDuplicate;
  }
  std::vector<Triangle> kept;
  for (size_t i = 0; i < w.kept.size(); ++i) {
    if (fate[i] == kKept) kept.push_back(w.kept[i]);
    if (fate[i] == kInternal) w.internal.push_back(w.kept[i]);
    if (fate[i] == kDuplicate) w.duplicate.push_back(w.kept[i]);
  }
  w.kept = std::move(kept);
}

// How many triangles of a surface weld() dropped.
struct Dropped {
  int64_t degenerate = 0, internal = 0, duplicate = 0;
};

// Compacts the vertices to those used, checks and measures.
CheckedSurface finish(const std::string& name, const std::vector<Vec3>& vertices,
                      std::vector<Triangle> triangles, const Dropped& dropped) {
  CheckedSurface out;
  SurfaceReport& r = out.report;
  TriSurface& s = out.surface;
  r.name = s.name = name;
  r.degenerate_dropped = dropped.degenerate;
  r.internal_dropped = dropped.internal;
  r.duplicate_dropped = dropped.duplicate;
  r.triangles = static_cast<int64_t>(triangles.size());
  r.input_triangles = r.triangles + dropped.degenerate + dropped.internal + dropped.duplicate;

  std::vector<int32_t> id(vertices.size(), -1);
  for (const Triangle& t : triangles) id[t[0]] = id[t[1]] = id[t[2]] = 0;
  for (size_t i = 0; i < vertices.size(); ++i) {
    if (id[i] < 0) continue;
    id[i] = static_cast<int32_t>(s.vertices.size());
    s.vertices.push_back(vertices[i]);
  }
  for (Triangle& t : triangles) t = {id[t[0]], id[t[1]], id[t[2]]};
  r.vertices = static_cast<int64_t>(s.vertices.size());

  std::vector<EdgeUse> uses = edge_uses(triangles);
  r.rewound = rewind_consistently(triangles, uses);
  if (r.rewound > 0) uses = edge_uses(triangles);
  count_edges(uses, &r);
  r.closed = !triangles.empty() && r.open_edges == 0 && r.nonmanifold_edges == 0 &&
             r.inconsistent_edges == 0;
  measure(s.vertices, triangles, &r);
  s.triangles = std::move(triangles);
  s.closed = r.closed;
  return out;
}

}  // namespace

CheckedSurface repair_surface(const RawSurface& raw) {
  Welded w = weld(raw);
  drop_coincident(w);
  const Dropped dropped{static_cast<int64_t>(w.degenerate.size()),
                        static_cast<int64_t>(w.internal.size()),
                        static_cast<int64_t>(w.duplicate.size())};
  return finish(raw.name, w.vertices, std::move(w.kept), dropped);
}

std::vector<CheckedSurface> repair_surface_components(const RawSurface& raw) {
  Welded w = weld(raw);
  drop_coincident(w);
  const int32_t n = static_cast<int32_t>(w.kept.size());
  std::vector<int32_t> parent(n);
  std::iota(parent.begin(), parent.end(), 0);
  const std::vector<EdgeUse> uses = edge_uses(w.kept);
  for_each_edge(uses, [&](size_t first, size_t last) {
    for (size_t i = first + 1; i < last; ++i) {
      parent[find_root(parent, uses[i].triangle)] = find_root(parent, uses[first].triangle);
    }
  });

  // Components numbered by their first triangle; vertices remember their component.
  std::vector<int32_t> component_of_root(n, -1);
  std::vector<int32_t> component_of_vertex(w.vertices.size(), -1);
  std::vector<std::vector<Triangle>> parts;
  for (int32_t t = 0; t < n; ++t) {
    int32_t& c = component_of_root[find_root(parent, t)];
    if (c < 0) {
      c = static_cast<int32_t>(parts.size());
      parts.emplace_back();
    }
    parts[c].push_back(w.kept[t]);
    for (int32_t v : w.kept[t]) component_of_vertex[v] = c;
  }
  if (parts.empty()) parts.emplace_back();  // all dropped: one empty surface reports them
  std::vector<Dropped> dropped(parts.size());
  const auto count = [&](const std::vector<Triangle>& triangles, int64_t Dropped::*field) {
    for (const Triangle& t : triangles) ++(dropped[std::max(component_of_vertex[t[0]], 0)].*field);
  };
  count(w.degenerate, &Dropped::degenerate);
  count(w.internal, &Dropped::internal);
  count(w.duplicate, &Dropped::duplicate);

  std::vector<CheckedSurface> out;
  for (size_t c = 0; c < parts.size(); ++c) {
    const std::string name = parts.size() == 1 ? raw.name : raw.name + "#" + std::to_string(c + 1);
    out.push_back(finish(name, w.vertices, std::move(parts[c]), dropped[c]));
  }
  return out;
}

void orient_closed_surfaces(std::vector<CheckedSurface>& surfaces) {
  std::vector<const TriSurface*> all;
  for (const CheckedSurface& s : surfaces) all.push_back(&s.surface);
  const std::vector<SurfaceWinding> windings = surface_windings(all);
  for (size_t i = 0; i < surfaces.size(); ++i) {
    if (!windings[i].inward) continue;
    SurfaceReport& r = surfaces[i].report;
    if (windings[i].host >= 0) {
      r.cavity_of = surfaces[windings[i].host].report.name;
      continue;
    }
    reverse_winding(surfaces[i].surface.triangles);
    r.signed_volume = -r.signed_volume;
    r.flipped = true;
  }
}

std::vector<std::string> surface_problems(const SurfaceReport& r) {
  std::vector<std::string> problems;
  const auto add = [&](int64_t count, const char* what) {
    if (count > 0) problems.push_back(std::string(what) + ": " + std::to_string(count));
  };
  add(r.degenerate_dropped, "degenerate triangles dropped");
  add(r.internal_dropped, "triangles of faces shared by touching solids dropped");
  add(r.duplicate_dropped, "duplicate triangles dropped");
  add(r.open_edges, "open edges");
  add(r.nonmanifold_edges, "non-manifold edges");
  add(r.rewound, "triangles reversed to agree with their neighbours");
  add(r.inconsistent_edges, "inconsistently oriented edges");
  if (r.flipped) problems.push_back("wound inward: flipped to outward");
  if (r.self_intersecting_pairs > 0) {
    problems.push_back(
        "self-intersecting: " + std::string(r.self_intersection_complete ? "" : "at least ") +
        std::to_string(r.self_intersecting_pairs) + " triangle pairs");
  }
  return problems;
}

std::string surface_orientation(const SurfaceReport& r) {
  if (r.closed && r.flipped) return "inward, flipped";
  if (r.closed && !r.cavity_of.empty()) return "inward, a cavity of '" + r.cavity_of + "'";
  if (r.closed) return "outward";
  if (r.inconsistent_edges > 0) return "inconsistent";
  if (r.nonmanifold_edges > 0) return "non-manifold";
  return "open";
}

}  // namespace hexcut
