#include "analysis/bootstrap.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "analysis/drift.hpp"
#include "analysis/mean_error.hpp"

namespace thicken::analysis {

namespace {

// splitmix64 (Steele, Lea & Flood 2014): tiny, portable, the same numbers on every platform.
struct SplitMix64 {
  std::uint64_t s;
  std::uint64_t next() {
    std::uint64_t z = (s += 0x9e3779b97f4a7c15ull);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
    return z ^ (z >> 31);
  }
  // uniform in [0, n): multiply-shift, bias below 2^-40 for any n we use
  std::uint64_t below(std::uint64_t n) {
    return static_cast<std::uint64_t>((static_cast<unsigned __int128>(next()) * n) >> 64);
  }
};

}  // namespace

std::string BootstrapResult::method() const {
  if (n == 0) return "no samples";
  std::string m = fmt::format("circular block bootstrap, {} resamples, block {} samples", resamples, block);
  if (block_capped) m += " (capped at n/5)";
  if (corrected)
    m += fmt::format(", corrected for the block length and the sample mean (x{:.3g})", correction);
  else if (n > 1)
    m += ", block too short for tau_int: not corrected, error likely underestimated";
  m += fmt::format(": tau_int {:.3g} samples, n_eff {:.3g}", tau.tau_int, tau.n_eff());
  if (!note.empty()) m += "; " + note;
  if (drift.drifting && note != drift.note()) m += "; " + drift.note();
  return m;
}

std::int64_t automatic_block_length(const AutocorrelationTime& a, bool* capped, std::int64_t min_block) {
  const double n = static_cast<double>(a.n);
  double b = std::max({std::ceil(kBlockPerTau * a.tau_int), std::ceil(std::cbrt(n)), double(min_block)});
  const double cap = std::max(1.0, std::floor(n / 5.0));
  const bool hit = b > cap;
  b = std::min(b, cap);
  if (capped) *capped = hit;
  return std::max<std::int64_t>(1, static_cast<std::int64_t>(b));
}

BootstrapResult block_bootstrap_mean(std::span<const double> x, const BootstrapOptions& o) {
  BootstrapResult r;
  const std::size_t n = x.size();
  r.n = static_cast<std::int64_t>(n);
  r.resamples = o.resamples;
  if (n == 0) return r;
  double sum = 0;
  for (const double v : x) sum += v;
  r.mean = sum / double(n);
  r.tau = autocorrelation_time(x, kSokalWindow, o.reference.window);
  r.note = convergence_note(r.tau);
  if (r.note.empty() && o.reference.n > 1) {
    const std::string ref = convergence_note(o.reference);
    if (!ref.empty()) r.note = ref + " in the contact network (mean degree)";
  }
  r.block = o.block > 0 ? std::min<std::int64_t>(o.block, std::int64_t(n))
                        : automatic_block_length(r.tau, &r.block_capped, o.reference.window);
  if (n < 2 || o.resamples < 2) return r;
  // prefix sums of the series taken twice, so that a circular block is one difference
  std::vector<double> pre(2 * n + 1, 0.0);
  for (std::size_t i = 0; i < 2 * n; ++i) pre[i + 1] = pre[i] + x[i % n];
  const std::size_t b = static_cast<std::size_t>(r.block);
  const std::size_t nblocks = (n + b - 1) / b;
  const std::size_t last = n - (nblocks - 1) * b;  // the final block is cut to total n samples
  SplitMix64 rng{o.seed};
  double m1 = 0, m2 = 0;
  for (int rep = 0; rep < o.resamples; ++rep) {
    double s = 0;
    for (std::size_t k = 0; k < nblocks; ++k) {
      const std::size_t start = rng.below(n);
      const std::size_t len = k + 1 < nblocks ? b : last;
      s += pre[start + len] - pre[start];
    }
    const double mean = s / double(n);
    // Welford-free two sums are fine: values are O(1) and resamples few
    m1 += mean;
    m2 += mean * mean;
  }
  const double R = o.resamples;
  const double var = (m2 - m1 * m1 / R) / (R - 1);
  r.raw_error = var > 0 ? std::sqrt(var) : 0.0;
  // the expected shortfall of the bootstrap variance (bootstrap.hpp)
  // A fraction ~ tau_c / b of each correlated part with time tau_c is missing. With a reference,
  // the part of tau_int found beyond the series' own window decays with the reference's time.
  double lacks = r.tau.tau_int / double(b);
  if (o.reference.n > 1) {
    const double own = autocorrelation_time(x).tau_int;
    const double slow = std::max(0.0, r.tau.tau_int - own);
    lacks = (own * own + slow * std::max(own, o.reference.tau_int)) / (r.tau.tau_int * double(b));
  }
  const double kept = 1.0 - double(b) / double(n) - lacks;
  r.corrected = kept >= 0.5;
  r.correction = r.corrected ? 1.0 / std::sqrt(kept) : 1.0;
  r.error = r.stationary_error = r.raw_error * r.correction;
  r.drift = split_half_drift(x, o.reference.window);
  if (r.drift.drifting) {
    r.error = std::max(r.error, r.drift.systematic());
    if (r.note.empty()) r.note = r.drift.note();
  }
  return r;
}

}  // namespace thicken::analysis
