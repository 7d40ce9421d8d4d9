#pragma once
// Sweep files (docs/sweeps.md): a base scene, fixed overrides and a grid over scene keys, expanded
// into state points, each a scene of its own (the base scene with --set overrides) that `thicken
// run` runs. Every point's scene is loaded and validated before anything runs.
//
//   scene = "../scenes/quick.toml"   # relative to the sweep file
//   output = "flow-curve"            # folder of the points' files (relative to the sweep file)
//   jobs = 2                         # points at a time
//   threads = 1                      # OpenMP threads per point
//   checkpoint_every = 1.0           # strain between a point's checkpoints (what a resume starts from)
//   [set]
//   run.strain = 10
//   [grid]
//   flow.rate = [0.5, 1, 2]
//   system.N = [1688, 13500]
//   [zip]                            # optional: lists of one length varied together (series of
//   drag.eta0 = [1, 10]              # explicit points), each entry combined with every grid point;
//   contact.k0 = [1e7, 1e8]          # [grid] may then be left out
//   [refine]                         # optional (io/sweep_refine.hpp): more points where `by` changes
//   key = "flow.rate"                # a [grid] or [zip] key
//   by = "R_4"                       # a column of the sweep's table
//   threshold = 0.2                  # neighbours whose `by` differs by more get a point between them
//   rounds = 2                       # at most this many halvings of an interval
//   per_round = 2                    # optional: at most this many new points per series and round
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "engine/params.hpp"

namespace thicken::io {

// The most points one sweep file may expand to (read_sweep refuses more).
constexpr int kMaxSweepPoints = 10000;
// The longest point name: its longest file, <name>.h5.ckpt.tmp.lock, must fit a file name's 255 bytes.
constexpr std::size_t kMaxPointName = 255 - 17;

// [refine]: between two neighbouring points of a series (points that differ only in `key`) whose
// `by` differs by more than `threshold`, a point at the middle of `key` (geometric for positive
// values, else arithmetic), up to `rounds` levels deep; with `per_round`, only that many per series
// and round, those of the largest change.
struct SweepRefine {
  std::string key, by;
  double threshold = 0.0;
  int rounds = 1;
  int per_round = 0;  // 0: every interval above the threshold
};

struct SweepSpec {
  std::string file;               // the sweep file
  std::string scene;              // base scene, resolved
  std::string output;             // folder, resolved
  int jobs = 0, threads = 0;      // 0: the defaults (docs/sweeps.md: jobs = cores, threads = 1)
  double checkpoint_every = 1.0;  // strain
  std::vector<std::string> sets;  // "table.key=value", in file order
  std::vector<std::pair<std::string, std::vector<double>>> grid;  // key, values; keys sorted
  std::vector<std::pair<std::string, std::vector<double>>> zip;   // key, values (one length); keys sorted
  std::optional<SweepRefine> refine;
};

struct SweepPoint {
  std::string name;                                    // "rate-0.5_N-1688": file names in the folder, unique
  std::vector<std::pair<std::string, double>> values;  // the zip's then the grid's keys' values at this point
  std::vector<std::string> sets;                       // every override, fixed ones first
  Scene scene;                                         // resolved and validated
  int depth = 0;                                       // 0: listed; d: refined from points of depth < d
};

// InputError naming the sweep file, the key and the reason for anything malformed.
SweepSpec read_sweep(const std::string& path);
// The points: each zip entry (slowest) with every grid point, the grid's keys in alphabetical order
// (toml++ keeps tables sorted), the first slowest. A point's name holds every value exactly. A point
// whose scene is invalid, or two points with one name, is an InputError naming the sweep file and
// the point.
std::vector<SweepPoint> expand_sweep(const SweepSpec& spec);
// The point with these values (the zip's then the grid's keys, as SweepPoint::values): its name,
// overrides and validated scene, as expand_sweep makes them (InputError naming the point).
SweepPoint make_point(const SweepSpec& spec, const std::vector<std::pair<std::string, double>>& values);

}  // namespace thicken::io
