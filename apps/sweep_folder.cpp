#include "apps/sweep_folder.hpp"

#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>

#include "engine/errors.hpp"
#include "io/checkpoint.hpp"
#include "io/h5.hpp"
#include "io/message_text.hpp"
#include "io/output_lock.hpp"
#include "io/resume.hpp"
#include "io/sweep_summary.hpp"
#include "run/run_files.hpp"

namespace thicken::app {

namespace fs = std::filesystem;
using io::SweepPoint;

PointFiles::PointFiles(const std::string& dir, const std::string& name)
    : h5(dir + "/" + name + ".h5"),
      ckpt(run::checkpoint_of(h5)),
      log(dir + "/" + name + ".log"),
      done(dir + "/" + name + ".done"),
      failed(dir + "/" + name + ".failed"),
      running(dir + "/" + name + ".running") {}

const char* state_name(State s) {
  switch (s) {
    case State::ok:
      return "ok";
    case State::failed:
      return "failed";
    case State::interrupted:
      return "interrupted";
    case State::running:
      return "running";
    default:
      return "not run";
  }
}

std::string host_name() {
  char h[256] = {};
  ::gethostname(h, sizeof h - 1);
  return h;
}

pid_t live_holder(const std::string& marker) {
  std::ifstream in(marker);
  long pid = 0;
  std::string host;
  if (!(in >> pid)) return 0;
  if (in >> host && host != host_name()) return static_cast<pid_t>(pid);
  return io::process_alive(pid) ? static_cast<pid_t>(pid) : 0;
}

State state_of(const PointFiles& f) {
  std::error_code ec;
  if (fs::exists(f.done, ec)) return State::ok;
  if (fs::exists(f.failed, ec)) return State::failed;
  if (live_holder(f.running)) return State::running;
  if (fs::exists(f.ckpt, ec)) return State::interrupted;
  return State::fresh;
}

void check_physics(const SweepPoint& p, const PointFiles& f) {
  std::error_code ec;
  if (fs::exists(f.ckpt, ec)) {
    io::RunProgress progress;
    std::string saved;
    const SimulationState st = io::read_checkpoint(f.ckpt, &saved, &progress);
    Scene its_run = io::load_saved_scene(f.ckpt, saved);
    io::check_same_physics(f.ckpt, its_run, p.scene);
    io::adopt_dt_choice(f.ckpt, progress, its_run);
    io::check_checkpoint_run(f.ckpt, st, its_run);
    if (io::output_continues(f.h5, progress)) io::check_same_output_layout(f.ckpt, its_run, p.scene);
  }
  if (fs::exists(f.h5, ec)) {
    std::string saved;
    try {
      const auto file = io::h5::File::open(f.h5);
      if (!file.exists("parameters")) return;
      saved = file.open_group("parameters").attr_string("scene_toml");
    } catch (const InputError&) {
      return;  // unreadable: killed before its first flush; it starts again (or, done, its row says so)
    }
    const Scene its_run = io::load_saved_scene(f.h5, saved);
    io::check_same_physics(f.h5, its_run, p.scene);
    if (fs::exists(f.done, ec)) io::check_same_results(f.h5, its_run, p.scene);
  }
}

// The table of the others is still written when a done point cannot be read; fss and plot leave
// that row out.
void write_table(const io::SweepSpec& spec, const std::vector<SweepPoint>& points) {
  std::vector<io::SweepRow> rows;
  for (const auto& p : points) {
    const PointFiles f(spec.output, p.name);
    const State st = state_of(f);
    if (st != State::ok) {
      rows.push_back(io::read_point_row(p, "", state_name(st)));
      continue;
    }
    try {
      rows.push_back(io::read_point_row(p, f.h5, "ok"));
    } catch (const InputError& e) {
      std::fprintf(stderr,
                   "sweep: warning: point %s is done but its output cannot be read, its row says "
                   "\"unreadable\": %s\n",
                   p.name.c_str(), io::short_message(e.what()).c_str());
      rows.push_back(io::read_point_row(p, "", "unreadable"));
    }
  }
  io::write_sweep_table(rows, spec.output + "/summary.csv", spec.output + "/summary.h5",
                        spec.output + "/summary-combined.csv");
}

}  // namespace thicken::app
