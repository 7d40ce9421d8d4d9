#pragma once
// A sweep's folder as the sweep reads it (docs/sweeps.md, "The folder"): each point's files, its
// state from them, the check that a point run before keeps its physics, and the table written
// from the finished points. `thicken sweep` runs points into it; `--merge` brings finished points
// from another folder into it.
#include <sys/types.h>

#include <string>
#include <vector>

#include "io/sweep_file.hpp"

namespace thicken::app {

// The files of one point in the sweep's folder.
struct PointFiles {
  std::string h5, ckpt, log, done, failed, running;
  PointFiles(const std::string& dir, const std::string& name);
};

enum class State { ok, failed, interrupted, fresh, running };
const char* state_name(State s);
State state_of(const PointFiles& f);

std::string host_name();
// The pid in a .running marker ("pid host"), if that process still lives. A pid on another host
// (a Slurm task on another node of a shared folder) cannot be checked here: it counts as live.
pid_t live_holder(const std::string& marker);

// A point run before must keep its physics: the scene of its checkpoint and of its output (both: a
// file swapped with another point's holds another point's results). A checkpoint must be a whole
// one of its run, and the point it resumes into its own output must keep that output's layout
// (analysis.k, ...); a done point's file must be what the sweep now asks (run.strain, ...), since
// its row is read from it. Refused (InputError) before any point runs.
void check_physics(const io::SweepPoint& p, const PointFiles& f);

// summary.csv, summary.h5 and summary-combined.csv from the points' files. A done point whose file
// cannot be read (damaged since) is named and gets the status "unreadable".
void write_table(const io::SweepSpec& spec, const std::vector<io::SweepPoint>& points);

}  // namespace thicken::app
