#pragma once
// `thicken export <format>`: a scene or a run written in another program's formats. One
// sub-subcommand per format, each registered by its own add_* function in export_command.cpp.
#include <CLI/CLI.hpp>

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "apps/ovito_frame.hpp"

namespace thicken::app {

struct ExportLammpsOptions {
  std::string scene;
  std::vector<std::string> sets;
  std::string dir;
};

// `thicken export lammps SCENE -o DIR`: DIR/in.lammps and DIR/initial.data, the scene in stock LAMMPS
// styles from thicken's own start (docs/export.md). Returns the exit code.
int export_lammps_command(const ExportLammpsOptions& opt);

// `thicken export ovito FILE.h5 --frame F -o PREFIX`: PREFIX.dump and PREFIX.bonds.dump, one
// trajectory frame for OVITO (apps/ovito_frame.hpp). Returns the exit code.
int export_ovito_command(const OvitoFrameOptions& opt);

// The registered `export` subcommand: after parsing, run() runs the format that was chosen.
class ExportCommands {
 public:
  explicit ExportCommands(CLI::App& app);
  bool chosen() const { return parent_->parsed(); }
  int run() const;

 private:
  struct Format {
    CLI::App* command;
    std::function<int()> run;
  };
  void add_lammps();
  void add_ovito();
  CLI::App* parent_;
  std::vector<Format> formats_;
  ExportLammpsOptions lammps_;
  OvitoFrameOptions ovito_;
};

// Registers `thicken export` with its formats on app; keep the result alive until after parsing.
std::unique_ptr<ExportCommands> add_export_commands(CLI::App& app);

}  // namespace thicken::app
