#pragma once
// Verlet half list in CSR form over particles in cell order (model.md §4 "Verlet list with skin"),
// with the per-pair state the force pass needs: tangential spring history and the buffer of what
// each pair gives to its second particle (gathered afterwards in a fixed order: no atomics).
#include <cstdint>
#include <span>
#include <vector>

#include "engine/huge_page_vector.hpp"
#include "engine/lees_edwards.hpp"
#include "engine/particles.hpp"

namespace thicken {

struct PairList {
  HugePageVector<std::int32_t> row;    // pairs of i (as first) are [row[i], row[i+1])
  HugePageVector<std::int32_t> col;    // second particle j: j > i, but j < i across the z boundary (find_pairs)
  HugePageVector<std::int32_t> trow;   // pairs of j (as second) are tpair[trow[j] .. trow[j+1])
  HugePageVector<std::int32_t> tpair;  // ascending pair indices
  // Per pair: its row i (the force pass reads it instead of expanding row). Per particle j: the
  // lowest and highest row i < j among the pairs that give to j (n and -1 if none), so that the
  // force pass knows which thread's pairs come first in j's sum; and the lowest row i > j (n if
  // none: only the bottom layer's particles have such givers, across the z boundary), whose pairs
  // j sums apart, in after_slot[j] of the pass's after-sums (-1 if none; after_count in all).
  // Derived: set_row_maps.
  HugePageVector<std::int32_t> pair_row;
  HugePageVector<std::int32_t> giver_lo, giver_hi;
  HugePageVector<std::int32_t> after_lo, after_slot;
  std::int32_t after_count = 0;
  HugePageVector<double> hx, hy, hz;  // tangential spring of j's contact point relative to i's (§1.3)
  // Per pair, 6 doubles: the force and torque it puts on j, in one line for the gather, which reads
  // them pair by pair. Written by a pass only where another thread's row is j's first giver (of
  // those before j, or of those after it); the gather knows those pairs by their numbers (see
  // PairForces::gather), so nothing marks them.
  HugePageVector<double> given;
  // Per pair: 1 if its spring may be non-zero (it was a contact at the last pass), so that the pass
  // clears the springs of opened contacts without reading every pair's spring. Derived: set_spring_flags.
  HugePageVector<std::uint8_t> spring;
  // Per pair: the pair noise's Philox counter word, lower tag << 32 | higher tag, and 1 if i holds
  // the higher tag (the noise's sign seen from i). Derived: set_noise_keys (streamed by the pass
  // instead of gathering both tags every step).
  HugePageVector<std::uint64_t> noise_key;
  HugePageVector<std::uint8_t> noise_flip;
  double r_list = 0.0;        // pairs with r < r_list at build time
  double built_strain = 0.0;  // strain at the last build (for the LE-aware criterion)
  std::int64_t builds = 0;

  std::size_t pairs() const { return col.size(); }
};

// Fills list.pair_row, list.giver_lo, list.giver_hi and the after_ maps from the rows (after a build, or a restore of
// row/col).
void set_row_maps(std::size_t n, PairList& list);
// Fills list.noise_key, list.noise_flip from the rows and the particles' tags (likewise).
void set_noise_keys(std::span<const std::int32_t> tag, PairList& list);
// Fills list.spring from the springs (after a build, or when hx, hy, hz were set from elsewhere).
void set_spring_flags(PairList& list);

class PairListBuilder {
 public:
  // noise_keys: whether builds fill list.noise_key and list.noise_flip (9 bytes per pair), which
  // only the pair noise reads.
  explicit PairListBuilder(bool noise_keys = true) : noise_keys_(noise_keys) {}

  // Sorts the particles into cell order (so pair loops stream through memory), rebuilds the list for
  // r < r_list under the current LE offset, and carries every contact's spring history over by tag.
  void rebuild(Particles& p, const Box& box, double r_list, double strain, PairList& list);
  // Everything a list derives from its rows, columns and springs (spring flags, row maps, noise
  // keys, the per-pair j records): after a build, or a restore of those.
  void derive(std::span<const std::int32_t> tag, PairList& list) const;

  // Rebuild test (model.md §4): 2 max|d_i| + strain_since_build * r_list > skin, with d_i the
  // non-affine displacement: a pair separated by up to r_list in z shears apart by that much.
  static bool needs_rebuild(double max_nonaffine, double strain_since_build, double r_list, double skin) {
    return 2 * max_nonaffine + strain_since_build * r_list > skin;
  }

  // The counting sort of the particles into cell order alone (part of rebuild; public for benchmarks).
  void sort_into_cells(Particles& p, const Box& box, double r_list);

 private:
  void find_pairs(const Particles& p, const Box& box, PairList& list) const;
  void find_pairs_brute(const Particles& p, const Box& box, PairList& list) const;
  void build_transpose(std::size_t n, PairList& list) const;

  bool noise_keys_;
  int nc_[3] = {0, 0, 0};
  double cell_[3] = {0, 0, 0};
  HugePageVector<std::int32_t> cell_start_;  // particles of cell c are [cell_start_[c], cell_start_[c+1])
  HugePageVector<std::int32_t> order_;
  HugePageVector<std::int32_t> cell_of_;
  struct History {
    std::int32_t lo, hi;  // the pair's tags, lower first
    double hx, hy, hz;    // spring oriented from lo to hi
  };
  HugePageVector<History> history_;
  HugePageVector<std::int32_t> position_;  // index of each tag after the sort
  // find_pairs' per-thread rows before they are copied into the list (kept: no allocation per build)
  mutable std::vector<HugePageVector<std::int32_t>> rows_of_thread_;
};

}  // namespace thicken
