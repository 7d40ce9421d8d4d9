#pragma once
// The sweep's [refine] (docs/sweeps.md): more points where the result changes fast. The points of a
// series (all values but the refined key alike) are sorted by that key; two neighbours that have
// both finished and whose `by` differs by more than the threshold get a point in the middle, of a
// depth one more than theirs, up to the sweep's rounds. A sweep runs what it knows, then asks again:
// the new points depend only on finished points' files, so a resumed sweep (or a Slurm array
// submitted again) finds the same ones.
#include <functional>
#include <optional>
#include <vector>

#include "io/sweep_file.hpp"

namespace thicken::io {

// `by_of(p)`: the refine.by figure of a finished point, nullopt while it has not finished.
using RefineValue = std::function<std::optional<double>(const SweepPoint&)>;

// The points to add to `points` now (none once nothing more can be refined); spec.refine set.
std::vector<SweepPoint> refined_points(const SweepSpec& spec, const std::vector<SweepPoint>& points,
                                       const RefineValue& by_of);

// The middle of (a, b), a < b: geometric for positive values (rates spread over decades), else
// arithmetic, written with the fewest significant digits (at least 3) that keep it strictly
// between a and b, so that point names stay readable.
double refine_middle(double a, double b);

// The most points refinement can add to the listed ones, (n - 1)(2^rounds - 1) per series of n
// points (at most per_round x rounds), and their cost, each at the mean `cost` of its series' points.
struct RefineBound {
  std::size_t points = 0;
  double cost = 0.0;
};
RefineBound refine_bound(const SweepSpec& spec, const std::vector<SweepPoint>& listed,
                         const std::function<double(const SweepPoint&)>& cost);

}  // namespace thicken::io
