#include "apps/fss_command.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "analysis/fss_study.hpp"
#include "engine/errors.hpp"
#include "io/h5.hpp"
#include "io/output_lock.hpp"
#include "io/output_path.hpp"
#include "io/replace_file.hpp"

namespace thicken::app {

namespace {

using analysis::FssCurve;

std::vector<std::string> lines(const std::string& s) {
  std::vector<std::string> out;
  std::stringstream in(s);
  for (std::string l; std::getline(in, l);) out.push_back(l);
  return out;
}

// One curve per system size (box edge L) of `column` against the rate, ok points only
// (analysis::size_curves), from the sweep table's /points.
std::vector<FssCurve> curves(const io::h5::Group& g, const std::string& summary, const std::string& rate_key,
                             const std::string& column) {
  for (const auto& c : {rate_key, std::string("L"), column, column + "_error"})
    if (!g.exists(c))
      throw InputError(
          fmt::format("{}: /points/{}: no such column (a sweep summary of k-neighbour runs over {} and "
                      "system sizes)",
                      summary, c, rate_key));
  const auto rate = g.read<double>(rate_key), L = g.read<double>("L");
  const auto A = g.read<double>(column), dA = g.read<double>(column + "_error");
  // A summary written by hand or damaged: every column one value per point, finite rates and sizes.
  for (const auto& [name, v] :
       {std::pair{std::string("L"), &L}, std::pair{column, &A}, std::pair{column + "_error", &dA}})
    if (v->size() != rate.size())
      throw InputError(fmt::format("{}: /points/{}: {} values, but /points/{} has {} (one per point)", summary, name,
                                   v->size(), rate_key, rate.size()));
  for (std::size_t i = 0; i < rate.size(); ++i)
    if (!std::isfinite(rate[i]) || !std::isfinite(L[i]) || !(L[i] > 0))
      throw InputError(fmt::format("{}: /points/{} or /points/L: point {} has rate {} and L {} (finite, L > 0 needed)",
                                   summary, rate_key, i, rate[i], L[i]));
  // R_k and P_k are fractions, S_k and S_max_k sizes, every error >= 0: a value outside by more than
  // 5 of its errors (a damaged or hand-made table: R = 5) would be fitted without a word. A missing
  // value (NaN: no sample) is left out.
  const bool fraction = column.starts_with("R_") || column.starts_with("P_");
  for (std::size_t i = 0; i < A.size(); ++i) {
    if (dA[i] < 0 || std::isinf(dA[i]))
      throw InputError(
          fmt::format("{}: /points/{}_error: point {} has {}, not an error (finite, >= 0)", summary, column, i, dA[i]));
    const double outside = std::max(-A[i], fraction ? A[i] - 1 : 0.0);
    if (std::isfinite(A[i]) && outside > 5 * (std::isnan(dA[i]) ? 0.0 : dA[i]) + 1e-9)
      throw InputError(fmt::format("{}: /points/{}: point {} has {} +- {}, outside {} (a damaged table?)", summary,
                                   column, i, A[i], dA[i], fraction ? "[0, 1] (a fraction)" : "[0, inf) (a size)"));
  }
  std::vector<FssCurve> out = analysis::size_curves(rate, L, A, dA, lines(g.attr_string("status")));
  if (out.size() < 2)
    throw InputError(fmt::format("{}: /points: {} needs at least 2 system sizes with 3 finished rates each, found {}",
                                 summary, column, out.size()));
  return out;
}

// The result for thicken plot's collapses, next to the summary: whole or not at all.
void write_json(const std::string& json, const FssCommandOptions& opt, const analysis::FssStudy& st) {
  const io::OutputLock lock(json, "fss");
  std::ofstream out(json + ".tmp");
  out << fmt::format(
      "{{\"k\": {}, \"rate_key\": \"{}\", \"rate_c\": {:.17g}, \"rate_c_error\": {:.17g}, "
      "\"nu\": {:.17g}, \"nu_error\": {:.17g}, \"quality_R\": {:.17g}",
      opt.k, opt.rate_key, st.R.p.rho_c, st.R.error.rho_c, st.R.p.nu, st.R.error.nu, st.R.quality);
  for (const auto& a : st.ratios)
    out << fmt::format(", \"a_{}\": {:.17g}, \"a_{}_error\": {:.17g}, \"quality_{}\": {:.17g}", a.column, a.fit.p.a,
                       a.column, a.fit.error.a, a.column, a.fit.quality);
  out << "}\n";
  out.close();
  if (const auto ec = !out ? std::make_error_code(std::errc::io_error) : io::replace_file(json + ".tmp", json)) {
    std::error_code ignored;
    std::filesystem::remove(json + ".tmp", ignored);
    throw IoError(fmt::format("{}: cannot write the result: {}", json, ec.message()));
  }
}

void print_study(const FssCommandOptions& opt, const analysis::FssStudy& st, const std::vector<FssCurve>& R,
                 const std::string& json) {
  const std::string k = std::to_string(opt.k);
  std::string sizes;
  for (const auto& c : R) sizes += fmt::format("{}{:.4g}", sizes.empty() ? "" : ", ", c.L);
  std::printf("fss %s: k = %d, %zu sizes (L %s)\n", opt.summary.c_str(), opt.k, R.size(), sizes.c_str());
  const analysis::FssResult& fr = st.R;
  std::printf("  R_%d:     rate_c %.5g +- %.2g   nu %.4g +- %.2g   quality %.3g (%lld points)%s\n", opt.k, fr.p.rho_c,
              fr.error.rho_c, fr.p.nu, fr.error.nu, fr.quality, static_cast<long long>(fr.points),
              fr.converged ? "" : "  (Nelder-Mead did not converge)");
  for (const auto& a : st.ratios)
    std::printf("  %-8s %-13s %.4g +- %.2g   quality %.3g (%lld points)\n", (a.column + k).c_str(), a.name.c_str(),
                a.sign * a.fit.p.a, a.fit.error.a, a.fit.quality, static_cast<long long>(a.fit.points));
  std::printf("  exponents: nu %.4g +- %.2g, beta %.4g +- %.2g, gamma %.4g +- %.2g, sigma %.4g +- %.2g\n", st.nu.value,
              st.nu.error, st.beta.value, st.beta.error, st.gamma.value, st.gamma.error, st.sigma.value,
              st.sigma.error);
  std::printf("  (errors: parametric bootstrap, %d refits; exponents' errors combine nu's and the ratio's)\n",
              opt.bootstrap);
  std::printf("  written: %s\n", json.c_str());
  if (const auto& w = st.narrower)
    std::printf("  window %.4g..%.4g: rate_c %.5g, nu %.4g, quality %.3g\n", st.narrower_min, st.narrower_max,
                w->p.rho_c, w->p.nu, w->quality);
  if (const auto& w = st.without_smallest)
    std::printf("  without L = %.4g: rate_c %.5g, nu %.4g, quality %.3g\n", R.front().L, w->p.rho_c, w->p.nu,
                w->quality);
}

}  // namespace

int fss_command(const FssCommandOptions& opt) {
  const io::h5::File f = io::h5::File::open(opt.summary);
  if (!f.exists("points"))
    throw InputError(fmt::format("{}: /points: not a sweep summary (thicken sweep writes one)", opt.summary));
  const auto g = f.open_group("points");
  const std::string k = std::to_string(opt.k);
  const auto R = curves(g, opt.summary, opt.rate_key, "R_" + k);
  if (const std::string why = analysis::crossing_refusal(R); !why.empty())
    throw InputError(fmt::format("{}: /points/R_{}: {}", opt.summary, k, why));
  std::vector<analysis::FssRatio> ratios = analysis::fss_ratios();
  for (auto& a : ratios) a.data = curves(g, opt.summary, opt.rate_key, a.column + k);
  const analysis::FssStudy st = analysis::study_fss(R, std::move(ratios), opt.bootstrap);
  if (!st.refusal.empty())
    throw InputError(fmt::format("{}: /points/{}{}: {}", opt.summary, st.refused_column, k, st.refusal));

  // Everything is known: only now is the result written, and printed.
  const std::string json =
      (std::filesystem::path(opt.summary).parent_path() / fmt::format("fss-k{}.json", opt.k)).string();
  io::check_output_path(json, "fss: its result");
  io::check_not_an_input(json, "fss: its result", {opt.summary});
  write_json(json, opt, st);
  print_study(opt, st, R, json);
  return 0;
}

}  // namespace thicken::app
