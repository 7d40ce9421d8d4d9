#include "analysis/fss_points.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <utility>

#include "analysis/repeats.hpp"

namespace thicken::analysis {

namespace {

double jeffreys_p(double R, double n) { return (R * n + 0.5) / (n + 1.0); }

// digamma and trigamma for x > 0: the recurrence up to x >= 6, then the asymptotic series.
double digamma(double x) {
  double r = 0;
  for (; x < 6; x += 1) r -= 1 / x;
  const double f = 1 / (x * x);
  return r + std::log(x) - 0.5 / x - f * (1.0 / 12 - f * (1.0 / 120 - f * (1.0 / 252 - f / 240)));
}
double trigamma(double x) {
  double r = 0;
  for (; x < 6; x += 1) r += 1 / (x * x);
  const double f = 1 / (x * x);
  return r + 1 / x + f / 2 + f / x * (1.0 / 6 - f * (1.0 / 30 - f * (1.0 / 42 - f / 30)));
}

bool saturated(const std::vector<double>& x) {
  return std::all_of(x.begin(), x.end(), [&](double v) { return v == x.front(); });
}

// p from Jeffreys' posterior Beta(k + 1/2, n - k + 1/2) of k = R n percolating snapshots in n.
double jeffreys_draw(double R, double n, std::mt19937_64& rng) {
  std::gamma_distribution<double> a(R * n + 0.5), b((1.0 - R) * n + 0.5);
  const double x = a(rng), y = b(rng);
  return x / (x + y);
}

// R as Binomial(n, p) / n of a run's n_eff snapshots.
double binomial_draw(const FssRun& r, double p, std::mt19937_64& rng) {
  const double n = std::max(1.0, std::round(r.n_eff));
  std::binomial_distribution<std::int64_t> b(static_cast<std::int64_t>(n), std::clamp(p, 0.0, 1.0));
  return double(b(rng)) / n;
}

// A run's series resampled by circular blocks (the same for every column), its means recomputed.
// R constant throughout: blocks cannot vary it, and it is drawn as the table's R (p_saturated).
FssRun block_resample(const FssRun& r, double p_saturated, std::mt19937_64& rng) {
  FssRun out;  // a replica's means are all it needs: no series
  out.error = r.error, out.n_eff = r.n_eff, out.block = r.block;
  const std::size_t n = r.series[0].size();
  const std::size_t b = static_cast<std::size_t>(std::clamp<std::int64_t>(r.block, 1, std::int64_t(n)));
  std::uniform_int_distribution<std::size_t> start(0, n - 1);
  std::array<double, kFssColumns> sum{};
  for (std::size_t done = 0; done < n;) {
    const std::size_t s = start(rng), len = std::min(b, n - done);
    for (std::size_t i = 0; i < len; ++i)
      for (int q = 0; q < kFssColumns; ++q) sum[q] += r.series[q][(s + i) % n];
    done += len;
  }
  for (int q = 0; q < kFssColumns; ++q) out.mean[q] = sum[q] / double(n);
  if (saturated(r.series[0])) out.mean[0] = binomial_draw(r, p_saturated, rng);
  return out;
}

// The table's means: R binomial at p, P, S and S_max Gaussian within their errors.
FssRun table_resample(const FssRun& r, double p, std::mt19937_64& rng) {
  std::normal_distribution<double> g;
  FssRun out = r;
  out.mean[0] = binomial_draw(r, p, rng);
  for (int q = 1; q < kFssColumns; ++q) out.mean[q] = r.mean[q] + r.error[q] * g(rng);
  return out;
}

// -1 or +1: R = 0 or 1 at every snapshot of every run of the point; 0 otherwise.
int saturation(const FssPoint& p) {
  const FssCount c = combine_counts(p.runs);
  return c.R == 0 ? -1 : c.R == 1 ? 1 : 0;
}

// Per point (in the order of group_points: by L, then rate): a saturated point at the edge of its
// plateau, next in rate to a point of its size that is not saturated the same way.
std::vector<bool> plateau_edges(const std::vector<FssPoint>& points) {
  std::vector<bool> edge(points.size(), false);
  std::vector<int> sat(points.size());
  for (std::size_t i = 0; i < points.size(); ++i) sat[i] = saturation(points[i]);
  for (std::size_t i = 0; i < points.size(); ++i) {
    if (sat[i] == 0) continue;
    for (const std::size_t j : {i - 1, i + 1})  // i - 1 wraps past 0: out of range
      if (j < points.size() && points[j].L == points[i].L && sat[j] != sat[i]) edge[i] = true;
  }
  return edge;
}

}  // namespace

double binomial_error(double R, double n) {
  if (!(n > 0)) return NAN;
  const double p = jeffreys_p(R, n);
  return std::sqrt(p * (1.0 - p) / n);
}

FssCount combine_counts(const std::vector<FssRun>& runs) {
  FssCount c;
  double k = 0;
  for (const auto& r : runs) k += r.mean[0] * r.n_eff, c.n += r.n_eff;
  if (!(c.n > 0)) return c;
  c.R = k / c.n;
  const double m = double(runs.size());
  if (runs.size() < 2) return c;
  // seeds that disagree beyond their binomial errors: n from their spread instead
  double mean = 0, s2 = 0;
  for (const auto& r : runs) mean += r.mean[0] / m;
  for (const auto& r : runs) s2 += (r.mean[0] - mean) * (r.mean[0] - mean) / (m - 1);
  if (s2 > 0) c.n = std::min(c.n, c.R * (1.0 - c.R) * m / s2);
  return c;
}

std::vector<FssPoint> group_points(const std::vector<FssRunAt>& runs) {
  std::map<std::pair<double, double>, FssPoint> at;
  for (const auto& r : runs) {
    FssPoint& p = at[{r.L, r.rate}];
    p.L = r.L, p.rate = r.rate;
    p.runs.push_back(r.run);
  }
  std::vector<FssPoint> out;
  for (auto& [_, p] : at) out.push_back(std::move(p));
  return out;
}

std::vector<FssCurve> fss_curves(const std::vector<FssPoint>& points, int q) {
  std::map<double, FssCurve> by_L;  // points come sorted by L, then rate
  for (const auto& p : points) {
    FssCurve& c = by_L[p.L];
    c.L = p.L;
    double A = 0, dA = 0;
    if (q == 0) {
      const FssCount n = combine_counts(p.runs);
      A = n.R, dA = binomial_error(n.R, n.n);
    } else {
      std::vector<double> v, e;
      for (const auto& r : p.runs) v.push_back(r.mean[q]), e.push_back(r.error[q]);
      const Estimate x = combine_repeats(v, e);
      A = x.mean, dA = std::max(x.error, 1e-3 * std::abs(x.mean) + 1e-12);
    }
    if (!std::isfinite(A) || !std::isfinite(dA)) continue;
    c.rho.push_back(p.rate), c.A.push_back(A), c.dA.push_back(dA);
  }
  std::vector<FssCurve> out;
  for (auto& [_, c] : by_L)
    if (c.rho.size() >= 3) out.push_back(std::move(c));
  return out;
}

std::vector<FssCurve> logit_curves(const std::vector<FssPoint>& points) {
  std::vector<FssCurve> out = fss_curves(points, 0);
  for (auto& c : out) {
    std::size_t i = 0;
    for (const auto& p : points) {
      if (p.L != c.L || i >= c.rho.size() || p.rate != c.rho[i]) continue;
      const FssCount n = combine_counts(p.runs);
      // the Jeffreys posterior Beta(k + 1/2, n - k + 1/2) of p: the mean and sd of its logit
      const double a = n.R * n.n + 0.5, b = (1.0 - n.R) * n.n + 0.5;
      c.A[i] = digamma(a) - digamma(b), c.dA[i] = std::sqrt(trigamma(a) + trigamma(b));
      ++i;
    }
  }
  return out;
}

std::vector<FssPoint> resample_points(const std::vector<FssPoint>& points, std::mt19937_64& rng) {
  const std::vector<bool> edge = plateau_edges(points);
  std::vector<FssPoint> out;
  out.reserve(points.size());
  for (std::size_t k = 0; k < points.size(); ++k) {
    const FssPoint& p = points[k];
    FssPoint r{p.L, p.rate, {}};
    std::uniform_int_distribution<std::size_t> pick(0, p.runs.size() - 1);
    for (std::size_t i = 0; i < p.runs.size(); ++i) {
      const FssRun& run = p.runs.size() > 1 ? p.runs[pick(rng)] : p.runs[0];
      // R = 0 or 1 at the edge of a plateau: p drawn from what its snapshots allow (Jeffreys'
      // posterior); deeper in the plateau R is bounded by the edge (it only grows with the rate)
      const double R = run.mean[0];
      const double p_draw = edge[k] && (R == 0 || R == 1) ? jeffreys_draw(R, run.n_eff, rng) : R;
      r.runs.push_back(run.has_series() ? block_resample(run, p_draw, rng) : table_resample(run, p_draw, rng));
    }
    out.push_back(std::move(r));
  }
  return out;
}

}  // namespace thicken::analysis
