// `thicken sweep` (docs/sweeps.md). Every point runs as a child process of this executable,
// `thicken run <scene> --set ... -o <folder>/<point>.h5`, so that the sweep and `thicken run` share
// one run path, a point that fails or is killed cannot take the others with it, and each point has
// its own OpenMP thread count (docs/architecture.md says why not in-process). What is done, failed
// or interrupted is read from the folder's files, so a sweep resumes after any interruption.
// `--point i` runs one point through the same path (a Slurm array task, apps/sweep_slurm.cpp).
#include "apps/sweep_command.hpp"

#include <fcntl.h>
#include <fmt/format.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <charconv>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <optional>
#include <thread>

#include "apps/sweep_folder.hpp"
#include "apps/sweep_merge.hpp"
#include "apps/sweep_slurm.hpp"
#include "engine/errors.hpp"
#include "engine/physics.hpp"
#include "io/checkpoint.hpp"
#include "io/h5.hpp"
#include "io/message_text.hpp"
#include "io/output_lock.hpp"
#include "io/output_path.hpp"
#include "io/resume.hpp"
#include "io/sweep_file.hpp"
#include "io/sweep_refine.hpp"
#include "io/sweep_summary.hpp"
#include "io/toml_nesting.hpp"
#include "run/run_files.hpp"

namespace thicken::app {

namespace {

namespace fs = std::filesystem;
using io::SweepPoint;

// SIGTERM (Slurm's scancel and time limit, then SIGKILL after KillWait) stops the sweep cleanly:
// its points stop, their markers go, their checkpoints stay for the resume.
volatile std::sig_atomic_t g_terminate = 0;
extern "C" void on_terminate(int) { g_terminate = 1; }

// The holder of a point, after up to a second for one that is dying (a sweep killed just now
// takes its children with it, PR_SET_PDEATHSIG, but not in the same instant).
pid_t wait_for_holder(const std::string& marker) {
  for (int i = 0; i < 20; ++i) {
    if (!live_holder(marker)) return 0;
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  return live_holder(marker);
}

// A point's files can be written (none is a folder or a device): refused before any point runs,
// rather than as the point's failure (a folder named rate-5.h5).
void check_point_files(const std::string& sweep_file, const std::string& folder, const SweepPoint& p) {
  const PointFiles f(folder, p.name);
  for (const auto& file : {f.h5, f.ckpt, f.ckpt + ".tmp", f.log, f.done, f.failed, f.running})
    io::check_output_path(file, fmt::format("{}: point {}:", sweep_file, p.name));
}

std::uint64_t point_steps(const SweepPoint& p) { return make_physics(p.scene).steps_of(p.scene.run.strain); }
double particle_steps(const SweepPoint& p) { return double(point_steps(p)) * double(p.scene.system.N); }

// The last strain a point's output holds: 0 without one, NaN while it cannot be read (being written).
double strain_reached(const PointFiles& f) {
  std::error_code ec;
  if (!fs::exists(f.h5, ec)) return 0.0;
  try {
    const auto s = io::h5::File::open(f.h5).read<double>("timeseries/strain");
    return s.empty() ? 0.0 : s.back();
  } catch (const std::exception&) {
    return std::nan("");
  }
}
std::string strain_so_far(const PointFiles& f) {
  const double s = strain_reached(f);
  return std::isnan(s) ? "?" : fmt::format("{:.3g}", s);
}

std::string self_exe() {
  std::error_code ec;
  const auto p = fs::read_symlink("/proc/self/exe", ec);
  if (ec) throw std::runtime_error("cannot find the thicken executable (/proc/self/exe)");
  return p.string();
}

struct Settings {
  int jobs = 1, threads = 1;
  double checkpoint_every = 1.0;
  std::string exe;
};

std::vector<std::string> run_args(const io::SweepSpec& spec, const SweepPoint& p, const PointFiles& f,
                                  const Settings& s, bool restart) {
  std::vector<std::string> a = {s.exe, "run", spec.scene};
  for (const auto& set : p.sets) a.insert(a.end(), {"--set", set});
  a.insert(a.end(), {"--set", fmt::format("output.checkpoint_every={:.17g}", s.checkpoint_every), "-o", f.h5,
                     "--threads", std::to_string(s.threads), "--quiet"});
  if (restart) a.insert(a.end(), {"--restart", f.ckpt});
  return a;
}

// Starts `args` with stdout and stderr appended to `log`. The child dies with the sweep
// (PR_SET_PDEATHSIG), so a killed sweep leaves no point running behind its back.
pid_t spawn(const std::vector<std::string>& args, const std::string& log) {
  const pid_t parent = ::getpid();
  const pid_t pid = ::fork();
  if (pid < 0) throw std::runtime_error(fmt::format("cannot start a point: fork: {}", std::strerror(errno)));
  if (pid == 0) {
    ::prctl(PR_SET_PDEATHSIG, SIGKILL);
    if (::getppid() != parent) ::_exit(127);
    const int fd = ::open(log.c_str(), O_WRONLY | O_CREAT | O_APPEND, 0644);
    if (fd >= 0) ::dup2(fd, 1), ::dup2(fd, 2);
    std::vector<char*> argv;
    for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    ::execv(argv[0], argv.data());
    ::_exit(127);
  }
  return pid;
}

std::string last_lines(const std::string& path, int n) {
  std::ifstream in(path);
  std::vector<std::string> lines;
  for (std::string l; std::getline(in, l);) lines.push_back(l);
  std::string out;
  for (std::size_t i = lines.size() > std::size_t(n) ? lines.size() - n : 0; i < lines.size(); ++i)
    out += lines[i] + "\n";
  return out;
}

Settings settings(const io::SweepSpec& spec) {
  Settings s;
  const int cores = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  // Default: one thread per point, as many points as cores (bench/RESULTS.md "Sweep split").
  s.threads = spec.threads > 0 ? spec.threads : 1;
  s.jobs = spec.jobs > 0 ? spec.jobs : std::max(1, cores / s.threads);
  s.checkpoint_every = spec.checkpoint_every;
  s.exe = self_exe();
  return s;
}

int dry_run(const io::SweepSpec& spec, const std::vector<SweepPoint>& points, const Settings& s) {
  std::printf("sweep %s: %zu points, %d at a time, %d threads each, base scene %s\n", spec.file.c_str(), points.size(),
              s.jobs, s.threads, spec.scene.c_str());
  double total = 0, left = 0;
  for (const auto& p : points) {
    const PointFiles f(spec.output, p.name);
    const double ps = particle_steps(p);
    total += ps;
    const State st = state_of(f);
    if (st != State::ok) left += ps;
    std::printf("  %-32s N %-7lld steps %-10llu particle-steps %-10.3g %s\n", p.name.c_str(),
                static_cast<long long>(p.scene.system.N), static_cast<unsigned long long>(point_steps(p)), ps,
                state_name(st));
  }
  // Calibration: the first point for about 2e7 particle-steps (a few seconds, long enough that
  // the start-up is a small part of it), as the sweep would run it.
  const SweepPoint& p = points.front();
  const std::string dir = (fs::temp_directory_path() / fmt::format("thicken-dry-run-{}", ::getpid())).string();
  fs::create_directories(dir);
  const PointFiles f(dir, "calibration");
  SweepPoint q = p;
  const double per_step = make_physics(p.scene).strain_per_step();
  const double calibration_steps = std::max(200.0, std::ceil(2e7 / double(p.scene.system.N)));
  q.sets.push_back(fmt::format("run.strain={:.17g}", calibration_steps * per_step));
  q.sets.push_back("run.strain_min=0");
  Settings cs = s;
  cs.checkpoint_every = 1e9;
  const pid_t pid = spawn(run_args(spec, q, f, cs, false), f.log);
  int status = 0;
  ::waitpid(pid, &status, 0);
  double psps = 0;
  try {
    psps = io::h5::File::open(f.h5).open_group("summary").attr_double("particle_steps_per_s");
  } catch (const std::exception&) {
  }
  fs::remove_all(dir);
  std::printf("total %.4g particle-steps, %.4g left\n", total, left);
  if (spec.refine) {                 // the worst case: every interval of every series halved every round
    std::vector<SweepPoint> listed;  // the listed points: the bound counts from them
    double refined_known = 0;        // refined points the folder already gives, counted above
    for (const auto& p : points)
      if (p.depth == 0)
        listed.push_back(p);
      else
        refined_known += particle_steps(p);
    const io::RefineBound bound = io::refine_bound(spec, listed, particle_steps);
    std::printf(
        "refine: at most %zu points in all beyond the listed (%d rounds on %s by %s), at most %.4g "
        "particle-steps more (each at its series' mean cost)\n",
        bound.points, spec.refine->rounds, spec.refine->key.c_str(), spec.refine->by.c_str(), bound.cost);
    left += std::max(0.0, bound.cost - refined_known);
  }
  if (psps > 0)
    std::printf(
        "calibration: %s at %.4g particle-steps/s (%d threads, %.0f steps): expected wall time %.3g s "
        "(%.3g h) for what is left (%d points at a time)\n",
        p.name.c_str(), psps, s.threads, calibration_steps, left / psps / s.jobs, left / psps / s.jobs / 3600, s.jobs);
  else
    std::printf("calibration run failed (see a single `thicken run` of %s)\n", p.name.c_str());
  return 0;
}

int status_view(const io::SweepSpec& spec, const std::vector<SweepPoint>& points) {
  std::map<State, int> count;
  for (std::size_t i = 0; i < points.size(); ++i) {
    const SweepPoint& p = points[i];
    const PointFiles f(spec.output, p.name);
    const State st = state_of(f);
    ++count[st];
    const bool partial = st == State::running || st == State::interrupted;
    std::printf("  %-4zu %-32s %-12s%s\n", i, p.name.c_str(), state_name(st),
                partial ? fmt::format(" strain {} of {:g}", strain_so_far(f), p.scene.run.strain).c_str() : "");
  }
  std::printf("sweep %s: %d done, %d running, %d interrupted, %d failed, %d not run (of %zu)\n", spec.file.c_str(),
              count[State::ok], count[State::running], count[State::interrupted], count[State::failed],
              count[State::fresh], points.size());
  return 0;
}

// --point: the index or the name of one point.
std::size_t point_index(const io::SweepSpec& spec, const std::vector<SweepPoint>& points, const std::string& which) {
  std::size_t index = 0;  // an index too large for 64 bits is no point either
  const auto [end, err] = std::from_chars(which.data(), which.data() + which.size(), index);
  if (!which.empty() && err == std::errc() && end == which.data() + which.size() && index < points.size()) return index;
  for (std::size_t i = 0; i < points.size(); ++i)
    if (points[i].name == which) return i;
  throw InputError(fmt::format("{}: --point {}: no such point (an index 0 to {} or a name, see --status)", spec.file,
                               io::clip(which), points.size() - 1));
}

// [refine] (io/sweep_refine.hpp): adds the points of every round whose parents have all ended (done
// or failed), so that a round's points, and their indices, depend only on the folder's files.
void add_refinements(const io::SweepSpec& spec, std::vector<SweepPoint>& points) {
  if (!spec.refine) return;
  const auto by_of = [&](const SweepPoint& p) -> std::optional<double> {
    const PointFiles f(spec.output, p.name);
    if (state_of(f) != State::ok) return std::nullopt;
    io::SweepRow row;
    try {
      row = io::read_point_row(p, f.h5, "ok");
    } catch (const InputError&) {
      return std::nullopt;  // unreadable: no value, as a failed point
    }
    std::string columns;
    for (const auto& [name, v] : row.figures) {
      if (name == spec.refine->by) return std::isfinite(v) ? std::optional<double>(v) : std::nullopt;
      columns += (columns.empty() ? "" : ", ") + name;
    }
    throw InputError(fmt::format("{}: refine.by: '{}' is not a column of the sweep's table (point {} has: {})",
                                 spec.file, io::clip(spec.refine->by), p.name, columns));
  };
  for (;;) {
    for (const auto& p : points)
      if (const State st = state_of(PointFiles(spec.output, p.name)); st != State::ok && st != State::failed) return;
    std::vector<SweepPoint> more = io::refined_points(spec, points, by_of);
    if (more.empty()) return;
    for (auto& p : more) points.push_back(std::move(p));
  }
}

}  // namespace

int sweep_command(const SweepOptions& opt) {
  io::check_regular_input(opt.file, "the sweep file");
  io::check_toml_file_nesting(opt.file);  // before toml++ (io/toml_nesting.hpp)
  const io::SweepSpec spec = io::read_sweep(opt.file);
  io::check_path_text(spec.output, opt.file + ": output");
  std::vector<SweepPoint> points = io::expand_sweep(spec);  // every scene validated first
  // A [refine] by that no point's table has: refused now, not once the points it decides on have run.
  if (spec.refine)
    for (const auto& p : points)
      if (!io::is_run_figure(spec.refine->by, p.scene))
        throw InputError(
            fmt::format("{}: refine.by: '{}' is not a column of the sweep's table for point {} (such as "
                        "eta_r, mean_contacts, or R_<k>, P_<k>, S_<k> for a k of its analysis.k)",
                        opt.file, io::clip(spec.refine->by), p.name));
  add_refinements(spec, points);  // the [refine] rounds the folder's finished points already give
  // checkpoint_every reaches the points as --set output.checkpoint_every: counted in their steps as
  // the scene's own strains are (io/scene_resolve.cpp).
  for (const auto& p : points)
    if (const Physics ph = make_physics(p.scene); !(spec.checkpoint_every / ph.strain_per_step() <= Physics::kMaxSteps))
      throw InputError(
          fmt::format("{}: checkpoint_every: {:g} is {:.3g} steps of point {}, more than 2^53, which the step "
                      "counter and the clock cannot count exactly",
                      opt.file, spec.checkpoint_every, spec.checkpoint_every / ph.strain_per_step(), p.name));
  // The points this call runs: all, or the one of --point.
  std::vector<std::size_t> selected;
  if (!opt.point.empty())
    selected.push_back(point_index(spec, points, opt.point));
  else
    for (std::size_t i = 0; i < points.size(); ++i) selected.push_back(i);
  std::error_code ec;
  if (fs::exists(spec.output, ec) && !fs::is_directory(spec.output, ec))
    throw InputError(
        fmt::format("{}: output: cannot create the folder '{}': a file of that name exists", opt.file, spec.output));
  for (const auto i : selected) check_physics(points[i], PointFiles(spec.output, points[i].name));
  // --status and --dry-run only read the folder; everything else writes into it: made here, and
  // refused now (not as a point's failure) when it cannot be written.
  const bool had_folder = fs::exists(spec.output, ec);
  if (!opt.status && !(opt.dry_run && !opt.slurm.enabled)) {
    fs::create_directories(spec.output, ec);
    if (ec)
      throw InputError(
          fmt::format("{}: output: cannot create the folder '{}': {}", opt.file, spec.output, ec.message()));
    for (const char* table : {"/summary.h5", "/summary.csv", "/summary-combined.csv"})
      io::check_output_path(spec.output + table, opt.file + ": output");
    for (const auto i : selected) check_point_files(opt.file, spec.output, points[i]);
  }
  Settings s = settings(spec);
  if (!opt.point.empty()) s.jobs = 1;
  if (opt.status) return status_view(spec, points);
  // The table has one writer: a sweep running points, or --summary.
  std::optional<io::OutputLock> table_lock;
  if (!opt.merge.empty()) {
    table_lock.emplace(spec.output + "/summary.h5", "sweep");
    int merged = 0;
    MergeCount last;
    try {
      for (std::size_t known = 0; known != points.size();) {  // merged points may add [refine] rounds
        known = points.size();
        last = merge_points(spec, points, opt.merge);
        merged += last.merged;
        add_refinements(spec, points);
      }
    } catch (const InputError&) {  // refused before a copy: the folder made for it goes again
      table_lock.reset();
      if (!had_folder && merged == 0) fs::remove(spec.output, ec);  // only if empty
      throw;
    }
    const int before = last.already - (merged - last.merged);  // the last pass counts earlier merges as done
    write_table(spec, points);
    std::fprintf(stderr,
                 "sweep %s: merged %d points from %s (%d done here before, %d done in neither); table %s/summary.csv "
                 "and summary.h5\n",
                 opt.file.c_str(), merged, opt.merge.c_str(), before, last.neither, spec.output.c_str());
    return 0;
  }
  if (opt.summary) {
    table_lock.emplace(spec.output + "/summary.h5", "sweep");
    write_table(spec, points);
    std::fprintf(stderr, "sweep %s: table %s/summary.csv and summary.h5\n", opt.file.c_str(), spec.output.c_str());
    return 0;
  }
  if (opt.dry_run && !opt.slurm.enabled) return dry_run(spec, points, s);
  if (!opt.slurm.enabled)
    for (const auto i : selected)
      if (const pid_t holder = wait_for_holder(PointFiles(spec.output, points[i].name).running))
        throw InputError(fmt::format("{}: point {} is being run by process {}: one sweep per folder at a time",
                                     spec.output, points[i].name, holder));

  const bool table = opt.point.empty();  // tasks of one array leave the table to --summary
  if (table && !opt.slurm.enabled) table_lock.emplace(spec.output + "/summary.h5", "sweep");

  int skipped_ok = 0, skipped_failed = 0, failed = 0, finished = 0;
  for (;;) {  // a round: the selected points, then those [refine] adds once they are known
    const int failed_before = skipped_failed;
    std::vector<std::size_t> todo;
    for (const auto i : selected) {
      const PointFiles f(spec.output, points[i].name);
      const State st = state_of(f);
      if (st == State::running) continue;  // --slurm only (refused above otherwise): a task of an earlier array
      if (st == State::ok) {
        ++skipped_ok;
        continue;
      }
      if (st == State::failed && !opt.retry_failed) {
        ++skipped_failed;
        std::fprintf(stderr, "sweep: %s failed before, not retried (--retry-failed): %s", points[i].name.c_str(),
                     last_lines(f.failed, 1).c_str());
        continue;
      }
      if (st == State::failed) fs::remove(f.failed, ec);
      todo.push_back(i);
    }
    if (opt.slurm.enabled)
      return submit_sweep(spec, points, todo, opt.slurm, s.exe, s.threads, opt.retry_failed, opt.dry_run);
    if (!opt.quiet)
      std::fprintf(stderr,
                   "sweep %s: %zu points: %d done, %d failed before, %zu to run, %d at a time, %d threads each\n",
                   opt.file.c_str(), selected.size(), skipped_ok, skipped_failed, todo.size(), s.jobs, s.threads);
    // The ETA's bookkeeping, in particle-steps: what is left of each point when the sweep starts
    // (a resumed point from its strain), and what has run since, a running point by its strain.
    std::map<std::size_t, double> start_strain;
    double left_ps = 0;
    for (const auto i : todo) {
      const PointFiles f(spec.output, points[i].name);
      std::error_code ec;
      const double s0 = fs::exists(f.ckpt, ec) ? strain_reached(f) : 0.0;  // without a checkpoint it starts over
      start_strain[i] = std::isnan(s0) ? 0.0 : std::min(s0, points[i].scene.run.strain);
      left_ps += particle_steps(points[i]) * (1 - start_strain[i] / points[i].scene.run.strain);
    }
    const auto ps_since_start = [&](std::size_t i, double strain) {
      return particle_steps(points[i]) * std::max(0.0, strain - start_strain[i]) / points[i].scene.run.strain;
    };

    std::map<pid_t, std::size_t> running;
    std::size_t next = 0;
    failed += skipped_failed - failed_before;
    double done_ps = 0;
    const auto t0 = std::chrono::steady_clock::now();
    auto last_report = t0;
    std::signal(SIGTERM, on_terminate);
    while (next < todo.size() || !running.empty()) {
      if (g_terminate) {
        for (const auto& [pid, i] : running) {
          ::kill(pid, SIGTERM);
          int status = 0;
          ::waitpid(pid, &status, 0);
          const PointFiles f(spec.output, points[i].name);
          fs::remove(f.running, ec);
          // A point that finished just before the signal (not reaped yet) is done, not interrupted:
          // resumed, its restart would find nothing to run.
          if (WIFEXITED(status) && WEXITSTATUS(status) == 0) std::ofstream(f.done) << "ok\n";
        }
        if (table) write_table(spec, points);
        std::fprintf(stderr, "sweep %s: terminated (SIGTERM): %zu points left to resume from their checkpoints\n",
                     opt.file.c_str(), running.size());
        return 128 + SIGTERM;
      }
      while (next < todo.size() && static_cast<int>(running.size()) < s.jobs) {
        const SweepPoint& p = points[todo[next]];
        const PointFiles f(spec.output, p.name);
        const bool restart = fs::exists(f.ckpt, ec);
        const pid_t pid = spawn(run_args(spec, p, f, s, restart), f.log);
        std::ofstream(f.running) << pid << " " << host_name() << "\n";
        running[pid] = todo[next++];
        if (!opt.quiet) std::fprintf(stderr, "sweep: %s %s\n", restart ? "resuming" : "starting", p.name.c_str());
      }
      int status = 0;
      const pid_t pid = ::waitpid(-1, &status, WNOHANG);
      if (pid > 0 && running.count(pid)) {
        const std::size_t running_index = running[pid];
        const SweepPoint& p = points[running_index];
        const PointFiles f(spec.output, p.name);
        running.erase(pid);
        fs::remove(f.running, ec);
        const int code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
        if (code == 0) {
          std::ofstream(f.done) << "ok\n";
          ++finished;
          done_ps += ps_since_start(running_index, p.scene.run.strain);
          if (!opt.quiet) std::fprintf(stderr, "sweep: %s done\n", p.name.c_str());
        } else if (code == 3 || code == 2 || code == 1) {
          std::ofstream(f.failed) << "exit " << code << ": " << last_lines(f.log, 3);
          ++failed;
          std::fprintf(stderr, "sweep: %s failed (exit %d), see %s:\n%s", p.name.c_str(), code, f.log.c_str(),
                       last_lines(f.log, 3).c_str());
        } else {
          std::fprintf(stderr, "sweep: %s stopped by signal (code %d): left to resume from its checkpoint\n",
                       p.name.c_str(), code);
        }
        if (table) write_table(spec, points);
        continue;
      }
      const auto now = std::chrono::steady_clock::now();
      if (!opt.quiet && std::chrono::duration<double>(now - last_report).count() > 10) {
        last_report = now;
        const double elapsed = std::chrono::duration<double>(now - t0).count();
        std::string run_list;
        double progress_ps = done_ps;
        for (const auto& [_, i] : running) {
          const PointFiles f(spec.output, points[i].name);
          const double strain = strain_reached(f);
          if (!std::isnan(strain)) progress_ps += ps_since_start(i, strain);
          run_list += fmt::format(" {} (strain {} of {:g})", points[i].name,
                                  std::isnan(strain) ? std::string("?") : fmt::format("{:.3g}", strain),
                                  points[i].scene.run.strain);
        }
        // At most: a point with run.target_error may stop before its run.strain.
        const double eta =
            progress_ps > 0 ? std::max(0.0, left_ps - progress_ps) * elapsed / progress_ps : std::nan("");
        std::fprintf(stderr, "sweep: %d done, %zu running:%s; %zu left, %d failed; ETA %s\n", skipped_ok + finished,
                     running.size(), run_list.c_str(), todo.size() - next, failed,
                     std::isnan(eta) ? "-" : fmt::format("at most {:.0f} s", eta).c_str());
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(100));
    }
    const std::size_t known = points.size();
    if (!opt.point.empty()) break;
    add_refinements(spec, points);
    if (points.size() == known) break;
    selected.clear();
    std::string added;
    for (std::size_t i = known; i < points.size(); ++i) {
      check_physics(points[i], PointFiles(spec.output, points[i].name));
      check_point_files(opt.file, spec.output, points[i]);
      selected.push_back(i);
      added += " " + points[i].name;
    }
    if (table) write_table(spec, points);
    if (!opt.quiet)
      std::fprintf(stderr, "sweep %s: [refine] adds %zu points where %s changes by more than %g:%s\n", opt.file.c_str(),
                   points.size() - known, spec.refine->by.c_str(), spec.refine->threshold, added.c_str());
  }
  if (table) write_table(spec, points);
  if (!opt.quiet)
    std::fprintf(stderr, "sweep %s: %d done, %d failed; %s%s\n", opt.file.c_str(), skipped_ok + finished, failed,
                 table ? "table " : "table by --summary: ", (spec.output + "/summary.csv and summary.h5").c_str());
  return failed > 0 ? 3 : 0;
}

}  // namespace thicken::app
