#include "apps/analyze_command.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <optional>

#include "analysis/analyzer.hpp"
#include "analysis/json.hpp"
#include "analysis/mean_error.hpp"
#include "analysis/run_summary.hpp"
#include "apps/peer_eta.hpp"
#include "engine/errors.hpp"
#include "io/analysis_output.hpp"
#include "io/h5.hpp"
#include "io/lammps_dump.hpp"
#include "io/output_lock.hpp"
#include "io/output_path.hpp"
#include "io/summary_estimate.hpp"
#include "io/trajectory.hpp"

namespace thicken::app {

namespace {

bool is_hdf5(const std::string& path) {
  io::check_regular_input(path, "the input");  // before opening: a pipe would block
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(fmt::format("{}: file not found", path));
  char sig[8] = {0};
  in.read(sig, 8);
  return in.gcount() == 8 && std::string(sig, 8) == "\x89HDF\r\n\x1a\n";
}

}  // namespace

int analyze_command(const AnalyzeOptions& opt) {
  analysis::AnalysisOptions ao;
  ao.k = opt.k;
  ao.slab_width = opt.slab_width;
  ao.kcore = opt.kcore;
  try {
    ao.criterion = analysis::parse_criterion(opt.criterion);
    analysis::validate(ao);
  } catch (const std::invalid_argument& e) {
    // The library names its options as the scene does; on this command line they are flags.
    std::string m = e.what();
    for (auto [from, to] : {std::pair{"analysis.slab_width", "--slab-width"}, std::pair{"analysis.k", "--k"}})
      if (auto at = m.find(from); at != std::string::npos) m.replace(at, std::string(from).size(), to);
    throw InputError(fmt::format("thicken analyze: {}", m));
  }
  // The contact counts as the scene's analysis.k takes them (kissing number 12), each once.
  for (std::size_t i = 0; i < opt.k.size(); ++i) {
    if (opt.k[i] < 1 || opt.k[i] > 12)
      throw InputError(
          fmt::format("thicken analyze: --k: entries must be contact counts from 1 to 12, got {}", opt.k[i]));
    for (std::size_t j = 0; j < i; ++j)
      if (opt.k[i] == opt.k[j]) throw InputError(fmt::format("thicken analyze: --k: {} is listed twice", opt.k[i]));
  }
  if (!std::isfinite(opt.strain_min))
    throw InputError(fmt::format("thicken analyze: --strain-min: must be a finite number, got {}", opt.strain_min));
  // A dump's time and strain (strain = rate * timestep * dt): both finite, dt > 0, and only for dumps.
  if (opt.dt_given && !(opt.dt > 0 && std::isfinite(opt.dt)))
    throw InputError(fmt::format("thicken analyze: --dt: must be a finite time step > 0, got {}", opt.dt));
  if (opt.rate_given && !(opt.rate >= 0 && std::isfinite(opt.rate)))
    throw InputError(fmt::format("thicken analyze: --rate: must be a finite shear rate >= 0, got {}", opt.rate));
  if (opt.rate_given && !opt.dt_given)
    throw InputError("thicken analyze: --rate: needs --dt too (a dump's strain = rate * timestep * dt)");
  if ((opt.dt_given || opt.rate_given) && std::all_of(opt.files.begin(), opt.files.end(), is_hdf5))
    throw InputError(
        fmt::format("thicken analyze: {}: for LAMMPS dumps only; thicken outputs carry their own strain "
                    "and time",
                    opt.rate_given ? "--rate" : "--dt"));
  if (!opt.stress_log.empty() && !(opt.rate_given && opt.rate > 0))
    throw InputError(
        "thicken analyze: --stress-log: needs --rate > 0 and --dt (strain = rate * time, eta_r = sxz / "
        "(eta0 rate))");
  if (opt.eta0_given && opt.stress_log.empty())
    throw InputError("thicken analyze: --eta0: only with --stress-log (the peer's eta_r = sxz / (eta0 rate))");
  if (!(opt.eta0 > 0 && std::isfinite(opt.eta0)))
    throw InputError(fmt::format("thicken analyze: --eta0: must be a finite viscosity > 0, got {}", opt.eta0));
  io::check_output_path(opt.output, "-o");
  std::vector<std::string> inputs = opt.files;
  if (!opt.stress_log.empty()) inputs.push_back(opt.stress_log);
  io::check_not_an_input(opt.output, "-o", inputs);
  std::optional<PeerEta> peer;
  if (!opt.stress_log.empty()) {
    peer = peer_eta(opt.stress_log, opt.rate, opt.eta0, {opt.strain_min_given ? opt.strain_min : -INFINITY, INFINITY});
    check_time_step(*peer, opt.dt);
  }
  // Read every input before creating the output: a bad file must not clobber anything.
  std::vector<analysis::Snapshot> frames;
  std::vector<std::string> origin;  // "file, frame k" of each frame, for messages
  for (const auto& f : opt.files) {
    const std::size_t before = frames.size();
    if (is_hdf5(f)) {
      auto t = io::read_trajectory(f);
      for (auto& s : t) frames.push_back(std::move(s));
    } else {
      io::DumpReader reader(f, io::DumpReadOptions{opt.dt, opt.rate});
      io::DumpFrame frame;
      while (reader.next(frame)) frames.push_back(std::move(frame.snap));
    }
    if (frames.size() == before) throw InputError(fmt::format("{}: no frames in this file", f));
    for (std::size_t k = before; k < frames.size(); ++k) origin.push_back(fmt::format("{}, frame {}", f, k - before));
  }

  analysis::Analyzer analyzer(ao);
  std::vector<analysis::SampleResult> results;
  results.reserve(frames.size());
  for (std::size_t i = 0; i < frames.size(); ++i) {
    try {
      results.push_back(analyzer.analyze(frames[i]));
    } catch (const std::invalid_argument& e) {
      throw InputError(fmt::format("{}: {}", origin[i], e.what()));
    }
  }
  analysis::SummaryOptions so;
  so.strain_min = opt.strain_min;
  double lo = INFINITY, hi = -INFINITY;
  for (const auto& f : frames) lo = std::min(lo, f.strain), hi = std::max(hi, f.strain);
  if (!opt.strain_min_given) so.strain_min = std::nextafter(lo, -INFINITY);  // every frame
  if (opt.strain_min_given && !(hi > opt.strain_min))
    throw InputError(
        fmt::format("thicken analyze: --strain-min {:g} keeps no frame: the {} frames have strain {:g} to "
                    "{:g}{}; lower --strain-min",
                    opt.strain_min, frames.size(), lo, hi,
                    opt.rate > 0 && opt.dt > 0 ? ""
                                               : " (a LAMMPS dump's strain is its box tilt unless "
                                                 "--rate and --dt are given)"));
  so.criterion = ao.criterion;
  const analysis::RunSummary summary = analysis::summarize(results, so);

  const io::OutputLock lock(opt.output, "analyze");  // never a file another command is writing
  io::h5::File out = io::h5::File::create(opt.output);
  out.group("parameters").set_attr("sources", fmt::format("{}", fmt::join(opt.files, " ")));
  io::AnalysisOutput aout(out, ao);
  for (const auto& r : results) aout.append(r);
  aout.write_summary(summary);
  // The frames' contacts per particle (2E/N) in /summary, where thicken run keeps its own.
  std::vector<double> degree;
  for (const auto& r : results)
    if (r.strain > so.strain_min) degree.push_back(r.mean_degree);
  auto sum = out.group("summary");
  io::write_summary_estimate(sum, "mean_contacts", analysis::estimate_mean(degree));
  sum.set_attr("N", static_cast<std::int64_t>(frames.front().size()));
  // Without --strain-min nothing is dropped: strain_min is then the lowest strain (not the number
  // just below it that the selection uses).
  const double lowest = peer ? std::min(lo, peer->strain.front()) : lo;
  sum.set_attr("strain_min", opt.strain_min_given ? opt.strain_min : lowest);
  const std::string what = peer ? "frames (mean_contacts) and stress-log rows (eta_r)" : "frames";
  sum.set_attr("averages_over",
               opt.strain_min_given ? what + " with strain > strain_min" : "all " + what + " (no --strain-min)");
  if (peer) write_peer_eta(out, *peer);
  out.flush();

  if (opt.json) {
    analysis::write_analysis_json(std::cout, opt.files, ao, results, summary);
    return 0;
  }
  if (opt.strain_min_given)
    std::printf("analyze: %zu frames -> %s  (averages over %lld frames with strain > %g)\n", frames.size(),
                opt.output.c_str(), static_cast<long long>(summary.n_samples), opt.strain_min);
  else
    std::printf("analyze: %zu frames -> %s  (averages over all frames; --strain-min to drop the early ones)\n",
                frames.size(), opt.output.c_str());
  if (peer)
    std::printf("  eta_r %.5g +- %.2g  (%s: %lld rows%s; solvent 1 not included)%s\n", peer->mean.mean,
                peer->mean.error, peer->log.c_str(), static_cast<long long>(peer->mean.n),
                opt.strain_min_given ? fmt::format(" with strain > {:g}", opt.strain_min).c_str() : "",
                peer->mean.converged ? "" : "  (not converged: run longer)");
  std::printf("  %3s %16s %18s %18s %18s\n", "k", "R", "P", "S", "S_max");
  for (const auto& k : summary.kneighbour)
    std::printf("  %3d %8.3g +- %-5.2g %9.4g +- %-6.2g %9.4g +- %-6.2g %9.4g +- %-6.2g\n", k.k, k.R.mean, k.R.error,
                k.P.mean, k.P.error, k.S.mean, k.S.error, k.S_max.mean, k.S_max.error);
  return 0;
}

}  // namespace thicken::app
