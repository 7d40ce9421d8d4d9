#pragma once
// The contact graph of a snapshot (model.md §8): i ~ j when r_ij < a_i + a_j under the Lees-Edwards
// minimum image, stored as CSR adjacency with the image shift of every directed entry.
#include <cstdint>
#include <span>
#include <vector>

#include "analysis/lees_edwards.hpp"
#include "analysis/snapshot.hpp"

namespace thicken::analysis {

struct ContactGraph {
  // Row i is neighbour[offset[i] .. offset[i+1]); shift[e] is the image of neighbour[e] that touches
  // i: the contact partner sits at r_j + T(shift) (lees_edwards.hpp). Each contact appears twice,
  // once per end, with opposite shifts.
  std::vector<std::int64_t> offset;     // size N + 1
  std::vector<std::int32_t> neighbour;  // size 2 E
  std::vector<Shift> shift;             // size 2 E
  // Positions wrapped into the primary box (the slab criterion bins these), and the box with the
  // LE offset reduced into [0, Lx): the shifts above refer to this offset.
  std::vector<double> x, y, z;
  Box box;

  std::size_t size() const { return offset.empty() ? 0 : offset.size() - 1; }
  std::size_t n_contacts() const { return neighbour.size() / 2; }
  std::int32_t degree(std::size_t i) const { return static_cast<std::int32_t>(offset[i + 1] - offset[i]); }
  std::span<const std::int32_t> row(std::size_t i) const {
    return {neighbour.data() + offset[i], neighbour.data() + offset[i + 1]};
  }
};

struct PairEntry {
  std::int32_t i, j;
  Shift s;
};

// Reusable scratch of the cell-list search, so that repeated calls do not allocate.
struct CellListWorkspace {
  std::vector<std::int32_t> cell_start, cell_of, order, fill;
  std::vector<double> cx, cy, cz, cr;  // positions and radii sorted by cell
  std::vector<PairEntry> pairs;
  std::vector<std::int64_t> next;
};

// The graph of a snapshot: snapshot.contacts when given (each unordered pair once; duplicates and
// both orientations are merged), otherwise a cell-list search in O(N). Throws std::invalid_argument
// on a malformed snapshot (sizes, box, contact indices).
void build_contact_graph(const Snapshot& snap, ContactGraph& out, CellListWorkspace& work);
ContactGraph build_contact_graph(const Snapshot& snap);

// Obviously correct O(N^2) search over all pairs (architecture.md: a reference beside every kernel).
// Ignores snapshot.contacts.
ContactGraph build_contact_graph_reference(const Snapshot& snap);

// Checks sizes and box of a snapshot; throws std::invalid_argument with the reason.
void validate_snapshot(const Snapshot& snap);

}  // namespace thicken::analysis
