// thicken: the command line (conventions.md "Command line"); thin glue over engine/, io/, analysis/.
#include <fmt/format.h>
#include <CLI/CLI.hpp>

#include <charconv>
#include <cstdio>
#include <exception>
#include <set>
#include <string>

#include "apps/analyze_command.hpp"
#include "apps/cli_checks.hpp"
#include "apps/export_command.hpp"
#include "apps/fss_command.hpp"
#include "apps/pack_command.hpp"
#include "apps/plot_command.hpp"
#include "apps/run_command.hpp"
#include "apps/summary_command.hpp"
#include "apps/sweep_command.hpp"
#include "engine/errors.hpp"
#include "io/message_text.hpp"
#include "io/version.hpp"

namespace {

// A whole number >= min as the option's text, before CLI11 converts it (which would wrap -1 into an
// unsigned 2^64 - 1).
CLI::Validator whole_number(unsigned long long min) {
  return CLI::Validator(
      [min](std::string& v) {
        unsigned long long n = 0;
        const auto [end, err] = std::from_chars(v.data(), v.data() + v.size(), n);
        if (!v.empty() && err == std::errc() && end == v.data() + v.size() && n >= min) return std::string();
        return fmt::format("must be a whole number >= {}, got '{}'", min, v);
      },
      fmt::format("N >= {}", min));
}

const CLI::Validator kNotEmpty = thicken::app::not_empty();

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"thicken: sheared dense suspensions that shear-thicken"};
  app.require_subcommand(1);
  app.set_version_flag("--version", std::string("thicken ") + thicken::io::thicken_version());
  thicken::app::RunOptions run;
  auto* run_cmd = app.add_subcommand("run", "simulate a scene and write its HDF5 output");
  run_cmd->add_option("scene", run.scene, "scene file (TOML)")->required()->check(kNotEmpty);  // '': the defaults
  run_cmd->add_option("--set", run.sets, "override a key: table.key=value (repeatable)");
  run_cmd->add_option("-o,--output", run.output, "output file (overrides output.file)")->check(kNotEmpty);
  run_cmd->add_option("--restart", run.restart, "continue from a checkpoint (output.checkpoint_every)")
      ->check(CLI::ExistingFile);
  run_cmd->add_option("--threads", run.threads, "OpenMP threads (default: all cores; at most the cores)")
      ->check(whole_number(1));
  run_cmd->add_flag("--quiet", run.quiet, "no progress line");
  thicken::app::AnalyzeOptions an;
  auto* an_cmd = app.add_subcommand("analyze",
                                    "contact network, k-neighbour clusters and percolation of "
                                    "thicken trajectories or LAMMPS text dumps");
  an_cmd->add_option("files", an.files, "thicken HDF5 outputs with a trajectory, or LAMMPS dump files")->required();
  an_cmd->add_option("-o,--output", an.output, "HDF5 file for the results")->capture_default_str();
  an_cmd->add_option("--k", an.k, "k values (at least k contacts)")
      ->delimiter(',')
      ->capture_default_str()
      ->check(kNotEmpty);
  an_cmd->add_option("--slab-width", an.slab_width, "slab width of the percolation test (d)")
      ->capture_default_str()
      ->check(kNotEmpty);
  an_cmd->add_option("--criterion", an.criterion, "slab or wrap")->check(CLI::IsMember({"slab", "wrap"}));
  an_cmd->add_flag("--kcore", an.kcore, "also k-cores (Sedes et al. 2022)");
  auto* an_strain_min = an_cmd->add_option("--strain-min", an.strain_min,
                                           "average frames with strain above this "
                                           "(default: every frame)");
  auto* an_dt = an_cmd->add_option("--dt", an.dt, "LAMMPS dumps: time step, so that strain = rate * timestep * dt");
  auto* an_rate = an_cmd->add_option("--rate", an.rate, "LAMMPS dumps: shear rate");
  an_cmd
      ->add_option("--stress-log", an.stress_log,
                   "LAMMPS dumps: the run's log (thermo Step Time v_sxz): its eta_r "
                   "into /summary")
      ->check(CLI::ExistingFile);
  auto* an_eta0 =
      an_cmd->add_option("--eta0", an.eta0, "--stress-log: eta_r = sxz / (eta0 rate)")->capture_default_str();
  an_cmd->add_flag("--json", an.json, "print per-frame and per-run figures as JSON on stdout");
  thicken::app::PackOptions pk;
  auto* pack_cmd = app.add_subcommand("pack", "an overlap-free random packing as a LAMMPS data file");
  pack_cmd->add_option("--N", pk.N, "number of spheres (d = 1)")->capture_default_str()->check(kNotEmpty);
  pack_cmd->add_option("--phi", pk.phi, "volume fraction")->capture_default_str()->check(kNotEmpty);
  pack_cmd->add_option("--seed", pk.seed, "random seed")->capture_default_str()->check(whole_number(0));
  pack_cmd->add_option("-o,--output", pk.output, "data file to write")->capture_default_str();
  thicken::app::SweepOptions sw;
  auto* sweep_cmd = app.add_subcommand("sweep", "run a grid of state points (docs/sweeps.md), resumably");
  sweep_cmd->add_option("sweep", sw.file, "sweep file (TOML)")->required();
  sweep_cmd->add_flag("--dry-run", sw.dry_run, "list the points, their particle-steps and the expected wall time");
  sweep_cmd->add_flag("--status", sw.status, "what is done, running, interrupted, failed and left");
  sweep_cmd->add_flag("--retry-failed", sw.retry_failed, "run the points that failed before again");
  sweep_cmd->add_flag("--quiet", sw.quiet, "no progress lines");
  sweep_cmd->add_flag("--summary", sw.summary,
                      "write the table (summary.csv, summary.h5) from the folder; run nothing");
  auto* point_opt = sweep_cmd->add_option("--point", sw.point,
                                          "run only this point (its index in --status, or its name): a Slurm task");
  auto* slurm_flag = sweep_cmd->add_flag("--slurm", sw.slurm.enabled,
                                         "submit the points left as one Slurm job array (sbatch); with --dry-run "
                                         "write the scripts only");
  point_opt->excludes(slurm_flag);
  sweep_cmd
      ->add_option("--merge", sw.merge,
                   "bring the finished points of FOLDER (this sweep run elsewhere) into this sweep's folder, then "
                   "write the table; run nothing")
      ->excludes(point_opt)
      ->excludes(slurm_flag);
  sweep_cmd->add_option("--partition", sw.slurm.partition, "--slurm: the Slurm partition")->needs(slurm_flag);
  sweep_cmd->add_option("--time", sw.slurm.time, "--slurm: each task's time limit (Slurm's format, e.g. 1-00:00:00)")
      ->needs(slurm_flag);
  sweep_cmd->add_option("--account", sw.slurm.account, "--slurm: the Slurm account")->needs(slurm_flag);
  sweep_cmd
      ->add_option("--sbatch", sw.slurm.sbatch,
                   "--slurm: a further sbatch option, e.g. --sbatch=--qos=long (repeatable)")
      ->allow_extra_args(false)
      ->needs(slurm_flag);
  thicken::app::FssCommandOptions fo;
  auto* fss_cmd =
      app.add_subcommand("fss", "finite-size scaling of a sweep's percolation: rate_c, nu, beta, gamma, sigma");
  fss_cmd->add_option("summary", fo.summary, "a sweep's summary.h5")->required()->check(CLI::ExistingFile);
  fss_cmd->add_option("--k", fo.k, "k of the k-neighbour clusters")->capture_default_str()->check(CLI::Range(1, 12));
  fss_cmd->add_option("--rate-key", fo.rate_key, "the grid key of the control parameter")->capture_default_str();
  fss_cmd->add_option("--bootstrap", fo.bootstrap, "replicas of the measurements, each refitted, for the errors")
      ->capture_default_str()
      ->check(CLI::Range(0, 100000));
  fss_cmd->add_flag("--from-table", fo.from_table,
                    "resample the table's means (binomial R) even where the points' snapshot series are at hand");
  thicken::app::SummaryCommandOptions so;
  auto* summary_cmd =
      app.add_subcommand("summary", "eta_r, contacts and R_k of a run, or of runs of one point combined");
  summary_cmd->add_option("files", so.files, "outputs of thicken run or analyze")->check(CLI::ExistingFile);
  summary_cmd
      ->add_option("--stress-log", so.stress_log,
                   "instead of files: a LAMMPS run's log (thermo Step Time v_sxz), its eta_r by thicken run's "
                   "estimator")
      ->check(CLI::ExistingFile);
  auto* so_rate = summary_cmd->add_option("--rate", so.rate, "--stress-log: the shear rate (strain = rate * time)");
  auto* so_eta0 =
      summary_cmd->add_option("--eta0", so.eta0, "--stress-log: eta_r = sxz / (eta0 rate)")->capture_default_str();
  auto* so_strain_min = summary_cmd->add_option("--strain-min", so.strain_min,
                                                "eta_r and contacts over strain above this (default: the run's "
                                                "run.strain_min, a log's every row)");
  auto* so_strain_max =
      summary_cmd->add_option("--strain-max", so.strain_max, "and up to this strain (default: to the end)");
  summary_cmd
      ->add_option("--reference", so.reference,
                   "a thicken output with a trajectory: each run's RMS position difference from it "
                   "(Lees-Edwards minimum image)")
      ->check(CLI::ExistingFile);
  auto* so_frame =
      summary_cmd->add_option("--frame", so.frame, "--reference: the frame of both (negative: from the end)")
          ->capture_default_str();
  summary_cmd->add_flag("--json", so.json, "as JSON on stdout");
  std::string plot_folder;
  std::vector<std::string> plot_args;
  auto* plot_cmd = app.add_subcommand("plot", "the paper's figures of a sweep folder (PNG; --pdf also PDF)");
  plot_cmd->add_option("folder", plot_folder, "a sweep's output folder")->required()->check(CLI::ExistingDirectory);
  // Everything after the folder goes to scripts/plot_study.py in its order (--k K, --point NAME,
  // --pdf, -o OUTDIR): kept as extras, since a positional list would take OUTDIR away from its -o.
  plot_cmd->allow_extras();
  const auto export_cmds = thicken::app::add_export_commands(app);
  for (CLI::Option* o :
       {an_strain_min, an_dt, an_rate, an_eta0, point_opt, so_rate, so_eta0, so_strain_min, so_strain_max, so_frame})
    o->check(kNotEmpty);
  // CLI11 says only "A subcommand is required" for a misspelt one: name it.
  const std::string first = argc > 1 ? argv[1] : "";
  if (!first.empty() && first[0] != '-' &&
      !std::set<std::string>{"run", "analyze", "pack", "sweep", "fss", "summary", "plot", "export"}.count(first)) {
    std::fprintf(stderr,
                 "thicken: error: unknown command '%s' (commands: run, analyze, pack, sweep, fss, summary, plot, "
                 "export; thicken --help)\n",
                 thicken::io::clip(first).c_str());
    return 2;
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    if (e.get_exit_code() == 0) return app.exit(e);  // --help, --version
    // One line, whatever the option's value held (CLI11 echoes it).
    std::fprintf(stderr, "thicken: error: %s (thicken --help)\n", thicken::io::short_message(e.what()).c_str());
    return 2;
  }
  try {
    if (*run_cmd) return thicken::app::run_command(run);
    if (*an_cmd) {
      an.strain_min_given = an_strain_min->count() > 0;
      an.dt_given = an_dt->count() > 0, an.rate_given = an_rate->count() > 0, an.eta0_given = an_eta0->count() > 0;
      return thicken::app::analyze_command(an);
    }
    if (*pack_cmd) return thicken::app::pack_command(pk);
    if (*sweep_cmd) return thicken::app::sweep_command(sw);
    if (*fss_cmd) return thicken::app::fss_command(fo);
    if (*summary_cmd) {
      so.rate_given = so_rate->count() > 0, so.eta0_given = so_eta0->count() > 0;
      so.strain_min_given = so_strain_min->count() > 0, so.strain_max_given = so_strain_max->count() > 0;
      so.frame_given = so_frame->count() > 0;
      return thicken::app::summary_command(so);
    }
    if (export_cmds->chosen()) return export_cmds->run();
    if (*plot_cmd) {
      for (const auto& e : plot_cmd->remaining()) plot_args.push_back(e);
      return thicken::app::plot_command(plot_folder, plot_args);
    }
  } catch (const thicken::InputError& e) {
    std::fprintf(stderr, "thicken: error: %s\n", thicken::io::short_message(e.what()).c_str());
    return 2;
  } catch (const thicken::NumericalError& e) {
    std::fprintf(stderr, "thicken: numerical failure: %s\n", thicken::io::short_message(e.what()).c_str());
    return 3;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "thicken: %s\n", thicken::io::short_message(e.what()).c_str());
    return 1;
  }
  return 1;
}
