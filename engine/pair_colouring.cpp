#include "engine/pair_colouring.hpp"

#include <algorithm>
#include <bit>

namespace thicken {

PairColouring colour_pairs(std::size_t n, const PairList& list) {
  const std::size_t pairs = list.pairs();
  const std::int32_t* row = list.pair_row.data();
  const std::int32_t* col = list.col.data();
  std::vector<std::int32_t> degree(n, 0);
  for (std::size_t q = 0; q < pairs; ++q) ++degree[row[q]], ++degree[col[q]];
  const std::int32_t most = n ? *std::max_element(degree.begin(), degree.end()) : 0;
  // Greedy needs at most 2 most - 1 colours: one bit each per particle, in words of 64.
  const std::size_t words = std::max<std::size_t>(1, (2 * std::size_t(most) + 63) / 64);
  std::vector<std::uint64_t> used(n * words, 0);
  std::vector<std::int32_t> colour(pairs);
  std::int32_t colours = 0;
  for (std::size_t q = 0; q < pairs; ++q) {
    std::uint64_t* ui = &used[std::size_t(row[q]) * words];
    std::uint64_t* uj = &used[std::size_t(col[q]) * words];
    std::size_t w = 0;
    while (~(ui[w] | uj[w]) == 0) ++w;  // a free bit exists within 2 most - 1
    const int bit = std::countr_zero(~(ui[w] | uj[w]));
    ui[w] |= std::uint64_t(1) << bit, uj[w] |= std::uint64_t(1) << bit;
    colour[q] = static_cast<std::int32_t>(64 * w + bit);
    colours = std::max(colours, colour[q] + 1);
  }
  PairColouring out;  // counting sort by colour, stable: ascending pairs within a colour
  out.start.assign(colours + 1, 0);
  for (std::size_t q = 0; q < pairs; ++q) ++out.start[colour[q] + 1];
  for (std::int32_t c = 0; c < colours; ++c) out.start[c + 1] += out.start[c];
  out.order.resize(pairs);
  std::vector<std::int32_t> next(out.start.begin(), out.start.end() - 1);
  for (std::size_t q = 0; q < pairs; ++q) out.order[next[colour[q]]++] = static_cast<std::int32_t>(q);
  return out;
}

}  // namespace thicken
