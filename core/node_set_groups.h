// Internal helpers of the topology code: a counting sort into CSR buckets and grouping of
// items by a set of node ids. Header-only because the key and visit functions are inlined.
#pragma once

#include <algorithm>
#include <array>
#include <cstdint>
#include <vector>

namespace hexcut {

// Counting sort of `count` items into buckets by `bucket(item)` (-1: leave out), in CSR form:
// the items of bucket b are items[offsets[b] .. offsets[b+1]), ascending.
template <class BucketFn>
void bucket_sort(int32_t num_buckets, int64_t count, BucketFn bucket, std::vector<int32_t>& offsets,
                 std::vector<int32_t>& items) {
  offsets.assign(static_cast<size_t>(num_buckets) + 1, 0);
  for (int64_t i = 0; i < count; ++i) {
    const int32_t b = bucket(i);
    if (b >= 0) ++offsets[b + 1];
  }
  for (int32_t b = 0; b < num_buckets; ++b) offsets[b + 1] += offsets[b];
  items.resize(offsets[num_buckets]);
  // Fill through offsets[b] (which ends up at the end of bucket b), then shift back.
  for (int64_t i = 0; i < count; ++i) {
    const int32_t b = bucket(i);
    if (b >= 0) items[offsets[b]++] = static_cast<int32_t>(i);
  }
  for (int32_t b = num_buckets; b > 0; --b) offsets[b] = offsets[b - 1];
  offsets[0] = 0;
}

// Element-wise comparisons: std::array's operators go through memcmp and a generic
// lexicographic loop, which dominate the grouping of millions of short keys.
template <int K>
struct KeyedItem {
  std::array<int32_t, K> ids;  // sorted
  int32_t tag;
  int32_t item;
  bool same_key(const KeyedItem& o) const {
    for (int k = 0; k < K; ++k)
      if (ids[k] != o.ids[k]) return false;
    return tag == o.tag;
  }
  bool operator<(const KeyedItem& o) const {
    for (int k = 0; k < K; ++k)
      if (ids[k] != o.ids[k]) return ids[k] < o.ids[k];
    if (tag != o.tag) return tag < o.tag;
    return item < o.item;
  }
};

// Insertion sort: K is at most 8.
template <int K>
void sort_ids(std::array<int32_t, K>& ids) {
  for (int i = 1; i < K; ++i) {
    const int32_t v = ids[i];
    int j = i;
    for (; j > 0 && ids[j - 1] > v; --j) ids[j] = ids[j - 1];
    ids[j] = v;
  }
}

// Groups items whose keys (K node ids compared as a set, plus a tag) are equal.
// key(item, ids, tag) fills the ids in any order and the tag, and returns false to skip the
// item; every id it returns for a kept item must be in [0, num_nodes). visit(first, last) is
// called once per group, items ascending, groups in order of (smallest id, sorted ids, tag).
template <int K, class KeyFn, class VisitFn>
void group_by_node_set(int32_t num_nodes, int64_t num_items, KeyFn key, VisitFn visit) {
  KeyedItem<K> e;
  auto smallest = [&](int64_t item) {
    if (!key(static_cast<int32_t>(item), e.ids, e.tag)) return int32_t{-1};
    return *std::min_element(e.ids.begin(), e.ids.end());
  };
  std::vector<int32_t> offsets, items;
  bucket_sort(num_nodes, num_items, smallest, offsets, items);
  std::vector<KeyedItem<K>> buf;  // reused across buckets
  for (int32_t n = 0; n < num_nodes; ++n) {
    buf.clear();
    for (int32_t i = offsets[n]; i < offsets[n + 1]; ++i) {
      key(items[i], e.ids, e.tag);
      sort_ids<K>(e.ids);
      e.item = items[i];
      buf.push_back(e);
    }
    std::sort(buf.begin(), buf.end());
    for (size_t first = 0; first < buf.size();) {
      size_t last = first + 1;
      while (last < buf.size() && buf[last].same_key(buf[first])) ++last;
      visit(buf.data() + first, buf.data() + last);
      first = last;
    }
  }
}

}  // namespace hexcut
