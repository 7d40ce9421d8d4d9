#pragma once
// The files a scene's run writes: its output and, with output.checkpoint_every, the checkpoint
// beside it (written through a temporary and renamed).
#include <string>

#include "engine/params.hpp"

namespace thicken::run {

inline std::string checkpoint_of(const std::string& output) { return output + ".ckpt"; }

// Every file the run writes can be written and is none of its inputs (the scene file, the data
// file it starts from, the checkpoint it restarts from, which the new checkpoint may replace):
// InputError naming `option` (output.file or -o) otherwise, before anything runs.
void check_run_files(const Scene& scene, const std::string& scene_file, const std::string& restart,
                     const std::string& option);

}  // namespace thicken::run
