#pragma once
#include "analysis/snapshot.hpp"
#include "engine/simulation.hpp"

namespace thicken::app {
// Copies the engine's state into the analyses' plain snapshot (tag order), with its contact list:
// every pair with r < d under the current LE image, with |F_n| = k (d - r) and |F_t| = k_t |xi_t|.
void fill_snapshot(const Simulation& sim, analysis::Snapshot& out, bool with_contacts = true);
}  // namespace thicken::app
