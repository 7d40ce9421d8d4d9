#pragma once
// LAMMPS text dump files (`dump custom`, https://docs.lammps.org/dump.html), read into analysis
// snapshots and written from them (for OVITO and for cross-checks with LAMMPS). A triclinic box
// with an xz tilt is a Lees-Edwards box: the image above (z + Lz) is shifted by xz in x, as in
// thicken (x = flow, z = gradient; no axes are swapped).
#include <cstdint>
#include <fstream>
#include <memory>
#include <string>
#include <vector>

#include "analysis/snapshot.hpp"
#include "io/line_reader.hpp"

namespace thicken::io {

struct DumpFrame {
  std::int64_t timestep = 0;
  std::vector<std::int64_t> id;  // ascending; the snapshot's arrays follow this order
  std::vector<int> type;         // empty when the dump has no type column
  double lo[3] = {0, 0, 0};      // the box's lower corner; snapshot positions are relative to it
  double tilt[3] = {0, 0, 0};    // xy xz yz as in the file (0 for an orthogonal box)
  bool triclinic = false;
  analysis::Snapshot snap;  // wrapped positions in [0, L), le_offset = xz mod Lx in [0, Lx)
  std::size_t size() const { return id.size(); }
};

struct DumpReadOptions {
  // Time step and shear rate of the run, to fill snap.time = timestep * dt and snap.strain =
  // rate * time. Without them (dt = 0) time is the timestep count (or ITEM: TIME when present) and
  // strain is the box's tilt strain xz / Lz, which restarts at every LAMMPS box flip.
  double dt = 0.0;
  double rate = 0.0;
};

// Reads frames one at a time, so that long trajectories need not fit in memory. A malformed or
// truncated file throws InputError "file:line: reason".
class DumpReader {
 public:
  explicit DumpReader(const std::string& path, DumpReadOptions options = {});
  bool next(DumpFrame& frame);  // false at the end of the file
  const std::string& path() const { return in_.path(); }

 private:
  LineReader in_;
  DumpReadOptions opt_;
  std::string line_;
  std::vector<std::string_view> tok_;
  void read_box(DumpFrame& f, const std::string& header);
  void read_atoms(DumpFrame& f, std::int64_t natoms, std::size_t header_line);
};

std::vector<DumpFrame> read_dump(const std::string& path, DumpReadOptions options = {});

struct DumpWriteOptions {
  // Triclinic box even when the offset is 0, so that every frame of a trajectory has the same form.
  bool triclinic_always = true;
  // An `ITEM: TIME` line with the snapshot's time: OVITO reads it, LAMMPS 29 Sep 2021's read_dump
  // refuses it, hence off by default.
  bool time = false;
};

// A per-particle column after `id type x y z radius` (an OVITO property of that name).
struct DumpColumn {
  std::string name;
  const std::vector<double>* values;  // one per particle, in the snapshot's order
};

// Writes frames as `ITEM: ATOMS id type x y z radius [columns]`, with a triclinic box whose xz tilt
// is the Lees-Edwards offset mapped into [-Lx/2, Lx/2) (the range LAMMPS accepts).
class DumpWriter {
 public:
  explicit DumpWriter(const std::string& path, DumpWriteOptions options = {});
  // ids: one per particle (default 1..N); types: default all 1.
  void write(const analysis::Snapshot& s, std::int64_t timestep, const std::vector<std::int64_t>* ids = nullptr,
             const std::vector<int>* types = nullptr, const std::vector<DumpColumn>& columns = {});
  // A `dump local` frame (the contacts as bonds, for OVITO): `ITEM: NUMBER OF ENTRIES`, the same
  // box, `ITEM: ENTRIES index <names>` and one row per entry (rows.size() = entries x names.size()).
  void write_local(const analysis::Snapshot& box, std::int64_t timestep, const std::vector<std::string>& names,
                   const std::vector<double>& rows);
  void flush();

 private:
  std::string path_;
  std::ofstream out_;
  DumpWriteOptions opt_;
};

// Positions relative to the box corner, wrapped into [0, L) the Lees-Edwards way: each crossing of
// z shifts x by the offset. Exposed for tests and for the HDF5 trajectory reader.
void wrap_lees_edwards(const double L[3], double offset, double& x, double& y, double& z);

}  // namespace thicken::io
