#pragma once
// The plain state the analyses work on, in situ or read from a file: nothing of the engine's internals.
#include <cstdint>
#include <vector>

namespace thicken::analysis {

struct Contact {
  std::int32_t i, j;  // indices into the snapshot's particle arrays
  double fn = 0.0;    // normal force magnitude (optional)
  double ft = 0.0;    // tangential force magnitude (optional)
};

struct Snapshot {
  double strain = 0.0;
  double time = 0.0;
  double L[3] = {0, 0, 0};        // orthogonal box edges, origin at 0
  double le_offset = 0.0;         // Lees-Edwards offset in x of the image above (z + Lz), in [0, Lx)
  std::vector<double> x, y, z;    // wrapped positions in [0, L)
  std::vector<double> radius;     // per particle; empty = all 0.5
  std::vector<Contact> contacts;  // optional: if empty the analyses find contacts r < a_i + a_j
  std::size_t size() const { return x.size(); }
};

}  // namespace thicken::analysis
