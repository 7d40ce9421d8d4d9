#pragma once
// A greedy edge colouring of the pair list, in its pair order: pairs of one colour share no
// particle, so a sweep that updates pair after pair (the exact dissipation sub-step,
// pair_dissipation.hpp) can run a colour's pairs on any threads in any order with the same bits.
// The colours depend on the list alone, never on the thread count.
#include <cstddef>
#include <cstdint>
#include <vector>

#include "engine/pair_list.hpp"

namespace thicken {

struct PairColouring {
  std::vector<std::int32_t> start;  // pairs of colour c: order[start[c] .. start[c + 1])
  std::vector<std::int32_t> order;  // pair numbers, ascending within a colour

  std::size_t colours() const { return start.empty() ? 0 : start.size() - 1; }
};

// Each pair takes the lowest colour that no earlier pair of either of its particles holds (at most
// 2 deg_max - 1 colours); n particles.
PairColouring colour_pairs(std::size_t n, const PairList& list);

}  // namespace thicken
