#include "analysis/fss.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

namespace thicken::analysis {

namespace {

struct Scaled {
  std::vector<double> x, y, dy;  // in order of x (rho increases with x at fixed L)
};

// Into s (its storage reused: Q is evaluated some 10^5 times per study).
void scale(const FssCurve& c, const FssParams& p, double rho_min, double rho_max, Scaled& s) {
  s.x.clear(), s.y.clear(), s.dy.clear();
  const double lx = std::pow(c.L, 1.0 / p.nu), ly = std::pow(c.L, -p.a);
  for (std::size_t i = 0; i < c.rho.size(); ++i) {
    if (c.rho[i] < rho_min || c.rho[i] > rho_max) continue;
    s.x.push_back((c.rho[i] - p.rho_c) * lx);
    s.y.push_back(c.A[i] * ly);
    s.dy.push_back(c.dA[i] * ly);
  }
  if (std::is_sorted(s.x.begin(), s.x.end())) return;
  std::vector<std::size_t> order(s.x.size());  // ascending x, whatever the input order
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return s.x[a] < s.x[b]; });
  Scaled t;
  for (const auto k : order) t.x.push_back(s.x[k]), t.y.push_back(s.y[k]), t.dy.push_back(s.dy[k]);
  s = std::move(t);
}

}  // namespace

double collapse_quality(const std::vector<FssCurve>& data, const FssParams& p, double rho_min, double rho_max,
                        std::int64_t* points) {
  if (!(p.nu > 0)) return std::numeric_limits<double>::infinity();
  thread_local std::vector<Scaled> s;
  s.resize(data.size());
  for (std::size_t i = 0; i < data.size(); ++i) scale(data[i], p, rho_min, rho_max, s[i]);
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

FssResult fit_collapse(const std::vector<FssCurve>& data, const FssParams& start, const FssParams& step,
                       const FssOptions& o) {
  auto unpack = [&](const std::vector<double>& x) {
    FssParams p = start;
    std::size_t k = 0;
    if (o.fit[0]) p.rho_c = x[k++];
    if (o.fit[1]) p.nu = x[k++];
    if (o.fit[2]) p.a = x[k++];
    return p;
  };
  std::vector<double> x0, s0;
  const double st[3] = {step.rho_c, step.nu, step.a}, sv[3] = {start.rho_c, start.nu, start.a};
  for (int i = 0; i < 3; ++i)
    if (o.fit[i]) x0.push_back(sv[i]), s0.push_back(st[i]);
  auto f = [&](const std::vector<double>& x) { return collapse_quality(data, unpack(x), o.rho_min, o.rho_max); };
  // two restarts from the optimum: Nelder-Mead can stall on a flat or kinked Q
  FssResult res;
  for (int r = 0; r < 3; ++r) x0 = nelder_mead(f, x0, s0, 1e-10, 4000, &res.converged);
  res.p = unpack(x0);
  res.quality = collapse_quality(data, res.p, o.rho_min, o.rho_max, &res.points);
  return res;
}

}  // namespace thicken::analysis
