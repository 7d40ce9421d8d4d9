#include "run/run_files.hpp"

#include <fmt/format.h>

#include "io/output_path.hpp"

namespace thicken::run {

void check_run_files(const Scene& scene, const std::string& scene_file, const std::string& restart,
                     const std::string& option) {
  const std::string& output = scene.output.file;
  const std::string init = scene.system.init == "pack" ? "" : scene.system.init;
  io::check_output_path(output, option);
  io::check_not_an_input(output, option, {scene_file, init, restart});
  if (scene.output.checkpoint_every > 0) {
    const std::string checkpoint = checkpoint_of(output);
    const std::string what = fmt::format("{} {}: its checkpoint", option, output);
    io::check_output_path(checkpoint, what);
    io::check_output_path(checkpoint + ".tmp", what);
    io::check_not_an_input(checkpoint, what, {scene_file, init});  // it continues --restart's own
  }
}

}  // namespace thicken::run
