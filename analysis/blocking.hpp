#pragma once
// Standard error of the mean of a correlated time series by blocking (Flyvbjerg & Petersen,
// J. Chem. Phys. 91, 461 (1989)), e.g. for eta_r over strain. The series is halved repeatedly by
// averaging neighbours; the naive standard error grows with the level until blocks are longer than
// the correlation time, then stays on a plateau. The plateau level is picked automatically with
// Jonsson's test (M. Jonsson, Phys. Rev. E 98, 043304 (2018)): the first level j at which
// M_j = sum_{k>=j} n_k (gamma_k / s_k)^2 (gamma_k the lag-1 autocovariance and s_k the variance at
// level k) is below the 99 % quantile of chi^2 with (number of levels from j) degrees of freedom,
// i.e. where the remaining levels look uncorrelated; then one level further (blocking.cpp says
// why). An odd level drops its last sample.
#include <cstdint>
#include <span>
#include <vector>

namespace thicken::analysis {

struct BlockingLevel {
  std::int64_t n = 0;           // blocks at this level
  double error = 0.0;           // naive standard error of the mean from these blocks
  double error_of_error = 0.0;  // error / sqrt(2 (n - 1))
};

struct BlockingResult {
  double mean = 0.0;
  double error = 0.0;  // at the chosen level
  int level = 0;
  bool converged = false;  // false: no level passed the test; error is the largest over levels
  std::vector<BlockingLevel> levels;
};

BlockingResult blocking_standard_error(std::span<const double> x);

}  // namespace thicken::analysis
