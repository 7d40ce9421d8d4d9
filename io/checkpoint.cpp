#include "io/checkpoint.hpp"

#include <fmt/format.h>

#include <filesystem>
#include <span>

#include "engine/errors.hpp"
#include "io/h5.hpp"

namespace thicken::io {

namespace {

constexpr const char* kFormat = "thicken checkpoint 2";  // 2: Philox4x32-10 noise

template <class A>
void put(h5::Group& g, const std::string& name, const std::vector<double, A>& v) {
  g.create_dataset<double>(name).append(std::span<const double>(v));
}
template <class A>
void put(h5::Group& g, const std::string& name, const std::vector<std::int32_t, A>& v) {
  g.create_dataset<std::int64_t>(name).append(std::vector<std::int64_t>(v.begin(), v.end()));
}
template <class A>
void get(const h5::Group& g, const std::string& name, std::vector<double, A>& v) {
  const auto w = g.read<double>(name);
  v.assign(w.begin(), w.end());
}
template <class A>
void get(const h5::Group& g, const std::string& name, std::vector<std::int32_t, A>& v) {
  const auto w = g.read<std::int64_t>(name);
  v.assign(w.begin(), w.end());
}

// The arrays of a state, by name: one list for writing and reading.
template <class State, class F>
void each_array(State& st, F&& f) {
  auto& p = st.particles;
  const std::pair<const char*, decltype(&p.x)> reals[] = {
      {"x", &p.x},   {"y", &p.y},   {"z", &p.z},   {"vx", &p.vx}, {"vy", &p.vy}, {"vz", &p.vz},
      {"wx", &p.wx}, {"wy", &p.wy}, {"wz", &p.wz}, {"fx", &p.fx}, {"fy", &p.fy}, {"fz", &p.fz},
      {"tx", &p.tx}, {"ty", &p.ty}, {"tz", &p.tz}, {"dx", &p.dx}, {"dy", &p.dy}, {"dz", &p.dz}};
  for (const auto& [name, v] : reals) f(std::string("particles/") + name, *v);
  f(std::string("particles/tag"), p.tag);
  auto& l = st.pairs;
  const std::pair<const char*, decltype(&l.row)> ints[] = {
      {"row", &l.row}, {"col", &l.col}, {"trow", &l.trow}, {"tpair", &l.tpair}};
  for (const auto& [name, v] : ints) f(std::string("pairs/") + name, *v);
  f(std::string("pairs/hx"), l.hx);
  f(std::string("pairs/hy"), l.hy);
  f(std::string("pairs/hz"), l.hz);
}

}  // namespace

void write_checkpoint(const std::string& path, const SimulationState& st, const std::string& scene_toml) {
  const std::string tmp = path + ".tmp";
  {
    h5::File f = h5::File::create(tmp);
    auto root = f.group("checkpoint");
    root.set_attr("format", kFormat);
    root.set_attr("scene_toml", scene_toml);
    root.set_attr("step", static_cast<std::int64_t>(st.step));
    root.set_attr("step0", static_cast<std::int64_t>(st.step0));
    root.set_attr("time", st.time);
    root.set_attr("time0", st.time0);
    root.set_attr("strain0", st.strain0);
    root.set_attr("first", static_cast<std::int64_t>(st.first));
    root.set_attr("r_list", st.pairs.r_list);
    root.set_attr("built_strain", st.pairs.built_strain);
    root.set_attr("builds", st.pairs.builds);
    each_array(st, [&](const std::string& name, const auto& v) { put(root, name, v); });
    f.close();
  }
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  if (ec) throw InputError(fmt::format("{}: cannot write the checkpoint: {}", path, ec.message()));
}

SimulationState read_checkpoint(const std::string& path, std::string* scene_toml) {
  h5::File f = h5::File::open(path);
  if (!f.exists("checkpoint")) throw InputError(fmt::format("{}: /checkpoint: not a thicken checkpoint", path));
  const auto root = f.open_group("checkpoint");
  // Format 1 used the Philox4x64 noise: restarting it would not continue the same trajectory.
  if (!root.has_attr("format") || root.attr_string("format") != kFormat)
    throw InputError(fmt::format("{}: /checkpoint: format '{}' is not '{}' (written by another thicken version, "
                                 "whose noise differs); start again from the scene",
                                 path, root.has_attr("format") ? root.attr_string("format") : "none", kFormat));
  SimulationState st;
  if (scene_toml) *scene_toml = root.attr_string("scene_toml");
  st.step = static_cast<std::uint64_t>(root.attr_int64("step"));
  st.step0 = static_cast<std::uint64_t>(root.attr_int64("step0"));
  st.time = root.attr_double("time");
  st.time0 = root.attr_double("time0");
  st.strain0 = root.attr_double("strain0");
  st.first = root.attr_int64("first") != 0;
  st.pairs.r_list = root.attr_double("r_list");
  st.pairs.built_strain = root.attr_double("built_strain");
  st.pairs.builds = root.attr_int64("builds");
  each_array(st, [&](const std::string& name, auto& v) { get(root, name, v); });
  const std::size_t n = st.particles.tag.size();
  if (st.particles.x.size() != n || st.pairs.row.size() != n + 1 || st.pairs.hx.size() != st.pairs.col.size())
    throw InputError(fmt::format("{}: /checkpoint: arrays of inconsistent sizes", path));
  return st;
}

}  // namespace thicken::io
