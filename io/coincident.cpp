#include "io/coincident.hpp"

#include <algorithm>
#include <numeric>
#include <tuple>
#include <vector>

namespace thicken::io {

std::optional<std::pair<std::size_t, std::size_t>> coincident_particles(std::span<const double> x,
                                                                        std::span<const double> y,
                                                                        std::span<const double> z) {
  std::vector<std::size_t> order(x.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  const auto at = [&](std::size_t i) { return std::tie(x[i], y[i], z[i]); };
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return at(a) < at(b); });
  for (std::size_t k = 1; k < order.size(); ++k)
    if (at(order[k - 1]) == at(order[k]))
      return std::pair{std::min(order[k - 1], order[k]), std::max(order[k - 1], order[k])};
  return std::nullopt;
}

}  // namespace thicken::io
