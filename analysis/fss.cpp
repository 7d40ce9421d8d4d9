#include "analysis/fss.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <random>

namespace thicken::analysis {

namespace {

struct Scaled {
  std::vector<double> x, y, dy;  // in order of x (rho increases with x at fixed L)
};

Scaled scale(const FssCurve& c, const FssParams& p, double rho_min, double rho_max) {
  Scaled s;
  const double lx = std::pow(c.L, 1.0 / p.nu), ly = std::pow(c.L, -p.a);
  for (std::size_t i = 0; i < c.rho.size(); ++i) {
    if (c.rho[i] < rho_min || c.rho[i] > rho_max) continue;
    s.x.push_back((c.rho[i] - p.rho_c) * lx);
    s.y.push_back(c.A[i] * ly);
    s.dy.push_back(c.dA[i] * ly);
  }
  std::vector<std::size_t> order(s.x.size());  // ascending x, whatever the input order
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return s.x[a] < s.x[b]; });
  Scaled t;
  for (const auto k : order) t.x.push_back(s.x[k]), t.y.push_back(s.y[k]), t.dy.push_back(s.dy[k]);
  return t;
}

}  // namespace

double collapse_quality(const std::vector<FssCurve>& data, const FssParams& p, double rho_min, double rho_max,
                        std::int64_t* points) {
  if (!(p.nu > 0)) return std::numeric_limits<double>::infinity();
  std::vector<Scaled> s;
  for (const auto& c : data) s.push_back(scale(c, p, rho_min, rho_max));
  double sum = 0;
  std::int64_t n = 0;
  for (std::size_t i = 0; i < s.size(); ++i) {
    for (std::size_t j = 0; j < s[i].x.size(); ++j) {
      const double x = s[i].x[j];
      // the bracketing points of every other size: a weighted straight line through them
      double S = 0, Sx = 0, Sy = 0, Sxx = 0, Sxy = 0;
      int used = 0;
      for (std::size_t o = 0; o < s.size(); ++o) {
        if (o == i) continue;
        const auto& xs = s[o].x;
        const auto it = std::upper_bound(xs.begin(), xs.end(), x);
        if (it == xs.begin() || it == xs.end()) continue;  // x outside that size's range
        const std::size_t hi = static_cast<std::size_t>(it - xs.begin()), lo = hi - 1;
        for (const std::size_t k : {lo, hi}) {
          const double w = 1.0 / std::max(s[o].dy[k] * s[o].dy[k], 1e-300);
          S += w, Sx += w * xs[k], Sy += w * s[o].y[k], Sxx += w * xs[k] * xs[k], Sxy += w * xs[k] * s[o].y[k];
        }
        ++used;
      }
      if (used == 0) continue;
      const double D = S * Sxx - Sx * Sx;
      if (!(D > 0)) continue;
      const double Y = (Sxx * Sy - Sx * Sxy + x * (S * Sxy - Sx * Sy)) / D;
      const double dY2 = (Sxx - 2 * x * Sx + x * x * S) / D;  // variance of the line at x
      const double d = s[i].y[j] - Y;
      sum += d * d / (s[i].dy[j] * s[i].dy[j] + dY2);
      ++n;
    }
  }
  if (points) *points = n;
  return n >= 3 ? sum / double(n) : std::numeric_limits<double>::infinity();
}

std::vector<double> nelder_mead(const std::function<double(const std::vector<double>&)>& f, std::vector<double> x0,
                                const std::vector<double>& step, double ftol, int max_iter, bool* converged) {
  const std::size_t n = x0.size();
  std::vector<std::vector<double>> v(n + 1, x0);
  for (std::size_t i = 0; i < n; ++i) v[i + 1][i] += step[i];
  std::vector<double> fv(n + 1);
  for (std::size_t i = 0; i <= n; ++i) fv[i] = f(v[i]);
  bool done = false;
  for (int it = 0; it < max_iter && n > 0; ++it) {
    std::vector<std::size_t> order(n + 1);
    std::iota(order.begin(), order.end(), 0);
    std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return fv[a] < fv[b]; });
    std::vector<std::vector<double>> v2;
    std::vector<double> f2;
    for (const auto k : order) v2.push_back(v[k]), f2.push_back(fv[k]);
    v = std::move(v2), fv = std::move(f2);
    if (std::abs(fv[n] - fv[0]) <= ftol * (std::abs(fv[0]) + ftol)) {
      done = true;
      break;
    }
    std::vector<double> c(n, 0.0);  // centroid of all but the worst
    for (std::size_t i = 0; i < n; ++i)
      for (std::size_t d = 0; d < n; ++d) c[d] += v[i][d] / double(n);
    auto along = [&](double t) {
      std::vector<double> p(n);
      for (std::size_t d = 0; d < n; ++d) p[d] = c[d] + t * (v[n][d] - c[d]);
      return p;
    };
    const auto r = along(-1.0);
    const double fr = f(r);
    if (fr < fv[0]) {
      const auto e = along(-2.0);
      const double fe = f(e);
      if (fe < fr)
        v[n] = e, fv[n] = fe;
      else
        v[n] = r, fv[n] = fr;
    } else if (fr < fv[n - 1]) {
      v[n] = r, fv[n] = fr;
    } else {
      const auto k = fr < fv[n] ? along(-0.5) : along(0.5);
      const double fk = f(k);
      if (fk < std::min(fr, fv[n])) {
        v[n] = k, fv[n] = fk;
      } else {
        for (std::size_t i = 1; i <= n; ++i) {
          for (std::size_t d = 0; d < n; ++d) v[i][d] = v[0][d] + 0.5 * (v[i][d] - v[0][d]);
          fv[i] = f(v[i]);
        }
      }
    }
  }
  if (converged) *converged = done || n == 0;
  const auto best = std::min_element(fv.begin(), fv.end()) - fv.begin();
  return v[best];
}

std::vector<FssCurve> redraw(const std::vector<FssCurve>& data, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> g;
  std::vector<FssCurve> d = data;
  for (auto& c : d)
    for (std::size_t i = 0; i < c.A.size(); ++i) c.A[i] += c.dA[i] * g(rng);
  return d;
}

FssResult fit_collapse(const std::vector<FssCurve>& data, const FssParams& start, const FssParams& step,
                       const FssOptions& o) {
  auto unpack = [&](const std::vector<double>& x, FssParams p) {
    std::size_t k = 0;
    if (o.fit[0]) p.rho_c = x[k++];
    if (o.fit[1]) p.nu = x[k++];
    if (o.fit[2]) p.a = x[k++];
    return p;
  };
  auto fit = [&](const std::vector<FssCurve>& d, bool* conv) {
    std::vector<double> x0, s0;
    const double st[3] = {step.rho_c, step.nu, step.a}, sv[3] = {start.rho_c, start.nu, start.a};
    for (int i = 0; i < 3; ++i)
      if (o.fit[i]) x0.push_back(sv[i]), s0.push_back(st[i]);
    auto f = [&](const std::vector<double>& x) { return collapse_quality(d, unpack(x, start), o.rho_min, o.rho_max); };
    // two restarts from the optimum: Nelder-Mead can stall on a flat or kinked Q
    bool c = false;
    for (int r = 0; r < 3; ++r) x0 = nelder_mead(f, x0, s0, 1e-10, 4000, &c);
    if (conv) *conv = c;
    return unpack(x0, start);
  };
  FssResult res;
  res.p = fit(data, &res.converged);
  res.quality = collapse_quality(data, res.p, o.rho_min, o.rho_max, &res.points);
  if (o.bootstrap > 1) {
    double s1[3] = {0, 0, 0}, s2[3] = {0, 0, 0};
    for (int b = 0; b < o.bootstrap; ++b) {
      const FssParams p = fit(redraw(data, o.seed + 1000003ull * b), nullptr);
      const double v[3] = {p.rho_c, p.nu, p.a};
      for (int i = 0; i < 3; ++i) s1[i] += v[i], s2[i] += v[i] * v[i];
    }
    const double B = o.bootstrap;
    double e[3];
    for (int i = 0; i < 3; ++i) e[i] = o.fit[i] ? std::sqrt(std::max(0.0, (s2[i] - s1[i] * s1[i] / B) / (B - 1))) : 0.0;
    res.error = {e[0], e[1], e[2]};
  }
  return res;
}

}  // namespace thicken::analysis
