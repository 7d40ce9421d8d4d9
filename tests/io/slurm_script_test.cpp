// The batch scripts of `thicken sweep --slurm` (io/slurm_script.hpp): the #SBATCH lines Slurm reads
// and, run by bash itself, the exact command line a task runs.
#include "io/slurm_script.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include "engine/errors.hpp"

namespace thicken::io {
namespace {

namespace fs = std::filesystem;

SlurmJob job() {
  SlurmJob j;
  j.name = "thicken-flow";
  j.exe = "/opt/thicken/bin/thicken";
  j.sweep = "/home/a user/it's/flow.toml";  // a space and a quote: both must reach thicken intact
  j.log_dir = "/scratch/flow/slurm";
  j.points = {3, 0, 2, 7, 8, 2};
  j.cpus_per_task = 2;
  return j;
}

// `bash script` with `env` before it: its stdout.
std::string run_bash(const std::string& script, const std::string& env) {
  // One file per process: two builds' suites (or ctest -j) running at once must not share it.
  const fs::path p = fs::temp_directory_path() / ("thicken-test-slurm-script-" + std::to_string(::getpid()) + ".sh");
  std::ofstream(p) << script;
  FILE* f = ::popen((env + " bash " + p.string()).c_str(), "r");
  std::string out;
  char buf[512];
  while (std::size_t n = std::fread(buf, 1, sizeof buf, f)) out.append(buf, n);
  ::pclose(f);
  fs::remove(p);
  return out;
}

bool has_line(const std::string& text, const std::string& line) {
  return ("\n" + text).find("\n" + line + "\n") != std::string::npos;
}

TEST(SlurmScript, ArrayListIsSortedUniqueRanges) {
  EXPECT_EQ(slurm_array_list({3, 0, 2, 7, 8, 2}), "0,2-3,7-8");
  EXPECT_EQ(slurm_array_list({5}), "5");
  EXPECT_EQ(slurm_array_list({0, 1, 2, 3}), "0-3");
  EXPECT_EQ(slurm_array_list({9, 1, 4}), "1,4,9");
}

TEST(SlurmScript, ArrayScriptAsksOnePointPerTaskWithTheSweepsThreads) {
  SlurmJob j = job();
  const std::string s = slurm_array_script(j);
  EXPECT_EQ(s.rfind("#!/bin/bash\n", 0), 0u);
  for (const char* line :
       {"#SBATCH --job-name=thicken-flow", "#SBATCH --array=0,2-3,7-8", "#SBATCH --nodes=1", "#SBATCH --ntasks=1",
        "#SBATCH --cpus-per-task=2", "#SBATCH --requeue", "#SBATCH --open-mode=append",
        "#SBATCH --output=/scratch/flow/slurm/%x-%A_%a.log", "export OMP_NUM_THREADS=2"})
    EXPECT_TRUE(has_line(s, line)) << line << "\n" << s;
  // The cluster's defaults unless given
  EXPECT_EQ(s.find("--partition"), std::string::npos);
  EXPECT_EQ(s.find("--time"), std::string::npos);
  EXPECT_EQ(s.find("--account"), std::string::npos);
  j.partition = "long", j.time = "1-00:00:00", j.account = "dst", j.sbatch = {"--qos=high", "--exclusive"};
  const std::string t = slurm_array_script(j);
  for (const char* line : {"#SBATCH --partition=long", "#SBATCH --time=1-00:00:00", "#SBATCH --account=dst",
                           "#SBATCH --qos=high", "#SBATCH --exclusive"})
    EXPECT_TRUE(has_line(t, line)) << line << "\n" << t;
  // sbatch stops reading #SBATCH at the first command: every one comes before it
  EXPECT_LT(t.rfind("#SBATCH"), t.find("\nexport"));
}

TEST(SlurmScript, TaskRunsTheSweepsOwnPointPath) {
  SlurmJob j = job();
  j.exe = "/bin/echo";  // bash runs the script; echo shows the words thicken would get
  EXPECT_EQ(run_bash(slurm_array_script(j), "SLURM_ARRAY_TASK_ID=7"), "sweep /home/a user/it's/flow.toml --point 7\n");
  j.retry_failed = true;
  EXPECT_EQ(run_bash(slurm_array_script(j), "SLURM_ARRAY_TASK_ID=0"),
            "sweep /home/a user/it's/flow.toml --point 0 --retry-failed\n");
  EXPECT_EQ(run_bash(slurm_summary_script(j), ""), "sweep /home/a user/it's/flow.toml --summary\n");
  // OMP_NUM_THREADS is the task's cpus
  j.exe = "/usr/bin/printenv";
  std::string s = slurm_array_script(j);
  s.replace(s.find("exec '/usr/bin/printenv'"), std::string::npos, "exec /usr/bin/printenv OMP_NUM_THREADS\n");
  EXPECT_EQ(run_bash(s, ""), "2\n");
}

TEST(SlurmScript, SummaryJobIsOneSmallTaskWithTheUsersOptions) {
  SlurmJob j = job();
  j.partition = "long", j.account = "dst";
  const std::string s = slurm_summary_script(j);
  for (const char* line : {"#SBATCH --partition=long", "#SBATCH --account=dst", "#SBATCH --cpus-per-task=1",
                           "#SBATCH --output=/scratch/flow/slurm/%x-summary-%j.log"})
    EXPECT_TRUE(has_line(s, line)) << line << "\n" << s;
  EXPECT_EQ(s.find("--array"), std::string::npos);
}

TEST(SlurmScript, OptionsSlurmWouldMisreadAreInputErrors) {
  for (auto bad : {+[](SlurmJob& j) { j.partition = "long\n#SBATCH --x"; }, +[](SlurmJob& j) { j.time = "1 00"; },
                   +[](SlurmJob& j) { j.sbatch = {"qos=high"}; }, +[](SlurmJob& j) { j.account = "a b"; },
                   +[](SlurmJob& j) { j.points.clear(); }, +[](SlurmJob& j) { j.log_dir = "/with space"; }}) {
    SlurmJob j = job();
    bad(j);
    EXPECT_THROW(slurm_array_script(j), InputError);
  }
}

TEST(SlurmScript, ShellQuoteSurvivesBash) {
  for (const std::string s : {"plain", "a b", "it's", "$HOME `x` \"q\" \\n *", ""})
    EXPECT_EQ(run_bash("printf '%s' " + shell_quote(s) + "\n", ""), s) << s;
}

}  // namespace
}  // namespace thicken::io
