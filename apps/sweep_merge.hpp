#pragma once
// `thicken sweep SWEEP --merge FOLDER`: the finished points of the same sweep run elsewhere (another
// machine, a copied folder) brought into this sweep's folder, so that a study survives a lost
// machine and can be run in parts. The table is then written as after a Slurm array: from the
// points' files (write_table).
#include <string>
#include <vector>

#include "io/sweep_file.hpp"

namespace thicken::app {

struct MergeCount {
  int merged = 0;   // copied here
  int already = 0;  // done here before: kept
  int neither = 0;  // done in neither folder
};

// One pass over `points`: every point done in `from` and not here is checked (its output readable,
// its physics and output layout the point's), then copied. Every check comes before the first
// copy, so a refusal (InputError naming the file and the reason) leaves this folder as it was. A
// point being run here is refused; one interrupted or failed here is replaced by the finished one.
MergeCount merge_points(const io::SweepSpec& spec, const std::vector<io::SweepPoint>& points, const std::string& from);

}  // namespace thicken::app
