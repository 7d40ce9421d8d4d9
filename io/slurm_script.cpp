#include "io/slurm_script.hpp"

#include <fmt/format.h>

#include <algorithm>

#include "engine/errors.hpp"

namespace thicken::io {

namespace {

// One #SBATCH line is one option: nothing in it may end the line or the word early.
void check_option(const std::string& what, const std::string& value) {
  if (value.find_first_of("\n\r") != std::string::npos)
    throw InputError(fmt::format("--slurm: {}: a newline is not allowed in '{}'", what, value));
  if (value.find_first_of(" \t") != std::string::npos)
    throw InputError(fmt::format("--slurm: {}: a space is not allowed in '{}'", what, value));
}

// The lines both scripts share: name, account, partition, the user's own options.
std::string common_lines(const SlurmJob& job) {
  check_option("job name", job.name);
  std::string s = fmt::format("#SBATCH --job-name={}\n", job.name);
  if (!job.partition.empty())
    check_option("--partition", job.partition), s += fmt::format("#SBATCH --partition={}\n", job.partition);
  if (!job.account.empty())
    check_option("--account", job.account), s += fmt::format("#SBATCH --account={}\n", job.account);
  for (const auto& o : job.sbatch) {
    check_option("--sbatch", o);
    if (o.rfind("--", 0) != 0 || o.size() < 3)
      throw InputError(fmt::format("--sbatch: expected a long sbatch option such as --qos=long, got '{}'", o));
    s += fmt::format("#SBATCH {}\n", o);
  }
  return s;
}

std::string sweep_line(const SlurmJob& job, const std::string& action) {
  return fmt::format("exec {} sweep {} {}\n", shell_quote(job.exe), shell_quote(job.sweep), action);
}

}  // namespace

std::string shell_quote(const std::string& s) {
  std::string out = "'";
  for (const char c : s) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

std::string slurm_array_list(std::vector<std::size_t> indices) {
  std::sort(indices.begin(), indices.end());
  indices.erase(std::unique(indices.begin(), indices.end()), indices.end());
  std::string out;
  for (std::size_t i = 0; i < indices.size();) {
    std::size_t j = i;
    while (j + 1 < indices.size() && indices[j + 1] == indices[j] + 1) ++j;
    if (!out.empty()) out += ',';
    out += j == i ? fmt::format("{}", indices[i]) : fmt::format("{}-{}", indices[i], indices[j]);
    i = j + 1;
  }
  return out;
}

std::string slurm_array_script(const SlurmJob& job) {
  if (job.points.empty()) throw InputError("--slurm: no point left to submit");
  if (job.cpus_per_task < 1) throw InputError(fmt::format("--slurm: cpus per task {} < 1", job.cpus_per_task));
  std::string s = "#!/bin/bash\n";
  s += "# thicken sweep --slurm: task i runs point i of the sweep (its index in `thicken sweep --status`),\n"
       "# through the local sweep's own per-point path: markers, checkpoints, resume.\n";
  s += common_lines(job);
  s += fmt::format("#SBATCH --array={}\n", slurm_array_list(job.points));
  s += "#SBATCH --nodes=1\n#SBATCH --ntasks=1\n";
  s += fmt::format("#SBATCH --cpus-per-task={}\n", job.cpus_per_task);
  if (!job.time.empty()) check_option("--time", job.time), s += fmt::format("#SBATCH --time={}\n", job.time);
  // A requeued task (preemption, node failure, scontrol requeue) appends to its log and resumes
  // from the point's checkpoint.
  s += "#SBATCH --requeue\n#SBATCH --open-mode=append\n";
  check_option("log folder", job.log_dir);
  s += fmt::format("#SBATCH --output={}/%x-%A_%a.log\n", job.log_dir);
  s += fmt::format("export OMP_NUM_THREADS={}\n", job.cpus_per_task);
  s += sweep_line(job, std::string("--point \"$SLURM_ARRAY_TASK_ID\"") + (job.retry_failed ? " --retry-failed" : ""));
  return s;
}

std::string slurm_summary_script(const SlurmJob& job) {
  std::string s = "#!/bin/bash\n";
  s += "# thicken sweep --slurm: the sweep's table (summary.csv, summary.h5) once its array has ended.\n";
  s += common_lines(job);
  s += "#SBATCH --nodes=1\n#SBATCH --ntasks=1\n#SBATCH --cpus-per-task=1\n#SBATCH --time=00:10:00\n";
  check_option("log folder", job.log_dir);
  s += fmt::format("#SBATCH --output={}/%x-summary-%j.log\n", job.log_dir);
  s += sweep_line(job, "--summary");
  return s;
}

}  // namespace thicken::io
