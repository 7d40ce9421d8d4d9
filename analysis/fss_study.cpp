#include "analysis/fss_study.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>

namespace thicken::analysis {

namespace {

// What one fit of the study gives: rate_c, nu, a of P, S and S_max, beta, gamma, sigma and the
// hyperscaling sum, in the order of FssStudy's values.
constexpr int kValues = 9;
using Values = std::array<double, kValues>;

// Where the collapse of R starts: the best of a scan of Q over rate_c in the rates where some size's
// R passes 1/2 and nu from 0.25 to 4, which the simplex then refines from steps of the scan's
// spacing. A simplex alone, started far from the answer with a step of the rates' span, stalls on
// the kinks of Q (where points enter or leave the bracketing of another size).
struct Start {
  FssParams p, step;
};
Start scan_start(const std::vector<FssCurve>& R, const std::vector<FssCurve>& fitted) {
  double a = INFINITY, z = -INFINITY;
  for (const auto& c : R)
    for (std::size_t i = 0; i + 1 < c.rho.size(); ++i)
      if ((c.A[i] - 0.5) * (c.A[i + 1] - 0.5) <= 0 && c.A[i] != c.A[i + 1])
        a = std::min(a, c.rho[i]), z = std::max(z, c.rho[i + 1]);
  if (!(a < z)) a = R.front().rho.front(), z = R.front().rho.back();
  constexpr int kRates = 16, kNus = 16;
  const double dr = (z - a) / kRates, dl = std::log(16.0) / kNus;
  Start s{{0.5 * (a + z), 1.0, 0.0}, {dr, 0.15, 0.0}};
  double best = INFINITY;
  for (int i = 0; i <= kRates; ++i)
    for (int j = 0; j <= kNus; ++j) {
      const FssParams p{a + dr * i, 0.25 * std::exp(dl * j), 0.0};
      const double q = collapse_quality(fitted, p, -1e300, 1e300);
      if (q < best) best = q, s.p = p, s.step = {dr, p.nu * dl, 0.0};
    }
  return s;
}

struct Fit {
  FssResult R;
  std::array<FssResult, 3> a;
  bool ok = false;  // R's collapse gave a finite rate_c and a positive nu
};

// R's collapse from its own start, then each ratio at that rate_c and nu: the one procedure for the
// measurements, every replica and every variant.
Fit fit_study(const std::vector<FssPoint>& points, bool ratios) {
  Fit f;
  for (auto& a : f.a) a.p.a = NAN;
  const auto R = fss_curves(points, 0);
  if (R.size() < 2) return f;
  const auto fitted = logit_curves(points);
  const Start s = scan_start(R, fitted);
  f.R = fit_collapse(fitted, s.p, s.step, {});
  f.ok = std::isfinite(f.R.p.rho_c) && f.R.p.nu > 0 && std::isfinite(f.R.p.nu) && std::isfinite(f.R.quality);
  if (!f.ok || !ratios) return f;
  FssOptions oa;
  oa.fit = {false, false, true};
  for (int q = 0; q < 3; ++q) {
    const auto d = fss_curves(points, q + 1);
    if (d.size() < 2) continue;
    // a from the best of a scan over -4..6 (Q of a peak between grid points has several minima)
    FssParams p{f.R.p.rho_c, f.R.p.nu, 0.0};
    double best = INFINITY, a0 = 0.0;
    for (int i = 0; i <= 100; ++i) {
      p.a = -4.0 + 0.1 * i;
      if (const double q2 = collapse_quality(d, p, -1e300, 1e300); q2 < best) best = q2, a0 = p.a;
    }
    f.a[q] = fit_collapse(d, {f.R.p.rho_c, f.R.p.nu, a0}, {0, 0, 0.1}, oa);
  }
  return f;
}

// y = L^(-a) A: a_P = -beta/nu, a_S = gamma/nu, a_Smax = 1/(sigma nu).
Values values_of(const Fit& f) {
  Values v;
  v.fill(NAN);
  if (!f.ok) return v;
  const double nu = f.R.p.nu, aP = f.a[0].p.a, aS = f.a[1].p.a, aM = f.a[2].p.a;
  v = {f.R.p.rho_c, nu, aP, aS, aM, -aP * nu, aS * nu, 1.0 / (aM * nu), -2.0 * aP + aS};
  return v;
}

double normal_cdf(double z) { return 0.5 * std::erfc(-z / std::sqrt(2.0)); }
double normal_quantile(double p) {  // by bisection: two calls per value, no need for speed
  double lo = -40, hi = 40;
  for (int i = 0; i < 100; ++i) (normal_cdf(0.5 * (lo + hi)) < p ? lo : hi) = 0.5 * (lo + hi);
  return 0.5 * (lo + hi);
}

// The p-quantile of sorted values, linear between order statistics.
double quantile(const std::vector<double>& s, double p) {
  if (s.empty()) return NAN;
  const double x = p * double(s.size() - 1);
  const std::size_t i = static_cast<std::size_t>(x);
  return i + 1 < s.size() ? s[i] + (x - double(i)) * (s[i + 1] - s[i]) : s.back();
}

// Efron's bias-corrected percentile interval (Efron 1981; Efron & Tibshirani, "An Introduction to
// the Bootstrap", 14.3) from the sorted replicas: with z0 = Phi^-1(fraction of replicas below the
// value), the Phi(2 z0 -+ 1) quantiles. A collapse on a coarse grid is biased and its replicas
// skewed (nu's to large values), and the plain 16th-84th percentiles then miss the truth too often
// (docs/science.md).
void bias_corrected_interval(const std::vector<double>& rep, FssValue& v) {
  v.median = quantile(rep, 0.5);
  if (rep.empty() || !std::isfinite(v.value)) return;
  const double B = double(rep.size());
  const double below = double(std::lower_bound(rep.begin(), rep.end(), v.value) - rep.begin());
  const double z0 = normal_quantile(std::clamp((below + 0.5) / (B + 1.0), 0.5 / B, 1.0 - 0.5 / B));
  v.lo = quantile(rep, normal_cdf(2.0 * z0 - 1.0)), v.hi = quantile(rep, normal_cdf(2.0 * z0 + 1.0));
  // Nearly all replicas on one side (|z0| large, a fit with several minima): the quantiles crowd
  // into that side's tail, and the interval would leave out the value itself.
  v.lo = std::min(v.lo, v.value), v.hi = std::max(v.hi, v.value);
}

std::vector<FssPoint> in_rates(const std::vector<FssPoint>& points, double lo, double hi) {
  std::vector<FssPoint> out;
  for (const auto& p : points)
    if (p.rate >= lo && p.rate <= hi) out.push_back(p);
  return out;
}

std::vector<FssPoint> without_L(const std::vector<FssPoint>& points, double L) {
  std::vector<FssPoint> out;
  for (const auto& p : points)
    if (p.L != L) out.push_back(p);
  return out;
}

// A collapse that found its rate_c outside the rates, a nu that is not a positive number, or errors
// larger than the rates' span is no result: "" or why.
std::string fit_refusal(const FssStudy& st, const std::vector<FssCurve>& R) {
  double lo = INFINITY, hi = -INFINITY;
  for (const auto& c : R) lo = std::min(lo, c.rho.front()), hi = std::max(hi, c.rho.back());
  const FssResult& fr = st.R;
  const double erc = st.rate_c.error(), enu = st.nu.error();
  const bool inside = fr.p.rho_c >= lo && fr.p.rho_c <= hi;
  const bool nu_ok = fr.p.nu > 0 && std::isfinite(fr.p.nu) && std::isfinite(fr.quality);
  const bool pinned = std::isfinite(erc) && erc <= hi - lo && std::isfinite(enu) && enu <= std::abs(fr.p.nu);
  if (inside && nu_ok && pinned) return "";
  return fmt::format(
      "the collapse gives rate_c {:.4g} +- {:.2g} and nu {:.4g} +- {:.2g} (quality {:.3g}) for rates "
      "{:.4g} to {:.4g}: {}; nothing written",
      fr.p.rho_c, erc, fr.p.nu, enu, fr.quality, lo, hi,
      !inside  ? "rate_c is outside the rates"
      : !nu_ok ? "nu is not a positive number"
               : "the errors are larger than the values they qualify");
}

}  // namespace

// rate_c is where R of the sizes crosses 1/2: without at least two sizes whose R takes values on
// both sides of it there is no crossing, and a collapse "fit" is noise (R = 0 everywhere gave rate_c
// 5 +- 1.2e4).
std::string crossing_refusal(const std::vector<FssCurve>& R) {
  std::size_t crossing = 0;
  std::string ranges;
  for (const auto& c : R) {
    const auto [lo, hi] = std::minmax_element(c.A.begin(), c.A.end());
    crossing += *lo <= 0.5 && *hi >= 0.5 && *lo < *hi;
    ranges += fmt::format("{}L = {:.4g}: {:.3g} to {:.3g}", ranges.empty() ? "" : ", ", c.L, *lo, *hi);
  }
  if (crossing >= 2) return "";
  return fmt::format(
      "no crossing: {} of the {} sizes takes values on both sides of 1/2 ({}), so the rates do not "
      "bracket a transition and there is no rate_c to fit; nothing written",
      crossing, R.size(), ranges);
}

// P L^(beta/nu), S L^(-gamma/nu), S_max L^(-d_f) at rate_c and nu: y = L^(-a) A gives a = -beta/nu,
// gamma/nu and d_f = 1/(sigma nu).
std::vector<FssRatio> fss_ratios() {
  return {{"P_", "beta/nu", -1, {}, {}}, {"S_", "gamma/nu", 1, {}, {}}, {"S_max_", "1/(sigma nu)", 1, {}, {}}};
}

FssStudy study_fss(const std::vector<FssPoint>& points, const FssStudyOptions& o) {
  FssStudy st;
  const Fit main = fit_study(points, o.ratios);
  st.R = main.R;
  const Values v = values_of(main);
  std::array<FssValue*, kValues> out{&st.rate_c, &st.nu,    nullptr,   nullptr,         nullptr,
                                     &st.beta,   &st.gamma, &st.sigma, &st.hyperscaling};
  if (o.ratios) st.ratios = fss_ratios();
  for (std::size_t q = 0; q < st.ratios.size(); ++q) st.ratios[q].fit = main.a[q], out[2 + q] = &st.ratios[q].a;
  for (int i = 0; i < kValues; ++i)
    if (out[i]) out[i]->value = v[i];

  // Replicas of the measurements, each fitted from its own start.
  std::mt19937_64 rng(o.seed);
  std::array<std::vector<double>, kValues> rep;
  for (int b = 0; b < o.replicas; ++b) {
    const Fit f = fit_study(resample_points(points, rng), o.ratios);
    st.failed += !f.ok;
    const Values w = values_of(f);
    for (int i = 0; i < kValues; ++i)
      if (std::isfinite(w[i])) rep[i].push_back(w[i]);
  }
  st.replicas = o.replicas;
  for (int i = 0; i < kValues; ++i) {
    if (!out[i]) continue;
    std::sort(rep[i].begin(), rep[i].end());
    bias_corrected_interval(rep[i], *out[i]);
  }
  const auto R = fss_curves(points, 0);
  if (st.refusal = fit_refusal(st, R); !st.refusal.empty()) {
    st.refused_column = "R_";
    return st;
  }
  for (const auto& a : st.ratios) {
    if (!std::isfinite(a.a.value) || !std::isfinite(a.a.error())) {
      st.refused_column = a.column;
      st.refusal = fmt::format(
          "its collapse at rate_c {:.4g}, nu {:.4g} gives no finite {} ({} +- {}); nothing "
          "written",
          st.R.p.rho_c, st.R.p.nu, a.name, a.a.value, a.a.error());
      return st;
    }
  }
  if (!o.spreads) return st;

  // Systematic spread: windows of rates (the one or two outermost dropped on either side), and
  // without the smallest size.
  std::vector<double> rates, sizes;
  for (const auto& p : points) rates.push_back(p.rate), sizes.push_back(p.L);
  for (auto* s : {&rates, &sizes}) {
    std::sort(s->begin(), s->end());
    s->erase(std::unique(s->begin(), s->end()), s->end());
  }
  auto refit = [&](const std::vector<FssPoint>& sub, const std::string& what) {
    FssVariant var{what, NAN, NAN, false};
    Values w;
    w.fill(NAN);
    const auto Rs = fss_curves(sub, 0);
    if (Rs.size() >= 2 && crossing_refusal(Rs).empty()) {
      const Fit f = fit_study(sub, o.ratios);
      w = values_of(f);
      var = {what, w[0], w[1], f.ok};
    }
    st.variants.push_back(var);
    return w;
  };
  for (int lo = 0; lo <= 2; ++lo)
    for (int hi = 0; hi <= 2; ++hi) {
      if ((lo == 0 && hi == 0) || rates.size() < std::size_t(lo + hi + 3)) continue;
      const double a = rates[lo], z = rates[rates.size() - 1 - hi];
      const Values w = refit(in_rates(points, a, z), fmt::format("rates {:.4g}..{:.4g}", a, z));
      for (int i = 0; i < kValues; ++i)
        if (out[i] && std::isfinite(w[i])) {
          const double d = std::abs(w[i] - v[i]);
          out[i]->windows = std::isfinite(out[i]->windows) ? std::max(out[i]->windows, d) : d;
        }
    }
  if (sizes.size() >= 3) {
    const Values w = refit(without_L(points, sizes.front()), fmt::format("without L = {:.4g}", sizes.front()));
    for (int i = 0; i < kValues; ++i)
      if (out[i]) out[i]->without_smallest = w[i] - v[i];
  }
  return st;
}

}  // namespace thicken::analysis
