#include "analysis/membership.hpp"

namespace thicken::analysis {

void kneighbour_mask(const ContactGraph& g, int k, std::vector<std::uint8_t>& mask) {
  const std::size_t n = g.size();
  mask.resize(n);
  for (std::size_t i = 0; i < n; ++i) mask[i] = g.offset[i + 1] - g.offset[i] >= k ? 1 : 0;
}

void kcore_mask(std::span<const std::int32_t> core, int k, std::vector<std::uint8_t>& mask) {
  mask.resize(core.size());
  for (std::size_t i = 0; i < core.size(); ++i) mask[i] = core[i] >= k ? 1 : 0;
}

}  // namespace thicken::analysis
