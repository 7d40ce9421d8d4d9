#include "apps/export_command.hpp"

#include <fmt/format.h>

#include <cstdio>
#include <filesystem>

#include "apps/cli_checks.hpp"
#include "engine/errors.hpp"
#include "engine/physics.hpp"
#include "io/lammps_data.hpp"
#include "io/lammps_input_write.hpp"
#include "io/output_lock.hpp"
#include "io/output_path.hpp"
#include "io/scene.hpp"
#include "run/initial_state.hpp"

namespace thicken::app {

int export_lammps_command(const ExportLammpsOptions& opt) {
  const Scene scene = io::load_scene(opt.scene, opt.sets);
  const Physics ph = make_physics(scene);
  io::LammpsExportFiles files;
  files.scene_label = opt.scene;
  // Everything that can refuse the scene runs before the folder is touched.
  const io::LammpsInput in = io::make_lammps_input(scene, ph, files);
  const InitialState init = run::make_initial_state(scene);

  namespace fs = std::filesystem;
  if (opt.dir.empty()) throw InputError("-o: an empty folder name (give the folder for in.lammps and initial.data)");
  io::check_path_text(opt.dir, "-o");
  std::error_code ec;
  fs::create_directories(opt.dir, ec);
  if (ec || !fs::is_directory(opt.dir))
    throw InputError(fmt::format("{}: -o: cannot create the folder{}", opt.dir, ec ? ": " + ec.message() : ""));
  const fs::path dir(opt.dir);
  for (const auto& name : {files.data, std::string("in.lammps")}) io::check_output_path((dir / name).string(), "-o");
  // Never files another command is writing.
  const io::OutputLock data_lock((dir / files.data).string(), "export"),
      input_lock((dir / "in.lammps").string(), "export");
  // The start thicken's run takes: positions of the packing or data file, velocities on the flow.
  io::LammpsVelocities v;
  const std::size_t n = init.x.size();
  v.vx.resize(n), v.vy.assign(n, 0.0), v.vz.assign(n, 0.0);
  v.wx.assign(n, 0.0), v.wy.assign(n, ph.omega_flow_y()), v.wz.assign(n, 0.0);
  for (std::size_t i = 0; i < n; ++i) v.vx[i] = ph.rate * init.z[i];
  io::write_lammps_data((dir / files.data).string(), init.x, init.y, init.z, init.L,
                        fmt::format("thicken export lammps: the start of {} (d = 1, m = 1)", opt.scene), &v);
  io::write_text_file((dir / "in.lammps").string(), in.text);
  std::size_t matched = 0;
  for (const auto& d : in.differences) matched += !d.match.empty();
  std::printf("export lammps: N %zu, %llu steps of dt %g -> %s, %s\n", n, static_cast<unsigned long long>(in.steps),
              in.dt, (dir / "in.lammps").c_str(), (dir / files.data).c_str());
  std::printf("  %zu differences from thicken's model listed in in.lammps (%zu with a thicken switch)\n",
              in.differences.size(), matched);
  std::printf("  run:      cd %s && mpirun -np 2 lmp -in in.lammps\n", opt.dir.c_str());
  std::printf("  analyse:  thicken analyze %s --dt %.17g --rate %.17g\n", (dir / files.dump).c_str(), ph.dt, ph.rate);
  return 0;
}

int export_ovito_command(const OvitoFrameOptions& opt) {
  const OvitoFrameWritten w = write_ovito_frame(opt);
  std::printf(
      "export ovito: %s frame %lld (strain %.4g): N %zu, %zu contacts, %zu %d-neighbour particles in %zu "
      "clusters%s\n  particles: %s\n  contacts:  %s (dump local: batom1 batom2 k_bond)\n",
      opt.file.c_str(), static_cast<long long>(opt.frame), w.strain, w.particles, w.contacts, w.members, opt.k,
      w.clusters, w.percolating ? ", one percolating" : "", w.atoms.c_str(), w.bonds.c_str());
  return 0;
}

ExportCommands::ExportCommands(CLI::App& app)
    : parent_(app.add_subcommand("export", "write a scene in another program's formats")) {
  parent_->require_subcommand(1);
  add_lammps();
  add_ovito();
}

void ExportCommands::add_lammps() {
  auto* c = parent_->add_subcommand("lammps", "the scene as a LAMMPS input script and data file (docs/export.md)");
  c->add_option("scene", lammps_.scene, "scene file (TOML)")->required()->check(not_empty());
  c->add_option("--set", lammps_.sets, "override a key: table.key=value (repeatable)");
  c->add_option("-o,--output", lammps_.dir, "folder for in.lammps and initial.data")->required();
  formats_.push_back({c, [this] { return export_lammps_command(lammps_); }});
}

void ExportCommands::add_ovito() {
  auto* c = parent_->add_subcommand("ovito",
                                    "one trajectory frame as LAMMPS dumps for OVITO: particles with "
                                    "degree, k-cluster and stress, contacts as bonds (docs/export.md)");
  c->add_option("file", ovito_.file, "thicken HDF5 output with a trajectory")->required();
  c->add_option("--frame", ovito_.frame, "frame index (negative: from the end)")
      ->capture_default_str()
      ->check(not_empty());
  c->add_option("--k", ovito_.k, "clusters of particles with at least k contacts")
      ->capture_default_str()
      ->check(not_empty());
  c->add_option("--slab-width", ovito_.slab_width, "slab width of the percolation test (d)")
      ->capture_default_str()
      ->check(not_empty());
  c->add_option("-o,--output", ovito_.output, "prefix of PREFIX.dump and PREFIX.bonds.dump")->required();
  formats_.push_back({c, [this] { return export_ovito_command(ovito_); }});
}

int ExportCommands::run() const {
  for (const auto& f : formats_)
    if (f.command->parsed()) return f.run();
  return 1;
}

std::unique_ptr<ExportCommands> add_export_commands(CLI::App& app) { return std::make_unique<ExportCommands>(app); }

}  // namespace thicken::app
