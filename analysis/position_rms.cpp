#include "analysis/position_rms.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "analysis/lees_edwards.hpp"

namespace thicken::analysis {

double position_rms(const Snapshot& a, const Snapshot& b) {
  if (a.size() != b.size() || a.size() == 0)
    throw std::invalid_argument(fmt::format("{} particles against {}: not frames of one system", a.size(), b.size()));
  for (int d = 0; d < 3; ++d)
    if (a.L[d] != b.L[d])
      throw std::invalid_argument(
          fmt::format("box edge {} is {:.17g} against {:.17g}: not frames of one system", "xyz"[d], a.L[d], b.L[d]));
  // Steps of different dt end at one time up to rounding; anything more is another time.
  if (std::abs(a.strain - b.strain) > 1e-9 * std::max(1.0, std::abs(a.strain)))
    throw std::invalid_argument(
        fmt::format("strain {:.12g} against {:.12g}: not frames of one time", a.strain, b.strain));
  const Box box = box_of(a);
  double sum = 0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    double dx = b.x[i] - a.x[i], dy = b.y[i] - a.y[i], dz = b.z[i] - a.z[i];
    box.minimum_image(dx, dy, dz);
    sum += dx * dx + dy * dy + dz * dz;
  }
  return std::sqrt(sum / double(a.size()));
}

}  // namespace thicken::analysis
