#pragma once
// LAMMPS input scripts for a thicken scene (`thicken export lammps`, docs/export.md): model.md mapped
// onto the stock styles the peer uses (scenes/peer/in.peer: gran/hooke/history, lubricate,
// brownian, fix deform xz erate remap v, nve/sphere), with every remaining difference from
// thicken's model written into the script as a comment, next to the scene key that makes thicken
// do what LAMMPS does where there is one.
#include <cstdint>
#include <string>
#include <vector>

#include "engine/params.hpp"
#include "engine/physics.hpp"

namespace thicken::io {

// One way the LAMMPS run departs from thicken's run of the same scene.
struct LammpsDifference {
  std::string what;   // one sentence: what LAMMPS does, what thicken does
  std::string match;  // `table.key=value` that makes thicken do what LAMMPS does; empty if none
};

// The files the script reads and writes, relative to the folder LAMMPS runs in.
struct LammpsExportFiles {
  std::string data = "initial.data";
  std::string dump = "dump.lammpstrj";
  std::string stress = "stress.txt";
  std::string scene_label = "";  // where the scene came from, for the header comment
};

struct LammpsInput {
  std::string text;                           // the input script
  std::vector<LammpsDifference> differences;  // also in the text, as comments
  std::uint64_t steps = 0;                    // run.strain in steps of integrator.dt
  std::uint64_t sample_every = 0;             // steps per stress sample (output.sample_every)
  std::uint64_t dump_every = 0;               // steps per dump frame (analysis.sample_every)
  double dt = 0;
};

// The differences between LAMMPS' stock styles and thicken's model for this scene. Throws
// InputError naming the key for a scene those styles cannot express (integrator.type other than
// "verlet").
std::vector<LammpsDifference> lammps_differences(const Scene& scene, const Physics& ph);

// The input script for the scene (Physics = make_physics(scene)). Throws as lammps_differences.
LammpsInput make_lammps_input(const Scene& scene, const Physics& ph, const LammpsExportFiles& files = {});

// Writes text to path (a temporary name, then rename). InputError naming the file on failure.
void write_text_file(const std::string& path, const std::string& text);

}  // namespace thicken::io
