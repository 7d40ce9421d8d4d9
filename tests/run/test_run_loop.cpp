// The run loop of run/ used directly: the same bits as `thicken run` of the same scene (the loop
// alone for the time series, SceneRun for the whole output), its observers called in their order,
// its stop rules and checkpoints.
#include <gtest/gtest.h>

#include <omp.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "io/checkpoint.hpp"
#include "io/h5.hpp"
#include "io/scene.hpp"
#include "run/initial_state.hpp"
#include "run/run.hpp"
#include "run/scene_run.hpp"
#include "tests/apps/h5_compare.hpp"
#include "tests/apps/run_thicken.hpp"

namespace thicken {
namespace {

namespace fs = std::filesystem;

fs::path tmp(const std::string& name) { return testing::scratch_path("thicken-test-run-loop", name); }

// A short sheared run with several stress passes per sample and a sample that does not divide the
// run, without analysis (whose snapshots apps/ fills).
std::string scene_file() {
  const fs::path p = tmp("loop.toml");
  std::ofstream(p) << "[system]\nN = 300\nphi = 0.5\nseed = 3\n[flow]\nrate = 5.0\n[contact]\nk0 = 1e5\n"
                   << "[thermal]\nlubrication_noise = true\n[run]\nstrain = 0.3\nstrain_min = 0.1\n"
                   << "[output]\nsample_every = 0.007\nstress_every = 3\n[analysis]\nenabled = false\n";
  return p.string();
}

void no_snapshot(const Simulation&, analysis::Snapshot&, bool) { ADD_FAILURE() << "a snapshot without analysis"; }

TEST(RunLoop, TheLoopAloneGivesTheTimeSeriesOfThickenRun) {
  const std::string s = scene_file();
  const fs::path out = tmp("loop-cli.h5");
  ASSERT_EQ(testing::sh("run " + s + " --quiet --threads 1 -o " + out.string()).code, 0);
  const Scene scene = io::load_scene(s);
  Simulation sim(scene, run::make_initial_state(scene));
  run::Run r(sim, run::make_cadence(scene, sim.physics()), scene.run.strain_min);
  r.advance();
  ASSERT_FALSE(r.failed()) << r.failure();
  EXPECT_EQ(r.stopped_on(), "strain");
  EXPECT_EQ(r.last_step(), sim.physics().steps_of(scene.run.strain));
  const auto f = io::h5::File::open(out.string());
  const run::Series& ser = r.series();
  ASSERT_GT(ser.size(), 10u);
  for (const auto& [name, v] :
       {std::pair{"strain", &ser.strain}, std::pair{"time", &ser.time}, std::pair{"eta_r", &ser.eta_r},
        std::pair{"max_overlap", &ser.overlap}, std::pair{"mean_contacts", &ser.contacts}})
    EXPECT_EQ(f.read<double>(std::string("timeseries/") + name), *v) << name;
}

TEST(RunLoop, SceneRunWritesTheOutputOfThickenRun) {
  const std::string s = scene_file();
  const fs::path cli = tmp("scene-cli.h5"), lib = tmp("scene-lib.h5");
  ASSERT_EQ(testing::sh("run " + s + " --quiet --threads 1 -o " + cli.string()).code, 0);
  Scene scene = io::load_scene(s);
  scene.output.file = lib.string();
  omp_set_num_threads(1);
  {
    run::SceneRun r(run::start_run(scene, ""), no_snapshot);
    r.advance();
    ASSERT_EQ(r.run().ending(), run::Ending::strain);
    r.write_summary();
    r.finish();
  }
  testing::expect_same_results(cli.string(), lib.string(), testing::kTimingAttributes);
}

// Records the hooks in the order the loop calls them.
struct Recorder : run::Observer {
  std::vector<std::string> calls;
  std::uint64_t virials_every = 0;
  bool needs_virials(std::uint64_t k) const override { return virials_every && k % virials_every == 0; }
  void stepped(const run::Run&, std::uint64_t k) override { calls.push_back("stepped " + std::to_string(k)); }
  void sampled(const run::Run& r, const io::TimeSample&) override {
    calls.push_back("sampled " + std::to_string(r.series().size()));
  }
  void progressed(const run::Run&, std::uint64_t k) override { calls.push_back("progressed " + std::to_string(k)); }
  void sync(io::RunProgress& p) override {
    calls.push_back("sync");
    p.trajectory_rows = 2;
  }
  void finished() override { calls.push_back("finished"); }
};

TEST(RunLoop, ObserversStopRulesAndCheckpointsInTheirOrder) {
  const Scene scene = io::load_scene(scene_file());
  Simulation sim(scene, run::make_initial_state(scene));
  run::Cadence c;
  c.total = 10, c.sample = 2, c.stress = 1, c.checkpoint = 4;
  run::Run r(sim, c, 0.0);
  Recorder rec;
  rec.virials_every = 3;  // a stress pass of its own on steps the sample does not want: the same series
  r.observe(rec);
  r.stop_when({"three samples", [](const run::Series& s) { return s.size() == 3; }});
  const fs::path ckpt = tmp("loop.ckpt");
  r.checkpoint_to(ckpt.string(), io::scene_to_toml(scene), 0.0);
  r.advance();
  EXPECT_EQ(r.ending(), run::Ending::stop_rule);
  EXPECT_EQ(r.stopped_on(), "three samples");
  EXPECT_EQ(r.last_step(), 6u);
  const std::vector<std::string> want = {"stepped 1",    "progressed 1", "stepped 2",    "sampled 0", "progressed 2",
                                         "stepped 3",    "progressed 3", "stepped 4",    "sampled 1", "sync",
                                         "progressed 4", "stepped 5",    "progressed 5", "stepped 6", "sampled 2",
                                         "sync",         "finished"};
  EXPECT_EQ(rec.calls, want);
  // The checkpoint of the stop: the loop's state with what the observers counted.
  io::RunProgress p;
  const SimulationState st = io::read_checkpoint(ckpt.string(), nullptr, &p);
  EXPECT_EQ(st.step, 6u);
  EXPECT_EQ(p.timeseries_rows, 3);
  EXPECT_EQ(p.trajectory_rows, 2);
  EXPECT_EQ(p.acc_count, 0);
  EXPECT_EQ(p.last_strain, r.series().strain.back());
}

}  // namespace
}  // namespace thicken
