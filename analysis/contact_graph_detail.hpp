#pragma once
// Internal steps shared by the contact-graph builders (not part of the public API).
#include "analysis/contact_graph.hpp"

namespace thicken::analysis::detail {

// Validates, copies the box and the wrapped positions into g, clears the adjacency.
void prepare(const Snapshot& s, ContactGraph& g);
// O(N^2) search; g must come from prepare().
void search_all_pairs(const Snapshot& s, ContactGraph& g);
// Cell-list search (falls back to search_all_pairs when a box edge holds fewer than 3 cells).
void search_cells(const Snapshot& s, ContactGraph& g, CellListWorkspace& work);

}  // namespace thicken::analysis::detail
