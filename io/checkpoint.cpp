#include "io/checkpoint.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <span>
#include <type_traits>
#include <utility>

#include "engine/errors.hpp"
#include "engine/overlap_limit.hpp"
#include "io/coincident.hpp"
#include "io/deepest_overlap.hpp"
#include "io/h5.hpp"
#include "io/replace_file.hpp"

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

// The restart indexes particles and pairs with these arrays: a corrupt checkpoint must stop here,
// not read out of bounds in the engine.
void check_state(const std::string& path, const SimulationState& st) {
  const auto& p = st.particles;
  const auto& l = st.pairs;
  const std::size_t n = p.tag.size(), pairs = l.col.size();
  auto bad = [&](const char* what) {
    throw InputError(fmt::format("{}: /checkpoint: {} ({} particles, {} pairs)", path, what, n, pairs));
  };
  bool sizes = true;
  each_array(st, [&](const std::string& name, const auto& v) {
    const bool per_pair = name.starts_with("pairs/h") || name == "pairs/col" || name == "pairs/tpair";
    const bool offsets = name == "pairs/row" || name == "pairs/trow";
    sizes = sizes && v.size() == (offsets ? n + 1 : per_pair ? pairs : n);
  });
  if (!sizes) bad("arrays of inconsistent sizes");
  for (const auto* row : {&l.row, &l.trow}) {
    if ((*row)[0] != 0 || static_cast<std::size_t>((*row)[n]) != pairs)
      bad("pair offsets do not run from 0 to the pair count");
    for (std::size_t i = 0; i < n; ++i)
      if ((*row)[i + 1] < (*row)[i]) bad("pair offsets decrease");
  }
  for (std::size_t k = 0; k < pairs; ++k)
    if (l.col[k] < 0 || static_cast<std::size_t>(l.col[k]) >= n || l.tpair[k] < 0 ||
        static_cast<std::size_t>(l.tpair[k]) >= pairs)
      bad("a pair index out of range");
  std::vector<bool> seen(n, false);
  for (const auto t : p.tag) {
    if (t < 0 || static_cast<std::size_t>(t) >= n || seen[t]) bad("the particle tags are not 0 to N-1, once each");
    seen[t] = true;
  }
}

[[noreturn]] void corrupt(const std::string& path, const std::string& where, const std::string& what) {
  throw InputError(fmt::format("{}: /checkpoint{}: {} (a corrupt checkpoint: restart from another one, or run again)",
                               path, where, what));
}

// Values no run writes: a step count below 0 (read back as 2^64 - 5 steps, the run "complete"), a
// clock or a position that is not a number.
void check_values(const std::string& path, const SimulationState& st, std::int64_t step, std::int64_t step0) {
  if (step < 0) corrupt(path, "", fmt::format("attribute step = {} is negative", step));
  if (step0 < 0 || step0 > step)
    corrupt(path, "", fmt::format("attribute step0 = {} is not in [0, step = {}]", step0, step));
  for (const auto& [name, v] :
       {std::pair{"time", st.time}, std::pair{"time0", st.time0}, std::pair{"strain0", st.strain0},
        std::pair{"r_list", st.pairs.r_list}, std::pair{"built_strain", st.pairs.built_strain}})
    if (!std::isfinite(v)) corrupt(path, "", fmt::format("attribute {} = {} is not a finite number", name, v));
  if (st.pairs.builds < 1 || st.pairs.builds > step + 1)
    corrupt(path, "",
            fmt::format("attribute builds = {} is not in [1, step + 1] (one build at the start, at most one a step)",
                        st.pairs.builds));
  each_array(st, [&](const std::string& name, const auto& v) {
    if constexpr (std::is_floating_point_v<std::decay_t<decltype(v[0])>>)
      for (std::size_t i = 0; i < v.size(); ++i)
        if (!std::isfinite(v[i]))
          corrupt(path, "/" + name, fmt::format("value {} is {}, not a finite number", i, v[i]));
  });
}

void check_progress(const std::string& path, const RunProgress& p, std::uint64_t step) {
  for (const auto& t : p.acc.term)
    for (const double v : t)
      if (!std::isfinite(v)) corrupt(path, "/run", fmt::format("attribute acc holds {}, not a finite number", v));
  const auto steps = static_cast<std::int64_t>(step);
  for (const auto& [name, v] :
       {std::pair{"acc_count", p.acc_count}, std::pair{"timeseries_rows", p.timeseries_rows},
        std::pair{"analysis_rows", p.analysis_rows}, std::pair{"trajectory_rows", p.trajectory_rows}})
    if (v < 0 || v > steps)
      corrupt(path, "/run", fmt::format("attribute {} = {} is not in [0, step = {}]", name, v, steps));
  for (const auto& [name, v] : {std::pair{"interval_overlap", p.interval_overlap}, std::pair{"wall_s", p.wall_s}})
    if (!(v >= 0 && std::isfinite(v)))
      corrupt(path, "/run", fmt::format("attribute {} = {} is not a finite number >= 0", name, v));
  if (!std::isfinite(p.last_strain))
    corrupt(path, "/run", fmt::format("attribute last_strain = {} is not a finite number", p.last_strain));
}

}  // namespace

void write_checkpoint(const std::string& path, const SimulationState& st, const std::string& scene_toml,
                      const RunProgress* progress) {
  const std::string tmp = path + ".tmp";
  try {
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
    if (progress) {
      auto g = root.group("run");
      // The terms before REPULSION in acc, as before it existed; the repulsion's part apart, only
      // when it holds anything (a run without it writes the same file as before).
      std::vector<double> acc;
      for (int t = 0; t < REPULSION; ++t)
        acc.insert(acc.end(), progress->acc.term[t].begin(), progress->acc.term[t].end());
      g.set_attr("acc", acc);
      const Stress& rep = progress->acc.term[REPULSION];
      if (std::any_of(rep.begin(), rep.end(), [](double v) { return v != 0.0; }))
        g.set_attr("acc_repulsion", std::vector<double>(rep.begin(), rep.end()));
      g.set_attr("acc_count", progress->acc_count);
      g.set_attr("interval_overlap", progress->interval_overlap);
      g.set_attr("timeseries_rows", progress->timeseries_rows);
      g.set_attr("analysis_rows", progress->analysis_rows);
      g.set_attr("trajectory_rows", progress->trajectory_rows);
      g.set_attr("last_strain", progress->last_strain);
      g.set_attr("wall_s", progress->wall_s);
      if (progress->dt_choice) write_dt_choice(root.group("dt_choice"), *progress->dt_choice);
    }
    f.close();
  } catch (const IoError&) {  // a full disk: the previous checkpoint stays, the torn temporary goes
    std::error_code ec;
    std::filesystem::remove(tmp, ec);
    throw;
  }
  if (const auto ec = replace_file(tmp, path))
    throw IoError(fmt::format("{}: cannot write the checkpoint: {}", path, ec.message()));
}

SimulationState read_checkpoint(const std::string& path, std::string* scene_toml, RunProgress* progress) {
  h5::File f = h5::File::open(path);
  if (!f.exists("checkpoint")) throw InputError(fmt::format("{}: /checkpoint: not a thicken checkpoint", path));
  const auto root = f.open_group("checkpoint");
  // Format 1 used the Philox4x64 noise: restarting it would not continue the same trajectory.
  if (!root.has_attr("format") || root.attr_string("format") != kFormat)
    throw InputError(
        fmt::format("{}: /checkpoint: format '{}' is not '{}' (written by another thicken version, "
                    "whose noise differs); start again from the scene",
                    path, root.has_attr("format") ? root.attr_string("format") : "none", kFormat));
  SimulationState st;
  if (scene_toml) *scene_toml = root.attr_string("scene_toml");
  const std::int64_t step = root.attr_int64("step"), step0 = root.attr_int64("step0");
  st.step = static_cast<std::uint64_t>(step);
  st.step0 = static_cast<std::uint64_t>(step0);
  st.time = root.attr_double("time");
  st.time0 = root.attr_double("time0");
  st.strain0 = root.attr_double("strain0");
  const std::int64_t first = root.attr_int64("first");
  if (first != 0 && first != 1) corrupt(path, "", fmt::format("attribute first = {} is not 0 or 1", first));
  st.first = first != 0;
  st.pairs.r_list = root.attr_double("r_list");
  st.pairs.built_strain = root.attr_double("built_strain");
  st.pairs.builds = root.attr_int64("builds");
  each_array(st, [&](const std::string& name, auto& v) { get(root, name, v); });
  check_state(path, st);
  check_values(path, st, step, step0);
  if (progress && root.exists("run")) {
    const auto g = root.open_group("run");
    const auto acc = g.attr_doubles("acc");
    if (acc.size() != std::size_t(6 * REPULSION))
      throw InputError(fmt::format("{}: /checkpoint/run: acc has {} values, not {}", path, acc.size(), 6 * REPULSION));
    for (int t = 0; t < REPULSION; ++t)
      for (int c = 0; c < 6; ++c) progress->acc.term[t][c] = acc[6 * t + c];
    progress->acc.term[REPULSION] = {};
    if (g.has_attr("acc_repulsion")) {
      const auto rep = g.attr_doubles("acc_repulsion");
      if (rep.size() != 6)
        throw InputError(fmt::format("{}: /checkpoint/run: acc_repulsion has {} values, not 6", path, rep.size()));
      for (int c = 0; c < 6; ++c) progress->acc.term[REPULSION][c] = rep[c];
    }
    progress->acc_count = g.attr_int64("acc_count");
    progress->interval_overlap = g.attr_double("interval_overlap");
    progress->timeseries_rows = g.attr_int64("timeseries_rows");
    progress->analysis_rows = g.attr_int64("analysis_rows");
    progress->trajectory_rows = g.attr_int64("trajectory_rows");
    progress->last_strain = g.attr_double("last_strain");
    progress->wall_s = g.attr_double("wall_s");
    progress->present = true;
    check_progress(path, *progress, st.step);
    if (root.exists("dt_choice")) progress->dt_choice = read_dt_choice(root.open_group("dt_choice"));
  }
  return st;
}

void check_checkpoint_run(const std::string& path, const SimulationState& st, const Scene& run) {
  const Physics ph = make_physics(run);
  const std::size_t n = st.particles.size();
  if (n != static_cast<std::size_t>(run.system.N))
    corrupt(path, "/particles", fmt::format("{} particles, but its run has system.N = {}", n, run.system.N));
  // The clock the engine keeps: time = time0 + (step - step0) dt, to the bit.
  const double time = st.time0 + static_cast<double>(st.step - st.step0) * ph.dt;
  if (st.time != time)
    corrupt(path, "",
            fmt::format("attributes step = {} and time = {} disagree: {} steps of dt {} are time {}", st.step, st.time,
                        st.step - st.step0, ph.dt, time));
  const std::uint64_t total = ph.steps_of(run.run.strain);
  if (st.step > total)
    corrupt(path, "",
            fmt::format("attribute step = {} is past the end of its run (run.strain = {} is {} steps)", st.step,
                        run.run.strain, total));
  if (st.strain0 != 0.0)
    corrupt(path, "", fmt::format("attribute strain0 = {}: every run starts at strain 0", st.strain0));
  if (st.first != (st.step == st.step0))
    corrupt(path, "",
            fmt::format("attribute first = {} at step {} (only a run that has not stepped yet is first)", int(st.first),
                        st.step));
  const double strain = st.strain0 + ph.rate * st.time;
  if (st.pairs.r_list != ph.cutoff + ph.skin)
    corrupt(
        path, "",
        fmt::format("attribute r_list = {} is not the run's cutoff + skin = {}", st.pairs.r_list, ph.cutoff + ph.skin));
  // The list is rebuilt before the strain since its build (times r_list) uses up the skin.
  const double since = strain - st.pairs.built_strain;
  if (!(since >= 0 && since * st.pairs.r_list <= 2 * ph.skin + 1e-12))
    corrupt(path, "",
            fmt::format("attribute built_strain = {} is not within the skin of the strain {}", st.pairs.built_strain,
                        strain));
  const auto& p = st.particles;
  const double L = run.system.L, slack = 1e-9 * L;
  for (std::size_t i = 0; i < n; ++i) {
    for (const auto& [name, v] : {std::pair{"x", p.x[i]}, std::pair{"y", p.y[i]}, std::pair{"z", p.z[i]}})
      if (!(v >= -slack && v < L + slack))
        corrupt(path, fmt::format("/particles/{}", name),
                fmt::format("particle {} (tag {}) at {} is outside the box [0, {})", i, p.tag[i], v, L));
    // No particle of a state a run reaches crosses the box in one step: not with its velocity
    // (apart from the flow's), its spin, nor what its force or torque adds in a step.
    const double dt = ph.dt, moves[] = {std::hypot(p.vx[i] - ph.rate * p.z[i], p.vy[i], p.vz[i]) * dt,
                                        std::hypot(p.wx[i], p.wy[i] - ph.omega_flow_y(), p.wz[i]) * ph.radius * dt,
                                        std::hypot(p.fx[i], p.fy[i], p.fz[i]) / ph.mass * dt * dt,
                                        std::hypot(p.tx[i], p.ty[i], p.tz[i]) / ph.inertia * ph.radius * dt * dt};
    const char* what[] = {"vx, vy, vz", "wx, wy, wz", "fx, fy, fz", "tx, ty, tz"};
    for (int m = 0; m < 4; ++m)
      if (!(moves[m] <= L))
        corrupt(path, fmt::format("/particles/{}", what[m]),
                fmt::format("particle {} would move {:.3g} in one step of dt {:.3g}, more than the box edge {:.4g}", i,
                            moves[m], dt, L));
    // The displacement since the last build stays within the skin (else the list is rebuilt).
    const double d = std::sqrt(p.dx[i] * p.dx[i] + p.dy[i] * p.dy[i] + p.dz[i] * p.dz[i]);
    if (!(d <= ph.skin + 1e-12))
      corrupt(path, "/particles/dx",
              fmt::format("particle {} moved {} since the list's build, more than the skin {}", i, d, ph.skin));
  }
  if (const auto same = coincident_particles(p.x, p.y, p.z))
    corrupt(path, "/particles",
            fmt::format("particles {} and {} are both at ({}, {}, {}): no run puts two centres together", same->first,
                        same->second, p.x[same->first], p.y[same->first], p.z[same->first]));
  // A run with contacts stops (numerical failure) before two spheres overlap beyond the limit, so it
  // never saves such a state (without contacts nothing keeps them apart, and nothing checks).
  if (const DeepestOverlap o = ph.contact ? deepest_overlap(p, L, strain, 2 * ph.radius) : DeepestOverlap{};
      o.depth > kOverlapLimit + 1e-9)
    corrupt(path, "/particles",
            fmt::format("particles of tags {} and {} overlap by {:.3g} d, beyond the {} d at which a run stops",
                        o.tag_i, o.tag_j, o.depth, kOverlapLimit));
  // A stored spring is capped by Coulomb's law at a fraction of a diameter: one longer than the box is none a run
  // keeps.
  const auto& l = st.pairs;
  for (std::size_t k = 0; k < l.pairs(); ++k)
    if (const double s = std::sqrt(l.hx[k] * l.hx[k] + l.hy[k] * l.hy[k] + l.hz[k] * l.hz[k]); !(s <= L))
      corrupt(path, "/pairs/hx, hy, hz",
              fmt::format("pair {} has a tangential spring stretched {:.3g}, more than the box edge {:.4g}", k, s, L));
}

void adopt_dt_choice(const std::string& path, const RunProgress& p, Scene& run) {
  if (!(run.integrator.dt_error > 0)) return;
  if (!p.dt_choice)
    throw InputError(
        fmt::format("{}: /checkpoint/dt_choice: missing, but the run has integrator.dt_error = {}: not "
                    "a checkpoint of this run",
                    path, run.integrator.dt_error));
  run.integrator.dt_chosen = p.dt_choice->dt;
}

}  // namespace thicken::io
