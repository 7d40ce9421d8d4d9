#include "io/fss_series.hpp"

#include <fmt/format.h>

#include <exception>

#include "io/h5.hpp"

namespace thicken::io {

bool read_fss_series(const std::string& path, int k, analysis::FssRun& run) {
  try {
    const h5::File f = h5::File::open(path);
    const std::string kg = fmt::format("analysis/k{}", k);
    if (!f.exists(kg)) return false;
    const auto an = f.open_group("analysis");
    const auto g = f.open_group(kg);
    if (!an.has_attr("strain_min") || !g.has_attr("R_block")) return false;
    const double strain_min = an.attr_double("strain_min");
    const auto strain = an.read<double>("strain");
    const std::vector<double> all[analysis::kFssColumns] = {g.read<double>("percolating"), g.read<double>("P"),
                                                            g.read<double>("S"), g.read<double>("S_max")};
    for (const auto& s : all)
      if (s.size() != strain.size()) return false;
    std::array<std::vector<double>, analysis::kFssColumns> series;
    for (std::size_t i = 0; i < strain.size(); ++i)
      if (strain[i] > strain_min)
        for (int q = 0; q < analysis::kFssColumns; ++q) series[q].push_back(all[q][i]);
    if (series[0].empty()) return false;
    run.series = std::move(series);
    run.block = g.attr_int64("R_block");
    return true;
  } catch (const std::exception&) {
    return false;  // the table's means stand for this run
  }
}

}  // namespace thicken::io
