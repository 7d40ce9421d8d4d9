#pragma once
// What thicken fss prints and writes of a study (docs/sweeps.md, "Finite-size scaling"): each value
// with its 68 % interval and error, its spread over fitting windows and without the smallest size,
// the hyperscaling check, and how the errors were made.
#include <cstddef>
#include <string>
#include <vector>

#include "analysis/fss_study.hpp"
#include "apps/fss_command.hpp"

namespace thicken::app {

struct FssReport {
  const FssCommandOptions& opt;
  const analysis::FssStudy& st;
  const std::vector<analysis::FssPoint>& points;
  std::size_t runs = 0, with_series = 0;  // the table's ok runs, and those resampled by blocks
};

// fss-k<K>.json beside the summary, whole or not at all (a temporary renamed).
void write_fss_json(const std::string& path, const FssReport& r);
void print_fss(const FssReport& r, const std::string& json);

}  // namespace thicken::app
