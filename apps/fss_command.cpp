#include "apps/fss_command.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "analysis/fss.hpp"
#include "analysis/repeats.hpp"
#include "engine/errors.hpp"
#include "io/h5.hpp"
#include "io/output_lock.hpp"
#include "io/output_path.hpp"
#include "io/replace_file.hpp"

namespace thicken::app {

namespace {

using analysis::FssCurve;
using analysis::FssOptions;
using analysis::FssParams;
using analysis::FssResult;

std::vector<std::string> lines(const std::string& s) {
  std::vector<std::string> out;
  std::stringstream in(s);
  for (std::string l; std::getline(in, l);) out.push_back(l);
  return out;
}

// Points of one rate and size (seeds) as one, by the one rule of analysis/repeats.hpp.
FssCurve combine_repeats(const FssCurve& c) {
  std::map<double, std::vector<std::size_t>> at;
  for (std::size_t i = 0; i < c.rho.size(); ++i) at[c.rho[i]].push_back(i);
  FssCurve out;
  out.L = c.L;
  for (const auto& [rho, idx] : at) {
    std::vector<double> A, dA;
    for (const auto i : idx) A.push_back(c.A[i]), dA.push_back(c.dA[i]);
    const analysis::Estimate e = analysis::combine_repeats(A, dA);
    out.rho.push_back(rho), out.A.push_back(e.mean), out.dA.push_back(e.error);
  }
  return out;
}

// One curve per system size (box edge L) of `column` against the rate, ok points only.
std::vector<FssCurve> curves(const io::h5::Group& g, const std::string& summary, const std::string& rate_key,
                             const std::string& column) {
  for (const auto& c : {rate_key, std::string("L"), column, column + "_error"})
    if (!g.exists(c))
      throw InputError(fmt::format("{}: /points/{}: no such column (a sweep summary of k-neighbour runs over {} and "
                                   "system sizes)",
                                   summary, c, rate_key));
  const auto rate = g.read<double>(rate_key), L = g.read<double>("L");
  const auto A = g.read<double>(column), dA = g.read<double>(column + "_error");
  const auto status = lines(g.attr_string("status"));
  // A summary written by hand or damaged: every column one value per point, finite rates and sizes.
  for (const auto& [name, v] : {std::pair{std::string("L"), &L}, std::pair{column, &A}, std::pair{column + "_error", &dA}})
    if (v->size() != rate.size())
      throw InputError(fmt::format("{}: /points/{}: {} values, but /points/{} has {} (one per point)", summary, name,
                                   v->size(), rate_key, rate.size()));
  for (std::size_t i = 0; i < rate.size(); ++i)
    if (!std::isfinite(rate[i]) || !std::isfinite(L[i]) || !(L[i] > 0))
      throw InputError(fmt::format("{}: /points/{} or /points/L: point {} has rate {} and L {} (finite, L > 0 needed)",
                                   summary, rate_key, i, rate[i], L[i]));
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
  if (out.size() < 2)
    throw InputError(fmt::format("{}: /points: {} needs at least 2 system sizes with 3 finished rates each, found {}",
                                 summary, column, out.size()));
  return out;
}

// A start for rate_c: where R of the largest size crosses 1/2.
double crossing_start(const std::vector<FssCurve>& d) {
  const FssCurve& c = d.back();
  for (std::size_t i = 0; i + 1 < c.rho.size(); ++i)
    if ((c.A[i] - 0.5) * (c.A[i + 1] - 0.5) <= 0) return 0.5 * (c.rho[i] + c.rho[i + 1]);
  return 0.5 * (c.rho.front() + c.rho.back());
}

// rate_c is where R of the sizes crosses 1/2: without at least two sizes whose R takes values on
// both sides of it there is no crossing, and a collapse "fit" is noise (R = 0 everywhere gave rate_c
// 5 +- 1.2e4). Refused, naming the sizes and the range R stays in.
void check_crossing(const std::vector<FssCurve>& R, const std::string& summary, const std::string& column) {
  std::size_t crossing = 0;
  std::string ranges;
  for (const auto& c : R) {
    const auto [lo, hi] = std::minmax_element(c.A.begin(), c.A.end());
    crossing += *lo <= 0.5 && *hi >= 0.5 && *lo < *hi;
    ranges += fmt::format("{}L = {:.4g}: {:.3g} to {:.3g}", ranges.empty() ? "" : ", ", c.L, *lo, *hi);
  }
  if (crossing < 2)
    throw InputError(fmt::format("{}: /points/{}: no crossing: {} of the {} sizes takes values on both sides of 1/2 "
                                 "({}), so the rates do not bracket a transition and there is no rate_c to fit; "
                                 "nothing written",
                                 summary, column, crossing, R.size(), ranges));
}

// A collapse that found its rate_c outside the rates, a nu that is not a positive number, or errors
// larger than the rates' span is no result: refused rather than printed and written.
void check_fit(const FssResult& fr, const std::vector<FssCurve>& R, const std::string& summary, const std::string& column) {
  double lo = INFINITY, hi = -INFINITY;
  for (const auto& c : R) lo = std::min(lo, c.rho.front()), hi = std::max(hi, c.rho.back());
  const bool inside = fr.p.rho_c >= lo && fr.p.rho_c <= hi;
  const bool nu_ok = fr.p.nu > 0 && std::isfinite(fr.p.nu) && std::isfinite(fr.quality);
  const bool pinned = std::isfinite(fr.error.rho_c) && fr.error.rho_c <= hi - lo && std::isfinite(fr.error.nu) &&
                      fr.error.nu <= std::abs(fr.p.nu);
  if (!inside || !nu_ok || !pinned)
    throw InputError(fmt::format("{}: /points/{}: the collapse gives rate_c {:.4g} +- {:.2g} and nu {:.4g} +- {:.2g} "
                                 "(quality {:.3g}) for rates {:.4g} to {:.4g}: {}; nothing written",
                                 summary, column, fr.p.rho_c, fr.error.rho_c, fr.p.nu, fr.error.nu, fr.quality, lo, hi,
                                 !inside ? "rate_c is outside the rates"
                                 : !nu_ok ? "nu is not a positive number"
                                          : "the errors are larger than the values they qualify"));
}

}  // namespace

int fss_command(const FssCommandOptions& opt) {
  const io::h5::File f = io::h5::File::open(opt.summary);
  if (!f.exists("points")) throw InputError(fmt::format("{}: /points: not a sweep summary (thicken sweep writes one)", opt.summary));
  const auto g = f.open_group("points");
  const std::string k = std::to_string(opt.k);
  const auto R = curves(g, opt.summary, opt.rate_key, "R_" + k);
  check_crossing(R, opt.summary, "R_" + k);
  FssOptions o;
  o.bootstrap = 0;  // the errors come from the one bootstrap below
  const double r0 = crossing_start(R), span = R.back().rho.back() - R.back().rho.front();
  FssResult fr = analysis::fit_collapse(R, {r0, 1.0, 0.0}, {0.1 * span, 0.3, 0.0}, o);
  // P L^(beta/nu), S L^(-gamma/nu), S_max L^(-d_f) at rate_c and nu: y = L^(-a) A gives a = -beta/nu,
  // gamma/nu and d_f = 1/(sigma nu)
  FssOptions oa = o;
  oa.fit = {false, false, true};
  struct Amp { const char* column; const char* name; double sign; FssResult r; };
  std::vector<Amp> amps = {{"P_", "beta/nu", -1, {}}, {"S_", "gamma/nu", 1, {}}, {"S_max_", "1/(sigma nu)", 1, {}}};
  std::vector<std::vector<FssCurve>> amp_data;
  for (auto& a : amps) amp_data.push_back(curves(g, opt.summary, opt.rate_key, a.column + k));
  // One parametric bootstrap for everything: each replica refits R, then every ratio at that
  // replica's rate_c and nu, so that the ratios' errors carry the uncertainty of rate_c and nu.
  // Sums of each replica's rate_c, nu and ratios, and of their squares.
  std::vector<double> s1(amps.size() + 2, 0.0), s2(amps.size() + 2, 0.0);
  auto add = [&](std::size_t q, double v) { s1[q] += v, s2[q] += v * v; };
  for (int b = 0; b < opt.bootstrap; ++b) {
    const FssResult rb = analysis::fit_collapse(analysis::redraw(R, 7 + b), fr.p, {0.1 * span, 0.3, 0.0}, o);
    add(0, rb.p.rho_c), add(1, rb.p.nu);
    for (std::size_t q = 0; q < amps.size(); ++q) {
      const auto d = analysis::redraw(amp_data[q], 100003ull * (q + 1) + b);
      add(q + 2, analysis::fit_collapse(d, {rb.p.rho_c, rb.p.nu, 0.0}, {0, 0, 0.5}, oa).p.a);
    }
  }
  const double B = opt.bootstrap;
  auto spread = [&](std::size_t q) { return B > 1 ? std::sqrt(std::max(0.0, (s2[q] - s1[q] * s1[q] / B) / (B - 1))) : 0.0; };
  fr.error.rho_c = spread(0), fr.error.nu = spread(1);
  check_fit(fr, R, opt.summary, "R_" + k);
  for (std::size_t q = 0; q < amps.size(); ++q) {
    auto& a = amps[q];
    a.r = analysis::fit_collapse(amp_data[q], {fr.p.rho_c, fr.p.nu, 0.0}, {0, 0, 0.5}, oa);
    a.r.error.a = spread(q + 2);
    if (!std::isfinite(a.r.p.a) || !std::isfinite(a.r.error.a))
      throw InputError(fmt::format("{}: /points/{}{}: its collapse at rate_c {:.4g}, nu {:.4g} gives no finite {} ({} +- "
                                   "{}); nothing written",
                                   opt.summary, a.column, k, fr.p.rho_c, fr.p.nu, a.name, a.r.p.a, a.r.error.a));
  }
  auto rel = [](double v, double e) { return v != 0 ? e / std::abs(v) : 0.0; };
  const double nu = fr.p.nu, dnu = rel(nu, fr.error.nu);
  const double bn = -amps[0].r.p.a, gn = amps[1].r.p.a, sn = amps[2].r.p.a;
  const double beta = bn * nu, gamma = gn * nu, sigma = sn != 0 ? 1.0 / (sn * nu) : NAN;

  // Everything is known: only now is the result written (for thicken plot's collapses, next to the
  // summary), whole or not at all, and printed.
  const std::string json = (std::filesystem::path(opt.summary).parent_path() / fmt::format("fss-k{}.json", opt.k)).string();
  io::check_output_path(json, "fss: its result");
  io::check_not_an_input(json, "fss: its result", {opt.summary});
  {
    const io::OutputLock lock(json, "fss");
    std::ofstream out(json + ".tmp");
    out << fmt::format("{{\"k\": {}, \"rate_key\": \"{}\", \"rate_c\": {:.17g}, \"rate_c_error\": {:.17g}, "
                       "\"nu\": {:.17g}, \"nu_error\": {:.17g}, \"quality_R\": {:.17g}",
                       opt.k, opt.rate_key, fr.p.rho_c, fr.error.rho_c, nu, fr.error.nu, fr.quality);
    for (const auto& a : amps)
      out << fmt::format(", \"a_{}\": {:.17g}, \"a_{}_error\": {:.17g}, \"quality_{}\": {:.17g}", a.column, a.r.p.a,
                         a.column, a.r.error.a, a.column, a.r.quality);
    out << "}\n";
    out.close();
    if (const auto ec = !out ? std::make_error_code(std::errc::io_error) : io::replace_file(json + ".tmp", json)) {
      std::error_code ignored;
      std::filesystem::remove(json + ".tmp", ignored);
      throw IoError(fmt::format("{}: cannot write the result: {}", json, ec.message()));
    }
  }
  std::printf("fss %s: k = %d, %zu sizes (L %s)\n", opt.summary.c_str(), opt.k, R.size(), [&] {
    std::string s;
    for (const auto& c : R) s += fmt::format("{}{:.4g}", s.empty() ? "" : ", ", c.L);
    return s;
  }().c_str());
  std::printf("  R_%d:     rate_c %.5g +- %.2g   nu %.4g +- %.2g   quality %.3g (%lld points)%s\n", opt.k, fr.p.rho_c,
              fr.error.rho_c, fr.p.nu, fr.error.nu, fr.quality, static_cast<long long>(fr.points),
              fr.converged ? "" : "  (Nelder-Mead did not converge)");
  for (const auto& a : amps)
    std::printf("  %-8s %-13s %.4g +- %.2g   quality %.3g (%lld points)\n", (a.column + k).c_str(), a.name,
                a.sign * a.r.p.a, a.r.error.a, a.r.quality, static_cast<long long>(a.r.points));
  std::printf("  exponents: nu %.4g +- %.2g, beta %.4g +- %.2g, gamma %.4g +- %.2g, sigma %.4g +- %.2g\n", nu,
              fr.error.nu, beta, std::abs(beta) * std::hypot(dnu, rel(bn, amps[0].r.error.a)), gamma,
              std::abs(gamma) * std::hypot(dnu, rel(gn, amps[1].r.error.a)), sigma,
              std::abs(sigma) * std::hypot(dnu, rel(sn, amps[2].r.error.a)));
  std::printf("  (errors: parametric bootstrap, %d refits; exponents' errors combine nu's and the ratio's)\n",
              opt.bootstrap);
  std::printf("  written: %s\n", json.c_str());
  // How the R fit moves: a narrower window (the outermost rate on each side dropped), and without
  // the smallest size.
  FssOptions q = o;  // o has no bootstrap of its own
  std::vector<double> rates;
  for (const auto& c : R) rates.insert(rates.end(), c.rho.begin(), c.rho.end());
  std::sort(rates.begin(), rates.end());
  rates.erase(std::unique(rates.begin(), rates.end()), rates.end());
  if (rates.size() >= 5) {
    q.rho_min = rates[1], q.rho_max = rates[rates.size() - 2];
    const FssResult w = analysis::fit_collapse(R, fr.p, {0.1 * span, 0.3, 0.0}, q);
    std::printf("  window %.4g..%.4g: rate_c %.5g, nu %.4g, quality %.3g\n", q.rho_min, q.rho_max, w.p.rho_c,
                w.p.nu, w.quality);
  }
  if (R.size() >= 3) {
    const std::vector<FssCurve> big(R.begin() + 1, R.end());
    const FssResult w = analysis::fit_collapse(big, fr.p, {0.1 * span, 0.3, 0.0}, o);
    std::printf("  without L = %.4g: rate_c %.5g, nu %.4g, quality %.3g\n", R.front().L, w.p.rho_c, w.p.nu,
                w.quality);
  }
  return 0;
}

}  // namespace thicken::app
