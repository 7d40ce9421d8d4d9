#include "analysis/fss_study.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <map>

#include "analysis/repeats.hpp"

namespace thicken::analysis {

namespace {

// Points of one rate and size (seeds) as one, by the one rule of analysis/repeats.hpp.
FssCurve combine_repeats(const FssCurve& c) {
  std::map<double, std::vector<std::size_t>> at;
  for (std::size_t i = 0; i < c.rho.size(); ++i) at[c.rho[i]].push_back(i);
  FssCurve out;
  out.L = c.L;
  for (const auto& [rho, idx] : at) {
    std::vector<double> A, dA;
    for (const auto i : idx) A.push_back(c.A[i]), dA.push_back(c.dA[i]);
    const Estimate e = thicken::analysis::combine_repeats(A, dA);
    out.rho.push_back(rho), out.A.push_back(e.mean), out.dA.push_back(e.error);
  }
  return out;
}

// A start for rate_c: where R of the largest size crosses 1/2.
double crossing_start(const std::vector<FssCurve>& d) {
  const FssCurve& c = d.back();
  for (std::size_t i = 0; i + 1 < c.rho.size(); ++i)
    if ((c.A[i] - 0.5) * (c.A[i + 1] - 0.5) <= 0) return 0.5 * (c.rho[i] + c.rho[i + 1]);
  return 0.5 * (c.rho.front() + c.rho.back());
}

// A collapse that found its rate_c outside the rates, a nu that is not a positive number, or errors
// larger than the rates' span is no result: "" or why.
std::string fit_refusal(const FssResult& fr, const std::vector<FssCurve>& R) {
  double lo = INFINITY, hi = -INFINITY;
  for (const auto& c : R) lo = std::min(lo, c.rho.front()), hi = std::max(hi, c.rho.back());
  const bool inside = fr.p.rho_c >= lo && fr.p.rho_c <= hi;
  const bool nu_ok = fr.p.nu > 0 && std::isfinite(fr.p.nu) && std::isfinite(fr.quality);
  const bool pinned = std::isfinite(fr.error.rho_c) && fr.error.rho_c <= hi - lo && std::isfinite(fr.error.nu) &&
                      fr.error.nu <= std::abs(fr.p.nu);
  if (inside && nu_ok && pinned) return "";
  return fmt::format(
      "the collapse gives rate_c {:.4g} +- {:.2g} and nu {:.4g} +- {:.2g} (quality {:.3g}) for rates "
      "{:.4g} to {:.4g}: {}; nothing written",
      fr.p.rho_c, fr.error.rho_c, fr.p.nu, fr.error.nu, fr.quality, lo, hi,
      !inside  ? "rate_c is outside the rates"
      : !nu_ok ? "nu is not a positive number"
               : "the errors are larger than the values they qualify");
}

// The exponent ratio * nu (or 1 / (ratio nu) for sigma), its error from both relative errors.
FssStudy::Exponent times_nu(double ratio, double ratio_error, const FssResult& R, bool inverse) {
  auto rel = [](double v, double e) { return v != 0 ? e / std::abs(v) : 0.0; };
  const double nu = R.p.nu;
  FssStudy::Exponent x;
  x.value = inverse ? (ratio != 0 ? 1.0 / (ratio * nu) : NAN) : ratio * nu;
  x.error = std::abs(x.value) * std::hypot(rel(nu, R.error.nu), rel(ratio, ratio_error));
  return x;
}

}  // namespace

std::vector<FssCurve> size_curves(const std::vector<double>& rate, const std::vector<double>& L,
                                  const std::vector<double>& A, const std::vector<double>& dA,
                                  const std::vector<std::string>& status) {
  std::map<double, FssCurve> by_L;
  for (std::size_t i = 0; i < rate.size(); ++i) {
    if (i >= status.size() || status[i] != "ok" || !std::isfinite(A[i]) || !std::isfinite(dA[i])) continue;
    FssCurve& c = by_L[L[i]];
    c.L = L[i];
    c.rho.push_back(rate[i]), c.A.push_back(A[i]);
    c.dA.push_back(std::max(dA[i], 1e-3 * std::abs(A[i]) + 1e-12));  // an error of 0 (R = 0 or 1 throughout)
  }
  std::vector<FssCurve> out;
  for (auto& [_, c] : by_L) {
    c = combine_repeats(c);
    if (c.rho.size() >= 3) out.push_back(std::move(c));
  }
  return out;
}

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

FssStudy study_fss(const std::vector<FssCurve>& R, std::vector<FssRatio> ratios, int bootstrap) {
  FssStudy st;
  FssOptions o;
  o.bootstrap = 0;  // the errors come from the one bootstrap below
  const double r0 = crossing_start(R), span = R.back().rho.back() - R.back().rho.front();
  const FssParams step = {0.1 * span, 0.3, 0.0};
  FssResult fr = fit_collapse(R, {r0, 1.0, 0.0}, step, o);
  FssOptions oa = o;
  oa.fit = {false, false, true};
  // One parametric bootstrap for everything: each replica refits R, then every ratio at that
  // replica's rate_c and nu, so that the ratios' errors carry the uncertainty of rate_c and nu.
  // Sums of each replica's rate_c, nu and ratios, and of their squares.
  std::vector<double> s1(ratios.size() + 2, 0.0), s2(ratios.size() + 2, 0.0);
  auto add = [&](std::size_t q, double v) { s1[q] += v, s2[q] += v * v; };
  for (int b = 0; b < bootstrap; ++b) {
    const FssResult rb = fit_collapse(redraw(R, 7 + b), fr.p, step, o);
    add(0, rb.p.rho_c), add(1, rb.p.nu);
    for (std::size_t q = 0; q < ratios.size(); ++q) {
      const auto d = redraw(ratios[q].data, 100003ull * (q + 1) + b);
      add(q + 2, fit_collapse(d, {rb.p.rho_c, rb.p.nu, 0.0}, {0, 0, 0.5}, oa).p.a);
    }
  }
  const double B = bootstrap;
  auto spread = [&](std::size_t q) {
    return B > 1 ? std::sqrt(std::max(0.0, (s2[q] - s1[q] * s1[q] / B) / (B - 1))) : 0.0;
  };
  fr.error.rho_c = spread(0), fr.error.nu = spread(1);
  st.R = fr;
  if (st.refusal = fit_refusal(fr, R); !st.refusal.empty()) {
    st.refused_column = "R_";
    return st;
  }
  for (std::size_t q = 0; q < ratios.size(); ++q) {
    FssRatio& a = ratios[q];
    a.fit = fit_collapse(a.data, {fr.p.rho_c, fr.p.nu, 0.0}, {0, 0, 0.5}, oa);
    a.fit.error.a = spread(q + 2);
    if (!std::isfinite(a.fit.p.a) || !std::isfinite(a.fit.error.a)) {
      st.refused_column = a.column;
      st.refusal = fmt::format(
          "its collapse at rate_c {:.4g}, nu {:.4g} gives no finite {} ({} +- {}); nothing "
          "written",
          fr.p.rho_c, fr.p.nu, a.name, a.fit.p.a, a.fit.error.a);
      return st;
    }
  }
  st.nu = {fr.p.nu, fr.error.nu};
  st.beta = times_nu(-ratios[0].fit.p.a, ratios[0].fit.error.a, fr, false);
  st.gamma = times_nu(ratios[1].fit.p.a, ratios[1].fit.error.a, fr, false);
  st.sigma = times_nu(ratios[2].fit.p.a, ratios[2].fit.error.a, fr, true);
  st.ratios = std::move(ratios);
  // How the R fit moves: a narrower window (the outermost rate on each side dropped), and without
  // the smallest size.
  std::vector<double> rates;
  for (const auto& c : R) rates.insert(rates.end(), c.rho.begin(), c.rho.end());
  std::sort(rates.begin(), rates.end());
  rates.erase(std::unique(rates.begin(), rates.end()), rates.end());
  if (rates.size() >= 5) {
    FssOptions q = o;  // o has no bootstrap of its own
    q.rho_min = st.narrower_min = rates[1], q.rho_max = st.narrower_max = rates[rates.size() - 2];
    st.narrower = fit_collapse(R, fr.p, step, q);
  }
  if (R.size() >= 3) {
    const std::vector<FssCurve> big(R.begin() + 1, R.end());
    st.without_smallest = fit_collapse(big, fr.p, step, o);
  }
  return st;
}

}  // namespace thicken::analysis
