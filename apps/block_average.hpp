#pragma once
// Mean and standard error of a correlated time series by block averaging (Flyvbjerg & Petersen
// 1989): the naive error of block means grows with the block length until blocks are longer than
// the correlation time; we report the largest error over levels that keep at least 8 blocks.
#include <cmath>
#include <cstdint>
#include <vector>

namespace thicken::app {

struct BlockEstimate {
  double mean = 0, error = 0;
  std::int64_t n = 0, block = 1;  // samples used, block length at the reported error
};

inline BlockEstimate block_average(std::vector<double> v) {
  BlockEstimate e;
  e.n = static_cast<std::int64_t>(v.size());
  if (v.empty()) return {NAN, NAN, 0, 0};
  double sum = 0;
  for (double x : v) sum += x;
  e.mean = sum / v.size();
  if (v.size() < 2) {
    e.error = NAN;
    return e;
  }
  std::int64_t block = 1;
  while (v.size() >= 8) {
    double m = 0, s2 = 0;
    for (double x : v) m += x;
    m /= v.size();
    for (double x : v) s2 += (x - m) * (x - m);
    const double err = std::sqrt(s2 / (v.size() - 1) / v.size());
    if (err >= e.error) e.error = err, e.block = block;
    std::vector<double> half(v.size() / 2);
    for (std::size_t i = 0; i < half.size(); ++i) half[i] = 0.5 * (v[2 * i] + v[2 * i + 1]);
    v.swap(half);
    block *= 2;
  }
  if (e.error == 0 && e.n < 8) {  // too short to block: the naive error, flagged by block = 0
    double s2 = 0;
    for (double x : v) s2 += (x - e.mean) * (x - e.mean);
    e.error = std::sqrt(s2 / (v.size() - 1) / v.size());
    e.block = 0;
  }
  return e;
}

}  // namespace thicken::app
