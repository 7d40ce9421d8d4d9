#pragma once
#include <string>

namespace thicken::app {

struct FssCommandOptions {
  std::string summary;  // a sweep's summary.h5
  int k = 4;            // the k-neighbour clusters whose percolation is scaled
  std::string rate_key = "flow.rate";
  int bootstrap = 100;
};

// `thicken fss`: the critical rate and nu from R(rate, L), then beta/nu, gamma/nu and 1/(sigma nu)
// from P, S and S_max at those (analysis/fss.hpp); prints them with bootstrap errors, the quality of
// each collapse, and how rate_c and nu move with the window and without the smallest size.
int fss_command(const FssCommandOptions& opt);

}  // namespace thicken::app
