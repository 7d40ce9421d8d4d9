#pragma once
// How the engine's state becomes the analyses' plain snapshot (positions in tag order, box, and
// with_contacts the contact list), given to the observers that need one by whoever drives the run
// (`thicken run`: fill_snapshot of apps/engine_snapshot.cpp).
#include "analysis/snapshot.hpp"
#include "engine/simulation.hpp"

namespace thicken::run {

using SnapshotFill = void (*)(const Simulation& sim, analysis::Snapshot& out, bool with_contacts);

}  // namespace thicken::run
