#pragma once
#include <string>

namespace thicken::app {

struct FssCommandOptions {
  std::string summary;  // a sweep's summary.h5
  int k = 4;            // the k-neighbour clusters whose percolation is scaled
  std::string rate_key = "flow.rate";
  int bootstrap = 200;      // replicas of the measurements for the errors
  bool from_table = false;  // resample the table's means even where the points' files are at hand
};

// `thicken fss`: the critical rate and nu from R(rate, L), then beta/nu, gamma/nu and 1/(sigma nu)
// from P, S and S_max at those (analysis/fss_study.hpp); prints them with their 68 % intervals from
// replicas of the measurements (blocks of each point's snapshot series, read from its file beside
// the table, or the table's binomial R), their spread over fitting windows and without the smallest
// size, the hyperscaling sum 2 beta/nu + gamma/nu, and the quality of each collapse.
int fss_command(const FssCommandOptions& opt);

}  // namespace thicken::app
