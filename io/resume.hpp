#pragma once
// Continuing a run into its own output file from a checkpoint (io/checkpoint.hpp RunProgress): the
// rows written after the checkpoint are cut, /summary and /spectrum (written at the end) removed,
// and what the run loop needs for its averages is read back, so that the finished file equals
// that of a run that never stopped (tests/apps/test_resume.cpp).
#include <string>
#include <vector>

#include "analysis/analyzer.hpp"
#include "analysis/results.hpp"
#include "engine/params.hpp"
#include "io/checkpoint.hpp"
#include "io/h5.hpp"

namespace thicken::io {

// The scene a checkpoint or an output was written with (its scene_toml); InputError naming `where`.
Scene load_saved_scene(const std::string& where, const std::string& saved_toml);

// A continued run (a restart, a sweep point run before) must have the same physics: every key
// outside run, output and analysis of the saved scene must equal the scene's, else an InputError
// names `where` and the key, the one the scene sets when several differ (system.phi rather than
// the system.L it derives); those three tables may change, e.g. to extend the run.
void check_same_physics(const std::string& where, const Scene& saved, const Scene& now);

// A run continued into its own output must also keep what shapes that output's rows: the analysis
// (enabled, k, kcore, criterion, slab_width, sample_every) and the sampling (output.sample_every,
// output.stress_every), else an InputError names `where` and the key, before the output is touched.
void check_same_output_layout(const std::string& where, const Scene& saved, const Scene& now);

// A finished run (a sweep's done point) must have been run as the scene now asks, since its file is
// its result: every key of run and analysis (but progress_every and queue, which change no result)
// and output.sample_every and output.stress_every, else an InputError names `where` and the key.
void check_same_results(const std::string& where, const Scene& saved, const Scene& now);

// True when `path` is the output the checkpoint's progress describes: it exists, holds at least
// the checkpoint's rows (time series, analysis and trajectory), its row timeseries_rows - 1
// has the recorded strain, and the rows it keeps are numbers (no nan or inf: a damaged file).
bool output_continues(const std::string& path, const RunProgress& p);

// Opens the output read-write cut back to the checkpoint's rows.
h5::File reopen_output(const std::string& path, const RunProgress& p);

// The time series the run loop averages, as it had them: from /timeseries.
struct SeriesRows {
  std::vector<double> strain, time, eta_r, sxz, n1, n2, overlap, contacts;
  std::vector<double> rate;  // stress control only (never resumed: such runs have no checkpoints)
};
SeriesRows read_series(const h5::File& f);

// The per-snapshot figures run_summary.hpp averages, from /analysis (options: which k groups).
std::vector<analysis::SampleResult> read_samples(const h5::File& f, const analysis::AnalysisOptions& options);

}  // namespace thicken::io
