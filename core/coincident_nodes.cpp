#include "core/coincident_nodes.h"

#include <algorithm>
#include <cmath>

#include "core/vec.h"

namespace hexcut {
namespace {

// The position travels with the entry: the scan then reads memory in bucket order.
struct CellEntry {
  uint64_t hash;
  int32_t node;
  Vec3 p;
};

uint64_t cell_hash(int64_t x, int64_t y, int64_t z) {
  // Distinct cells may collide; that only adds candidates, which the distance test rejects.
  uint64_t h = static_cast<uint64_t>(x) * 0x9E3779B97F4A7C15ull;
  h ^= static_cast<uint64_t>(y) * 0xC2B2AE3D27D4EB4Full + (h << 6) + (h >> 2);
  h ^= static_cast<uint64_t>(z) * 0x165667B19E3779F9ull + (h << 6) + (h >> 2);
  // Finalizer (MurmurHash3's fmix64), so the low bits that index the table are mixed too.
  h ^= h >> 33;
  h *= 0xFF51AFD7ED558CCDull;
  h ^= h >> 33;
  h *= 0xC4CEB9FE1A85EC53ull;
  h ^= h >> 33;
  return h;
}

}  // namespace

std::vector<CoincidentNode> coincident_nodes(const std::vector<double>& positions, double tolerance,
                                             const std::vector<uint8_t>& consider) {
  const int32_t num_nodes = static_cast<int32_t>(positions.size() / 3);
  auto point = [&](int32_t i) {
    return Vec3(positions[3 * i], positions[3 * i + 1], positions[3 * i + 2]);
  };
  std::vector<int32_t> nodes;
  Box box = Box::empty();
  for (int32_t i = 0; i < num_nodes; ++i) {
    if ((!consider.empty() && !consider[i]) || !point(i).allFinite()) continue;
    nodes.push_back(i);
    box.include(point(i));
  }
  if (nodes.empty()) return {};
  // Cells much larger than the tolerance: a node looks into a neighbour cell only when it lies
  // within the tolerance of that side, which is rare. The floor keeps tolerance 0 (identical
  // points, which share a cell whatever its size) from putting every node into one cell.
  const double cell = std::max(32 * tolerance, 1e-9 * box.size().norm());
  const double size = cell > 0 ? cell : 1;
  const double kMaxCell = 4.6e18;  // keep cell coordinates inside int64
  auto cell_coord = [&](double x, double origin) {
    return static_cast<int64_t>(std::min(std::floor((x - origin) / size), kMaxCell));
  };
  std::vector<uint64_t> hashes(nodes.size());
  for (size_t k = 0; k < nodes.size(); ++k) {
    const Vec3 p = point(nodes[k]);
    hashes[k] = cell_hash(cell_coord(p.x(), box.lo.x()), cell_coord(p.y(), box.lo.y()),
                          cell_coord(p.z(), box.lo.z()));
  }
  // Buckets by the low bits of the hash, filled in node order (a counting sort): a cell's
  // nodes are those of its bucket with its hash, in ascending order.
  size_t capacity = 16;
  while (capacity < nodes.size()) capacity *= 2;
  const uint64_t mask = capacity - 1;
  // offsets[b] counts up to the end of bucket b, then (filled from the last node down) back
  // to its start; offsets[capacity] stays the end of the last bucket.
  std::vector<int32_t> offsets(capacity + 1, 0);
  for (uint64_t h : hashes) ++offsets[h & mask];
  for (size_t b = 0; b < capacity; ++b) offsets[b + 1] += offsets[b];
  std::vector<CellEntry> entries(nodes.size());
  for (size_t k = nodes.size(); k-- > 0;)
    entries[--offsets[hashes[k] & mask]] = {hashes[k], nodes[k], point(nodes[k])};

  std::vector<CoincidentNode> out;
  const double tol2 = tolerance * tolerance;
  // The first node of the cell with this hash before `node` within the tolerance of p.
  auto earlier_within = [&](uint64_t hash, int32_t node, const Vec3& p) {
    for (int32_t e = offsets[hash & mask]; e < offsets[(hash & mask) + 1]; ++e) {
      if (entries[e].node >= node) break;
      if (entries[e].hash == hash && (entries[e].p - p).squaredNorm() <= tol2)
        return entries[e].node;
    }
    return int32_t{-1};
  };
  // In bucket order, which reads the entries in memory order.
  for (const CellEntry& entry : entries) {
    const int32_t i = entry.node;
    const Vec3& p = entry.p;
    // Own cell first.
    int32_t found = earlier_within(entry.hash, i, p);
    int64_t c[3], from[3], to[3];
    for (int a = 0; a < 3; ++a) {
      c[a] = cell_coord(p[a], box.lo[a]);
      const double offset = (p[a] - box.lo[a]) - static_cast<double>(c[a]) * size;
      from[a] = offset <= tolerance ? -1 : 0;
      to[a] = offset >= size - tolerance ? 1 : 0;
    }
    for (int64_t dx = from[0]; dx <= to[0] && found < 0; ++dx)
      for (int64_t dy = from[1]; dy <= to[1] && found < 0; ++dy)
        for (int64_t dz = from[2]; dz <= to[2] && found < 0; ++dz) {
          if (dx == 0 && dy == 0 && dz == 0) continue;
          found = earlier_within(cell_hash(c[0] + dx, c[1] + dy, c[2] + dz), i, p);
        }
    if (found >= 0) out.push_back({i, found});
  }
  std::sort(out.begin(), out.end(),
            [](const CoincidentNode& a, const CoincidentNode& b) { return a.node < b.node; });
  return out;
}

}  // namespace hexcut
