#include "apps/fss_command.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <sstream>

#include "analysis/fss_study.hpp"
#include "apps/fss_report.hpp"
#include "engine/errors.hpp"
#include "io/fss_series.hpp"
#include "io/h5.hpp"
#include "io/output_path.hpp"

namespace thicken::app {

namespace {

using analysis::FssRunAt;

std::vector<std::string> lines(const std::string& s) {
  std::vector<std::string> out;
  std::stringstream in(s);
  for (std::string l; std::getline(in, l);) out.push_back(l);
  return out;
}

// /points/<name>, one value per point, finite where `finite` says so (a summary written by hand or
// damaged is an InputError naming the column).
std::vector<double> column(const io::h5::Group& g, const FssCommandOptions& opt, const std::string& name,
                           std::size_t rows, const char* why) {
  if (!g.exists(name)) throw InputError(fmt::format("{}: /points/{}: no such column ({})", opt.summary, name, why));
  auto v = g.read<double>(name);
  if (rows != SIZE_MAX && v.size() != rows)
    throw InputError(fmt::format("{}: /points/{}: {} values, but /points/{} has {} (one per point)", opt.summary, name,
                                 v.size(), opt.rate_key, rows));
  return v;
}

// R_k and P_k are fractions, S_k and S_max_k sizes, every error >= 0: a value outside by more than
// 5 of its errors (a damaged or hand-made table: R = 5) would be fitted without a word. A missing
// value (NaN: no sample) is left out.
void check_range(const FssCommandOptions& opt, const std::string& column, const std::vector<double>& A,
                 const std::vector<double>& dA) {
  const bool fraction = column.starts_with("R_") || column.starts_with("P_");
  for (std::size_t i = 0; i < A.size(); ++i) {
    if (dA[i] < 0 || std::isinf(dA[i]))
      throw InputError(fmt::format("{}: /points/{}_error: point {} has {}, not an error (finite, >= 0)", opt.summary,
                                   column, i, dA[i]));
    const double outside = std::max(-A[i], fraction ? A[i] - 1 : 0.0);
    if (std::isfinite(A[i]) && outside > 5 * (std::isnan(dA[i]) ? 0.0 : dA[i]) + 1e-9)
      throw InputError(fmt::format("{}: /points/{}: point {} has {} +- {}, outside {} (a damaged table?)", opt.summary,
                                   column, i, A[i], dA[i], fraction ? "[0, 1] (a fraction)" : "[0, inf) (a size)"));
  }
}

// The ok rows of the table as runs: R_k with its independent snapshots, P_k, S_k and S_max_k with
// their errors, and (unless --from-table) each point's snapshot series from its output file beside
// the table. *with_series counts the runs whose series were read.
std::vector<FssRunAt> table_runs(const io::h5::File& f, const FssCommandOptions& opt, std::size_t* with_series) {
  const auto g = f.open_group("points");
  const std::string k = std::to_string(opt.k);
  const char* sweep = "a sweep summary of k-neighbour runs over the rate and system sizes";
  const auto rate = column(g, opt, opt.rate_key, SIZE_MAX, sweep);
  const auto L = column(g, opt, "L", rate.size(), sweep);
  for (std::size_t i = 0; i < rate.size(); ++i)
    if (!std::isfinite(rate[i]) || !std::isfinite(L[i]) || !(L[i] > 0))
      throw InputError(fmt::format("{}: /points/{} or /points/L: point {} has rate {} and L {} (finite, L > 0 needed)",
                                   opt.summary, opt.rate_key, i, rate[i], L[i]));
  const auto R = column(g, opt, "R_" + k, rate.size(), sweep);
  check_range(opt, "R_" + k, R, column(g, opt, "R_" + k + "_error", rate.size(), sweep));
  const auto n_eff = column(g, opt, "R_" + k + "_n_eff", rate.size(),
                            "R's independent snapshots, which a table of thicken before its binomial errors lacks: "
                            "`thicken sweep SWEEP --summary` writes the table again from the points' files");
  std::array<std::vector<double>, 3> mean, error;
  const auto ratios = analysis::fss_ratios();
  for (std::size_t q = 0; q < 3; ++q) {
    mean[q] = column(g, opt, ratios[q].column + k, rate.size(), sweep);
    error[q] = column(g, opt, ratios[q].column + k + "_error", rate.size(), sweep);
    check_range(opt, ratios[q].column + k, mean[q], error[q]);
  }
  const auto status = lines(g.attr_string("status"));
  const auto names = g.has_attr("name") ? lines(g.attr_string("name")) : std::vector<std::string>{};
  const std::filesystem::path dir = std::filesystem::path(opt.summary).parent_path();
  std::vector<FssRunAt> out;
  *with_series = 0;
  for (std::size_t i = 0; i < rate.size(); ++i) {
    if (i >= status.size() || status[i] != "ok" || !std::isfinite(R[i]) || !(n_eff[i] > 0)) continue;
    FssRunAt r{L[i], rate[i], {}};
    r.run.mean[0] = R[i], r.run.n_eff = n_eff[i];
    for (std::size_t q = 0; q < 3; ++q) r.run.mean[q + 1] = mean[q][i], r.run.error[q + 1] = error[q][i];
    if (!opt.from_table && i < names.size())
      *with_series += io::read_fss_series((dir / (names[i] + ".h5")).string(), opt.k, r.run);
    out.push_back(std::move(r));
  }
  return out;
}

}  // namespace

int fss_command(const FssCommandOptions& opt) {
  const io::h5::File f = io::h5::File::open(opt.summary);
  if (!f.exists("points"))
    throw InputError(fmt::format("{}: /points: not a sweep summary (thicken sweep writes one)", opt.summary));
  std::size_t with_series = 0;
  const auto runs = table_runs(f, opt, &with_series);
  const auto points = analysis::group_points(runs);
  const std::string k = std::to_string(opt.k);
  const auto ratios = analysis::fss_ratios();
  for (int q = 0; q < analysis::kFssColumns; ++q)
    if (const auto c = analysis::fss_curves(points, q); c.size() < 2)
      throw InputError(
          fmt::format("{}: /points: {}{} needs at least 2 system sizes with 3 finished rates each, found {}",
                      opt.summary, q == 0 ? std::string("R_") : ratios[q - 1].column, k, c.size()));
  if (const std::string why = analysis::crossing_refusal(analysis::fss_curves(points, 0)); !why.empty())
    throw InputError(fmt::format("{}: /points/R_{}: {}", opt.summary, k, why));
  analysis::FssStudyOptions so;
  so.replicas = opt.bootstrap;
  const analysis::FssStudy st = analysis::study_fss(points, so);
  if (!st.refusal.empty())
    throw InputError(fmt::format("{}: /points/{}{}: {}", opt.summary, st.refused_column, k, st.refusal));

  // Everything is known: only now is the result written, and printed.
  const std::string json =
      (std::filesystem::path(opt.summary).parent_path() / fmt::format("fss-k{}.json", opt.k)).string();
  io::check_output_path(json, "fss: its result");
  io::check_not_an_input(json, "fss: its result", {opt.summary});
  const FssReport report{opt, st, points, runs.size(), with_series};
  write_fss_json(json, report);
  print_fss(report, json);
  return 0;
}

}  // namespace thicken::app
