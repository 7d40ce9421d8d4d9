#include "apps/analyze_command.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <cstdio>
#include <fstream>
#include <iostream>

#include "analysis/analyzer.hpp"
#include "analysis/json.hpp"
#include "analysis/run_summary.hpp"
#include "engine/errors.hpp"
#include "io/analysis_output.hpp"
#include "io/h5.hpp"
#include "io/lammps_dump.hpp"
#include "io/trajectory.hpp"

namespace thicken::app {

namespace {

bool is_hdf5(const std::string& path) {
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
  so.criterion = ao.criterion;
  const analysis::RunSummary summary = analysis::summarize(results, so);

  io::h5::File out = io::h5::File::create(opt.output);
  out.group("parameters").set_attr("sources", fmt::format("{}", fmt::join(opt.files, " ")));
  io::AnalysisOutput aout(out, ao);
  for (const auto& r : results) aout.append(r);
  aout.write_summary(summary);
  out.flush();

  if (opt.json) {
    analysis::write_analysis_json(std::cout, opt.files, ao, results, summary);
    return 0;
  }
  std::printf("analyze: %zu frames -> %s  (averages over %lld frames with strain > %g)\n", frames.size(),
              opt.output.c_str(), static_cast<long long>(summary.n_samples), opt.strain_min);
  std::printf("  %3s %16s %18s %18s %18s\n", "k", "R", "P", "S", "S_max");
  for (const auto& k : summary.kneighbour)
    std::printf("  %3d %8.3g +- %-5.2g %9.4g +- %-6.2g %9.4g +- %-6.2g %9.4g +- %-6.2g\n", k.k, k.R.mean, k.R.error,
                k.P.mean, k.P.error, k.S.mean, k.S.error, k.S_max.mean, k.S_max.error);
  return 0;
}

}  // namespace thicken::app
