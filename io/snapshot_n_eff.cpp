#include "io/snapshot_n_eff.hpp"

#include <cmath>
#include <vector>

#include "analysis/run_summary.hpp"

namespace thicken::io {

double snapshots_n_eff(const h5::File& f, const std::string& k_group) {
  for (const std::string& d :
       {std::string("analysis/strain"), std::string("analysis/mean_degree"), k_group + "/percolating"})
    if (!f.exists(d)) return NAN;
  const auto an = f.open_group("analysis");
  if (!an.has_attr("strain_min")) return NAN;
  const double strain_min = an.attr_double("strain_min");
  const auto strain = an.read<double>("strain"), degree = an.read<double>("mean_degree");
  const auto R = f.read<double>(k_group + "/percolating");
  std::vector<double> x, ref;
  for (std::size_t i = 0; i < strain.size() && i < degree.size() && i < R.size(); ++i)
    if (strain[i] > strain_min) x.push_back(R[i]), ref.push_back(degree[i]);
  if (x.empty()) return NAN;
  const auto reference = analysis::autocorrelation_time(ref);
  return analysis::independent_samples(analysis::autocorrelation_time(x, analysis::kSokalWindow, reference.window),
                                       reference);
}

}  // namespace thicken::io
