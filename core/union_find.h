// The root of i's set in a union-find forest (`parent[root] == root`), halving the path on the
// way.
#pragma once

#include <cstdint>
#include <vector>

namespace hexcut {

inline int32_t find_root(std::vector<int32_t>& parent, int32_t i) {
  while (parent[i] != i) i = parent[i] = parent[parent[i]];
  return i;
}

}  // namespace hexcut
