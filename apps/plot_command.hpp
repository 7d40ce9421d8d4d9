#pragma once
#include <string>
#include <vector>

namespace thicken::app {

// `thicken plot FOLDER [args]`: the paper's figures of a sweep folder by scripts/plot_study.py
// through Debian's /usr/bin/python3 (matplotlib, h5py); its exit code.
int plot_command(const std::string& folder, const std::vector<std::string>& args);

}  // namespace thicken::app
