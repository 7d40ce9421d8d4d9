#include "apps/run_command.hpp"

#include <omp.h>

#include <algorithm>
#include <cstdio>

#include "apps/engine_snapshot.hpp"
#include "apps/progress.hpp"
#include "apps/run_report.hpp"
#include "io/scene.hpp"
#include "run/run_files.hpp"
#include "run/scene_run.hpp"

namespace thicken::app {

namespace {

// More threads than cores only wait for each other (280x slower at 64 on 2 cores): clamped.
void use_threads(int threads) {
  const int cores = std::max(1, omp_get_num_procs());
  const int asked = threads > 0 ? threads : omp_get_max_threads();
  if (asked > cores)
    std::fprintf(stderr, "thicken: warning: %d threads asked (%s) on %d cores: running with %d\n", asked,
                 threads > 0 ? "--threads" : "OMP_NUM_THREADS", cores, cores);
  omp_set_num_threads(std::min(asked, cores));
}

}  // namespace

int run_command(const RunOptions& opt) {
  Scene scene = io::load_scene(opt.scene, opt.sets);
  if (!opt.output.empty()) scene.output.file = opt.output;
  run::check_run_files(scene, opt.scene, opt.restart, opt.output.empty() ? "output.file" : "-o");
  for (const auto& w : io::scene_warnings(scene)) std::fprintf(stderr, "thicken: warning: %s\n", w.c_str());
  use_threads(opt.threads);
  if (scene.integrator.dt_error > 0 && opt.restart.empty() && !opt.quiet)
    std::fprintf(stderr, "thicken: integrator.dt_error: measuring the step in %g strain of paired shadow runs\n",
                 scene.integrator.dt_window);
  run::RunStart start = run::start_run(scene, opt.restart);
  if (start.restarted() && !start.resumes_output)  // said, since the averages then leave out what came before
    std::fprintf(stderr,
                 "thicken: warning: %s does not hold the run of %s (missing, another run's, or damaged): a "
                 "new output starts at the checkpoint (strain %.4g), and its averages hold only the samples "
                 "from there on\n",
                 scene.output.file.c_str(), opt.restart.c_str(), start.sim.strain());
  run::SceneRun r(std::move(start), fill_snapshot);
  Progress progress(opt.quiet, scene.run.progress_every);
  const Simulation& sim = r.sim();
  if (!opt.quiet)
    std::fprintf(stderr, "thicken run %s -> %s: N %zu, L %.4g, rate %.4g, k %.4g, dt %.4g, %llu steps, %d threads\n",
                 opt.scene.c_str(), scene.output.file.c_str(), sim.particles().size(), sim.box().L[0],
                 sim.physics().rate, sim.physics().kn, sim.dt(),
                 static_cast<unsigned long long>(r.run().cadence().total), omp_get_max_threads());
  r.advance({&progress});
  if (r.run().ending() == run::Ending::output_failure) {  // exit 1: the input was fine
    const run::Series& ser = r.series();
    std::fprintf(stderr, "thicken: error: %s\n", r.run().failure().c_str());
    std::fprintf(
        stderr,
        "thicken: the output %s holds what was flushed before the failure (up to %zu samples, "
        "strain %.4g)%s\n",
        scene.output.file.c_str(), ser.size(), ser.last_strain(),
        r.run().cadence().checkpoint ? "; its last checkpoint is whole: free space and run again with --restart" : "");
    return 1;
  }
  r.write_summary();
  if (r.checks_time_step() && !opt.quiet)
    std::fprintf(stderr, "check_dt: rerunning %g strain at dt and dt/2\n", scene.run.check_window);
  r.finish();
  return report_run(r);
}

}  // namespace thicken::app
