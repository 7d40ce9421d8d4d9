#include "apps/sweep_merge.hpp"

#include <fmt/format.h>

#include <filesystem>
#include <fstream>

#include "apps/sweep_folder.hpp"
#include "engine/errors.hpp"
#include "io/h5.hpp"
#include "io/message_text.hpp"
#include "io/replace_file.hpp"
#include "io/resume.hpp"
#include "io/sweep_summary.hpp"

namespace thicken::app {

namespace fs = std::filesystem;

namespace {

// The other folder's output of a point is whole and of this point: the table can read its row,
// and its scene has the point's physics and the layout of its rows.
void check_finished_point(const io::SweepPoint& p, const PointFiles& src) {
  std::error_code ec;
  if (!fs::is_regular_file(src.h5, ec))
    throw InputError(fmt::format("{}: point {} is marked done there but has no output", src.h5, p.name));
  std::string saved;
  try {
    saved = io::h5::File::open(src.h5).open_group("parameters").attr_string("scene_toml");
  } catch (const InputError& e) {
    throw InputError(fmt::format("{}: point {} cannot be merged: {}", src.h5, p.name, io::short_message(e.what())));
  }
  const Scene its_run = io::load_saved_scene(src.h5, saved);
  io::check_same_physics(src.h5, its_run, p.scene);
  io::check_same_output_layout(src.h5, its_run, p.scene);
  io::check_same_results(src.h5, its_run, p.scene);  // its row is read from it: run.strain, ...
  try {
    io::read_point_row(p, src.h5, "ok");
  } catch (const InputError& e) {
    throw InputError(fmt::format("{}: point {} cannot be merged: {}", src.h5, p.name, io::short_message(e.what())));
  }
}

// Copied to a temporary beside the destination and moved over it whole (io/replace_file.hpp).
void copy_whole(const std::string& from, const std::string& to) {
  const std::string tmp = to + ".merging";
  std::error_code ec;
  fs::copy_file(from, tmp, fs::copy_options::overwrite_existing, ec);
  if (!ec) ec = io::replace_file(tmp, to);
  if (ec) {
    fs::remove(tmp, ec);
    throw IoError(fmt::format("{}: cannot copy {} here: {}", to, from, ec.message()));
  }
}

}  // namespace

MergeCount merge_points(const io::SweepSpec& spec, const std::vector<io::SweepPoint>& points, const std::string& from) {
  std::error_code ec;
  if (!fs::is_directory(from, ec)) throw InputError(fmt::format("--merge: {}: not a folder", from));
  if (fs::exists(spec.output, ec) && fs::equivalent(from, spec.output, ec))
    throw InputError(fmt::format("--merge: {} is this sweep's own folder", from));
  MergeCount n;
  std::vector<const io::SweepPoint*> todo;
  for (const io::SweepPoint& p : points) {
    const PointFiles src(from, p.name), here(spec.output, p.name);
    const State st = state_of(here);
    if (st == State::ok) {
      ++n.already;
      continue;
    }
    if (!fs::exists(src.done, ec)) {
      ++n.neither;
      continue;
    }
    if (st == State::running)
      throw InputError(fmt::format("{}: point {} is being run here by process {}: merge once it has stopped",
                                   spec.output, p.name, live_holder(here.running)));
    check_finished_point(p, src);
    todo.push_back(&p);
  }
  for (const io::SweepPoint* p : todo) {
    const PointFiles src(from, p->name), here(spec.output, p->name);
    copy_whole(src.h5, here.h5);  // the output before the marker: a crash between leaves it not done
    if (fs::is_regular_file(src.log, ec)) copy_whole(src.log, here.log);
    fs::remove(here.failed, ec);
    std::ofstream(here.done) << "ok\n";
    ++n.merged;
  }
  return n;
}

}  // namespace thicken::app
