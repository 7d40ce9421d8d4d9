#pragma once
// Which particles take part in the clusters for a given k (model.md §8).
//  - k-neighbour particles (Goyal et al., the paper's definition): degree >= k in the FULL contact
//    graph, counting all contacts, with no pruning.
//  - k-core (Sedes et al. 2022, the alternative): the maximal subgraph in which every member has
//    >= k contacts to other members, from core numbers (kcore.hpp).
#include <cstdint>
#include <span>
#include <vector>

#include "analysis/contact_graph.hpp"

namespace thicken::analysis {

enum class Membership { kneighbour, kcore };

// mask[i] = 1 when degree(i) >= k. Any k >= 0 (k = 0 selects every particle).
void kneighbour_mask(const ContactGraph& g, int k, std::vector<std::uint8_t>& mask);
// mask[i] = 1 when core[i] >= k.
void kcore_mask(std::span<const std::int32_t> core, int k, std::vector<std::uint8_t>& mask);

}  // namespace thicken::analysis
