#include "apps/fss_report.hpp"

#include <fmt/format.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>

#include "analysis/json.hpp"
#include "engine/errors.hpp"
#include "io/output_lock.hpp"
#include "io/replace_file.hpp"

namespace thicken::app {

namespace {

using analysis::FssValue;

// A value as a ratio sign * a: its interval turns round when the sign is negative.
FssValue signed_value(const FssValue& a, double sign) {
  FssValue v = a;
  v.value *= sign, v.median *= sign, v.without_smallest *= sign;
  v.lo = sign > 0 ? a.lo * sign : a.hi * sign, v.hi = sign > 0 ? a.hi * sign : a.lo * sign;
  return v;
}

void json_value(analysis::JsonWriter& w, const std::string& name, const FssValue& v) {
  w.field(name, v.value).field(name + "_error", v.error()).field(name + "_lo", v.lo).field(name + "_hi", v.hi);
  w.field(name + "_windows", v.windows).field(name + "_without_smallest", v.without_smallest);
}

std::string num(double v, int digits = 4) { return std::isfinite(v) ? fmt::format("{:.{}g}", v, digits) : "-"; }

void print_value(const std::string& name, const FssValue& v) {
  std::printf("  %-22s %-9s %-8s %-22s %-9s %s\n", name.c_str(), num(v.value, 5).c_str(), num(v.error(), 2).c_str(),
              (num(v.lo) + " .. " + num(v.hi)).c_str(), num(v.windows, 2).c_str(),
              std::isfinite(v.without_smallest) ? fmt::format("{:+.2g}", v.without_smallest).c_str() : "-");
}

double smallest_L(const FssReport& r) { return r.points.empty() ? NAN : r.points.front().L; }

}  // namespace

void write_fss_json(const std::string& path, const FssReport& r) {
  const io::OutputLock lock(path, "fss");
  std::ofstream out(path + ".tmp");
  analysis::JsonWriter w(out);
  const analysis::FssStudy& st = r.st;
  w.begin_object();
  w.field("k", r.opt.k).field("rate_key", std::string_view(r.opt.rate_key));
  json_value(w, "rate_c", st.rate_c);
  json_value(w, "nu", st.nu);
  w.field("quality_R", st.R.quality).field("points_R", st.R.points);
  for (const auto& a : st.ratios) {
    json_value(w, "a_" + a.column, a.a);
    w.field("quality_" + a.column, a.fit.quality);
  }
  json_value(w, "beta", st.beta);
  json_value(w, "gamma", st.gamma);
  json_value(w, "sigma", st.sigma);
  json_value(w, "hyperscaling", st.hyperscaling);  // 2 beta/nu + gamma/nu, d = 3 if it holds
  w.field("interval", "68 %: bias-corrected percentiles of the replicas (Efron)");
  w.field("replicas", st.replicas).field("replicas_failed", st.failed);
  w.field("runs", static_cast<std::int64_t>(r.runs)).field("runs_by_blocks", static_cast<std::int64_t>(r.with_series));
  w.field("smallest_L", smallest_L(r));
  w.key("variants").begin_array();
  for (const auto& v : st.variants) {
    w.begin_object().field("what", std::string_view(v.what)).field("rate_c", v.rate_c).field("nu", v.nu);
    w.field("used", v.used).end_object();
  }
  w.end_array().end_object();
  out << "\n";
  out.close();
  if (const auto ec = !out ? std::make_error_code(std::errc::io_error) : io::replace_file(path + ".tmp", path)) {
    std::error_code ignored;
    std::filesystem::remove(path + ".tmp", ignored);
    throw IoError(fmt::format("{}: cannot write the result: {}", path, ec.message()));
  }
}

void print_fss(const FssReport& r, const std::string& json) {
  const analysis::FssStudy& st = r.st;
  const std::string k = std::to_string(r.opt.k);
  std::string sizes;
  double last = NAN;
  std::size_t n_sizes = 0;
  for (const auto& p : r.points)
    if (p.L != last) sizes += fmt::format("{}{:.4g}", sizes.empty() ? "" : ", ", p.L), last = p.L, ++n_sizes;
  std::printf("fss %s: k = %d, %zu sizes (L %s), %zu points of %zu runs\n", r.opt.summary.c_str(), r.opt.k, n_sizes,
              sizes.c_str(), r.points.size(), r.runs);
  std::printf("  collapse quality: R_%s %.3g (%lld points)%s", k.c_str(), st.R.quality,
              static_cast<long long>(st.R.points), st.R.converged ? "" : " (Nelder-Mead did not converge)");
  for (const auto& a : st.ratios)
    std::printf(", %s%s %.3g (%lld)", a.column.c_str(), k.c_str(), a.fit.quality, static_cast<long long>(a.fit.points));
  std::printf("\n  %-22s %-9s %-8s %-22s %-9s %s\n", "", "value", "error", "68 % interval", "windows",
              fmt::format("without L = {:.4g}", smallest_L(r)).c_str());
  print_value("rate_c", st.rate_c);
  print_value("nu", st.nu);
  for (const auto& a : st.ratios) print_value(a.name + " (" + a.column + k + ")", signed_value(a.a, a.sign));
  print_value("beta", st.beta);
  print_value("gamma", st.gamma);
  print_value("sigma", st.sigma);
  print_value("2 beta/nu + gamma/nu", st.hyperscaling);
  const FssValue& h = st.hyperscaling;
  std::printf("  hyperscaling: 2 beta/nu + gamma/nu = d = 3 if it holds; %s\n",
              h.error() > 0 ? fmt::format("{:+.2g} errors from 3", (h.value - 3.0) / h.error()).c_str() : "no error");
  std::printf(
      "  errors: 68 %% intervals of %d replicas (bias-corrected percentiles), each refitted from its own start "
      "(%d failed, left out);\n    resampled: %zu of %zu runs by blocks of their snapshot series, the others from "
      "the table (R binomial in its n_eff\n    snapshots, P, S, S_max Gaussian), the seeds of a point with "
      "replacement; R = 0 or 1 at a plateau's edge\n    at p drawn from Jeffreys' posterior. windows: the largest "
      "change over the windows of rates below;\n    without L: the change. Statistical error and spreads apart, "
      "not added\n",
      st.replicas, st.failed, r.with_series, r.runs);
  for (const auto& v : st.variants)
    std::printf("  %-22s %s\n", v.what.c_str(),
                v.used ? fmt::format("rate_c {:.4g}, nu {:.4g}", v.rate_c, v.nu).c_str()
                       : "not fitted (too few rates or sizes, or no crossing)");
  std::printf("  written: %s\n", json.c_str());
}

}  // namespace thicken::app
