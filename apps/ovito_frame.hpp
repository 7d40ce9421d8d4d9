#pragma once
// One trajectory frame for OVITO (and Fig. 5 of `thicken plot`): a LAMMPS dump of the particles with
// their velocity, image, contact degree, k-neighbour cluster id, whether that cluster percolates,
// and their stress; and the contacts as bonds in a `dump local`.
#include <cstdint>
#include <string>

namespace thicken::app {

struct OvitoFrameOptions {
  std::string file;          // a thicken output with a trajectory
  std::int64_t frame = -1;   // < 0 counts from the end
  int k = 4;                 // clusters of k-neighbour particles (at least k contacts)
  double slab_width = 0.45;  // the percolation test's slabs (d)
  std::string output;        // prefix: <output>.dump and <output>.bonds.dump
};

struct OvitoFrameWritten {
  std::string atoms, bonds;
  std::size_t particles = 0, contacts = 0, members = 0, clusters = 0;
  bool percolating = false;
  double strain = 0;
};

// InputError naming the file, frame or option when they do not fit.
OvitoFrameWritten write_ovito_frame(const OvitoFrameOptions& o);

}  // namespace thicken::app
