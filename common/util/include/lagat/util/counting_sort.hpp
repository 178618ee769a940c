#pragma once
// Stable counting sort of the items 0..size-1 by key(p) in [0, buckets): after
// the call, order[start[b] .. start[b+1]) are the items of bucket b, in item
// order. Groups a graph's edges by destination (or source) for the MAGAT*
// attention, in training (edge_attention) and in inference (EigenMagat).
#include <algorithm>
#include <cstddef>
#include <vector>

namespace lagat {

// start: buckets + 1 entries; order: size entries.
template <class Index, class Key>
void counting_sort(size_t size, size_t buckets, Key key, Index* start, Index* order) {
  std::fill(start, start + buckets + 1, Index{0});
  for (size_t p = 0; p < size; ++p) ++start[static_cast<size_t>(key(p)) + 1];
  for (size_t b = 0; b < buckets; ++b) start[b + 1] += start[b];
  std::vector<Index> next(start, start + buckets);
  for (size_t p = 0; p < size; ++p)
    order[next[static_cast<size_t>(key(p))]++] = static_cast<Index>(p);
}

}  // namespace lagat
