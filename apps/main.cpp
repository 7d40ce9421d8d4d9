// thicken: the command line (conventions.md "Command line"); thin glue over engine/, io/, analysis/.
#include <CLI/CLI.hpp>

#include <cstdio>
#include <exception>

#include "apps/run_command.hpp"
#include "engine/errors.hpp"

int main(int argc, char** argv) {
  CLI::App app{"thicken: sheared dense suspensions that shear-thicken"};
  app.require_subcommand(1);
  thicken::app::RunOptions run;
  auto* run_cmd = app.add_subcommand("run", "simulate a scene and write its HDF5 output");
  run_cmd->add_option("scene", run.scene, "scene file (TOML)")->required();
  run_cmd->add_option("--set", run.sets, "override a key: table.key=value (repeatable)");
  run_cmd->add_option("-o,--output", run.output, "output file (overrides output.file)");
  run_cmd->add_option("--threads", run.threads, "OpenMP threads (default: all cores)")->check(CLI::PositiveNumber);
  run_cmd->add_flag("--quiet", run.quiet, "no progress line");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 2;
  }
  try {
    if (*run_cmd) return thicken::app::run_command(run);
  } catch (const thicken::InputError& e) {
    std::fprintf(stderr, "thicken: error: %s\n", e.what());
    return 2;
  } catch (const thicken::NumericalError& e) {
    std::fprintf(stderr, "thicken: numerical failure: %s\n", e.what());
    return 3;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "thicken: %s\n", e.what());
    return 1;
  }
  return 1;
}
