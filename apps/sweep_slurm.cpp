#include "apps/sweep_slurm.hpp"

#include <fmt/format.h>
#include <sys/wait.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <stdexcept>

#include "engine/errors.hpp"
#include "io/slurm_script.hpp"

namespace thicken::app {

namespace {

namespace fs = std::filesystem;

// `sbatch --parsable [extra] script`: the job id, or "" with sbatch's message printed.
std::string sbatch(const std::string& script, const std::string& extra) {
  const std::string cmd = fmt::format("sbatch --parsable {} {} 2>&1", extra, io::shell_quote(script));
  FILE* p = ::popen(cmd.c_str(), "r");
  if (!p) throw std::runtime_error("cannot start sbatch");
  std::string out;
  char buf[512];
  while (std::size_t n = std::fread(buf, 1, sizeof buf, p)) out.append(buf, n);
  const int status = ::pclose(p);
  while (!out.empty() && (out.back() == '\n' || out.back() == '\r')) out.pop_back();
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    std::fprintf(stderr, "thicken sweep --slurm: sbatch %s failed%s: %s\n", script.c_str(),
                 WIFEXITED(status) && WEXITSTATUS(status) == 127 ? " (no sbatch on PATH?)" : "", out.c_str());
    return "";
  }
  return out.substr(0, out.find(';'));  // "id;cluster" on a multi-cluster set-up
}

void write_script(const std::string& path, const std::string& text) {
  std::ofstream out(path);
  out << text;
  if (!out) throw InputError(fmt::format("{}: cannot write the batch script", path));
}

}  // namespace

int submit_sweep(const io::SweepSpec& spec, const std::vector<io::SweepPoint>& points,
                 const std::vector<std::size_t>& todo, const SlurmOptions& opt, const std::string& exe, int threads,
                 bool retry_failed, bool dry_run) {
  if (todo.empty()) {
    std::fprintf(stderr, "sweep %s --slurm: every point is done (or failed: --retry-failed); nothing submitted\n",
                 spec.file.c_str());
    return 0;
  }
  const fs::path dir = fs::absolute(fs::path(spec.output) / "slurm").lexically_normal();
  fs::create_directories(dir);
  io::SlurmJob job;
  job.name = "thicken-" + fs::path(spec.file).stem().string();
  job.exe = exe;
  job.sweep = fs::absolute(spec.file).lexically_normal().string();
  job.log_dir = dir.string();
  job.points = todo;
  job.cpus_per_task = threads;
  job.partition = opt.partition, job.time = opt.time, job.account = opt.account, job.sbatch = opt.sbatch;
  job.retry_failed = retry_failed;
  const std::string array = (dir / "array.sh").string(), summary = (dir / "summary.sh").string();
  write_script(array, io::slurm_array_script(job));
  write_script(summary, io::slurm_summary_script(job));
  if (dry_run) {
    std::printf("%s:\n%s\n%s (sbatch --dependency=afterany:<array>):\n%s", array.c_str(),
                io::slurm_array_script(job).c_str(), summary.c_str(), io::slurm_summary_script(job).c_str());
    return 0;
  }
  const std::string id = sbatch(array, "");
  if (id.empty()) return 1;
  const std::string merge = sbatch(summary, "--kill-on-invalid-dep=no --dependency=afterany:" + id);
  std::string names;
  for (const auto i : todo) names += fmt::format(" {}:{}", i, points[i].name);
  std::fprintf(stderr, "sweep %s --slurm: job array %s, %zu tasks (%d cpus each):%s; table by job %s; logs in %s\n",
               spec.file.c_str(), id.c_str(), todo.size(), threads, names.c_str(), merge.empty() ? "-" : merge.c_str(),
               dir.c_str());
  std::printf("%s\n", id.c_str());
  return merge.empty() ? 1 : 0;
}

}  // namespace thicken::app
