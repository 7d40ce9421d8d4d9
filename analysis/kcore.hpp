#pragma once
// Core numbers of the contact graph (Sedes et al. 2022 k-cores, model.md §8): core[i] is the
// largest k such that i belongs to the k-core, the maximal subgraph whose members all have >= k
// neighbours inside it. One O(N + E) bucket peeling (Batagelj & Zaversnik 2003) gives every k at
// once; the k-core is {i : core[i] >= k}.
#include <cstdint>
#include <vector>

#include "analysis/contact_graph.hpp"

namespace thicken::analysis {

struct KCoreWorkspace {
  std::vector<std::int32_t> bin, pos, vert;
};

void core_numbers(const ContactGraph& g, std::vector<std::int32_t>& core, KCoreWorkspace& work);
std::vector<std::int32_t> core_numbers(const ContactGraph& g);

}  // namespace thicken::analysis
