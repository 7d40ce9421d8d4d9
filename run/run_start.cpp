#include "run/run_start.hpp"

#include <fmt/format.h>

#include <optional>

#include "engine/errors.hpp"
#include "io/resume.hpp"
#include "run/dt_from_error.hpp"
#include "run/initial_state.hpp"

namespace thicken::run {

namespace {

// A start for the constructor from a checkpoint's particles (restore_state then sets everything).
InitialState state_positions(const SimulationState& st, const Scene& s) {
  InitialState init;
  init.L[0] = init.L[1] = init.L[2] = s.system.L;
  init.strain = st.strain0 + s.flow.rate * st.time;  // the LE offset the positions belong to
  const std::size_t n = st.particles.size();
  init.x.resize(n), init.y.resize(n), init.z.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    const auto t = st.particles.tag[i];
    init.x[t] = st.particles.x[i], init.y[t] = st.particles.y[i], init.z[t] = st.particles.z[i];
  }
  return init;
}

}  // namespace

RunStart start_run(const Scene& given, const std::string& restart) {
  Scene scene = given;
  std::optional<SimulationState> saved;
  std::optional<Scene> its_run;  // the scene the checkpoint was written with
  io::RunProgress at_checkpoint;
  std::optional<io::DtChoice> dt_choice;
  if (!restart.empty()) {
    std::string saved_toml;
    saved = io::read_checkpoint(restart, &saved_toml, &at_checkpoint);
    its_run = io::load_saved_scene(restart, saved_toml);
    io::check_same_physics(restart, *its_run, scene);
    io::adopt_dt_choice(restart, at_checkpoint, *its_run);
    io::check_checkpoint_run(restart, *saved, *its_run);
    io::adopt_dt_choice(restart, at_checkpoint, scene);
    if (scene.integrator.dt_error > 0) dt_choice = at_checkpoint.dt_choice;
  }
  const bool resume = saved && io::output_continues(scene.output.file, at_checkpoint);
  if (resume) io::check_same_output_layout(restart, *its_run, scene);
  const InitialState init = saved ? state_positions(*saved, scene) : make_initial_state(scene);
  if (!saved && scene.integrator.dt_error > 0) {
    dt_choice = choose_time_step(scene, init);
    scene.integrator.dt_chosen = dt_choice->dt;
  }
  Simulation sim(scene, init);
  if (saved) sim.restore_state(*saved);
  const Cadence cadence = make_cadence(scene, sim.physics());
  // A checkpoint at the end of the run restarted into a new output would have nothing to average:
  // its output is gone (or was not this run's), and only a rerun can make the averages again.
  if (saved && !resume && sim.steps() >= cadence.total)
    throw InputError(
        fmt::format("{}: --restart: the checkpoint is at the end of the run (step {}), but {} does not "
                    "hold the run it belongs to (missing, another run's, or cut short by a crash), so "
                    "there is nothing to compute the averages from: run again without --restart",
                    restart, sim.steps(), scene.output.file));
  return RunStart{scene, restart, at_checkpoint, resume, std::move(sim), cadence, std::move(dt_choice)};
}

}  // namespace thicken::run
