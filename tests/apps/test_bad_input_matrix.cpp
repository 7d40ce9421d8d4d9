// The bad-input matrix (issue 23): malformed inputs across every file thicken reads (scene, --set,
// LAMMPS data and dump files, checkpoints, HDF5 trajectories, sweep files, sweep summaries) and every
// command and option. Each case runs the built executable and expects exit 2, one message naming the
// file or option, the key and the reason (substrings), and its folder exactly as before: no output
// created, nothing overwritten. Every case is refused before a simulation starts, so each is quick.
#include <gtest/gtest.h>
#include <hdf5.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "io/h5.hpp"
#include "run_thicken.hpp"

namespace fs = std::filesystem;
using thicken::testing::sh;

namespace {

// Shared, valid inputs made once: a scene, a run output with a trajectory, its checkpoint.
const fs::path& shared() {
  // One per process: CTest runs the cases as separate processes, two at a time with -j2. Removed
  // when the process ends.
  struct Folder {
    fs::path dir = thicken::testing::scratch_path("thicken-test-bad-input", "shared-" + std::to_string(::getpid()));
    Folder() { fs::create_directories(dir); }
    ~Folder() {
      std::error_code ec;
      fs::remove_all(dir, ec);
    }
  };
  static const Folder folder;
  return folder.dir;
}

const std::vector<std::pair<std::string, std::string>>& base_keys() {
  static const std::vector<std::pair<std::string, std::string>> keys = {
      {"system.N", "400"},   {"system.phi", "0.5"},  {"system.seed", "3"},       {"flow.rate", "5.0"},
      {"contact.k0", "1e5"}, {"run.strain", "0.02"}, {"run.strain_min", "0.01"}, {"output.sample_every", "0.005"}};
  return keys;
}

// The base scene with some values replaced ("" removes a key) and raw TOML appended.
std::string scene_text(const std::map<std::string, std::string>& repl = {}, const std::string& extra = "") {
  std::string out, table;
  for (const auto& [key, value] : base_keys()) {
    const std::string t = key.substr(0, key.find('.')), k = key.substr(key.find('.') + 1);
    const auto it = repl.find(key);
    const std::string v = it == repl.end() ? value : it->second;
    if (t != table) out += "[" + t + "]\n", table = t;
    if (!v.empty()) out += k + " = " + v + "\n";
  }
  return out + extra;
}

std::string read_bytes(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

void write_bytes(const fs::path& p, const std::string& s) { std::ofstream(p, std::ios::binary) << s; }

// A valid run output with a trajectory (good.h5), its checkpoint and one without a trajectory.
void make_shared_runs() {
  static bool done = false;
  if (done) return;
  done = true;
  const fs::path d = shared();
  write_bytes(d / "scene.toml", scene_text());
  const auto r = sh("run " + (d / "scene.toml").string() +
                    " --set output.checkpoint_every=0.01 --set output.trajectory_every=0.01 --quiet -o " +
                    (d / "good.h5").string());
  ASSERT_EQ(r.code, 0) << r.out;
  const auto n =
      sh("run " + (d / "scene.toml").string() + " --set run.strain=0.005 --quiet -o " + (d / "notraj.h5").string());
  ASSERT_EQ(n.code, 0) << n.out;
}

fs::path good_h5() { return shared() / "good.h5"; }
fs::path good_ckpt() { return shared() / "good.h5.ckpt"; }

// A binary blob: the HDF5 signature optional, NULs and bytes that are not UTF-8.
std::string garbage(bool hdf5_signature) {
  std::string g = hdf5_signature ? std::string("\x89HDF\r\n\x1a\n", 8) : std::string();
  for (int i = 0; i < 4096; ++i) g.push_back(static_cast<char>((i * 7919 + 13) % 256));
  return g;
}

std::string dump_text(const std::string& box = "pp pp pp\n0 5\n0 5\n0 5", const std::string& cols = "id x y z",
                      const std::string& atoms = "1 0.5 0.5 0.5\n2 2 2 2", const std::string& count = "2") {
  return "ITEM: TIMESTEP\n0\nITEM: NUMBER OF ATOMS\n" + count + "\nITEM: BOX BOUNDS " + box + "\nITEM: ATOMS " + cols +
         "\n" + atoms + "\n";
}

std::string data_text(const std::string& atoms = "1 1 1 1.9 0.5 0.5 0.5\n2 1 1 1.9 2 2 2",
                      const std::string& count = "2", const std::string& box = "0 5 xlo xhi\n0 5 ylo yhi\n0 5 zlo zhi",
                      const std::string& style = "sphere") {
  return "title\n\n" + count + " atoms\n1 atom types\n\n" + box + "\n\nAtoms # " + style + "\n\n" + atoms + "\n";
}

// A scene that starts from data.data in its own folder (the box of 5 is large enough without lubrication reach).
std::string init_scene(const std::string& extra = "") {
  return "[system]\ninit = \"data.data\"\n[flow]\nrate = 5.0\n[lubrication]\nmax_gap = 0.1\n[integrator]\nskin = 0.1\n"
         "[run]\nstrain = 0.01\nstrain_min = 0.005\n" +
         extra;
}

// A sweep summary /points (thicken fss reads the rate from column flow.rate by default) with the given columns (one
// value per point) and statuses.
void write_summary(const fs::path& p, const std::map<std::string, std::vector<double>>& cols, int rows) {
  auto f = thicken::io::h5::File::create(p.string());
  auto g = f.group("points");
  std::string status;
  for (int i = 0; i < rows; ++i) status += i ? "\nok" : "ok";
  g.set_attr("status", status);
  for (const auto& [name, v] : cols) g.create_dataset<double>(name).append(v);
  f.close();
}

// rate and L of 2 sizes x 3 rates (or the first `rows`), R_4 with its error and independent snapshots,
// P_4, S_4 and S_max_4 with their errors.
std::map<std::string, std::vector<double>> fss_columns(std::size_t rows = 6) {
  std::map<std::string, std::vector<double>> c = {{"flow.rate", {1, 2, 3, 1, 2, 3}},
                                                  {"L", {8, 8, 8, 10, 10, 10}},
                                                  {"R_4", {0.1, 0.5, 0.9, 0.05, 0.5, 0.95}},
                                                  {"R_4_error", std::vector<double>(6, 0.05)},
                                                  {"R_4_n_eff", std::vector<double>(6, 100)}};
  for (const char* q : {"P_4", "S_4", "S_max_4"})
    c[q] = {0.01, 0.1, 0.3, 0.01, 0.1, 0.3}, c[std::string(q) + "_error"] = std::vector<double>(6, 0.01);
  for (auto& [_, v] : c) v.resize(rows);
  return c;
}

// Raw HDF5 edits the h5 layer does not offer (on purpose): deleting links, attributes.
void h5_unlink(const fs::path& p, const char* link) {
  const hid_t f = H5Fopen(p.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
  ASSERT_GE(f, 0);
  ASSERT_GE(H5Ldelete(f, link, H5P_DEFAULT), 0);
  H5Fclose(f);
}
void h5_delete_attr(const fs::path& p, const char* group, const char* attr) {
  const hid_t f = H5Fopen(p.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
  ASSERT_GE(f, 0);
  const hid_t g = H5Gopen2(f, group, H5P_DEFAULT);
  ASSERT_GE(H5Adelete(g, attr), 0);
  H5Gclose(g), H5Fclose(f);
}
// Overwrites an existing numeric attribute (read back as the type it has on disk).
void h5_set_attr(const fs::path& p, const char* group, const char* attr, double value) {
  const hid_t f = H5Fopen(p.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
  ASSERT_GE(f, 0);
  const hid_t g = H5Gopen2(f, group, H5P_DEFAULT);
  const hid_t a = H5Aopen(g, attr, H5P_DEFAULT);
  ASSERT_GE(a, 0);
  const hid_t t = H5Aget_type(a);
  const bool integer = H5Tget_class(t) == H5T_INTEGER;
  const std::int64_t i = static_cast<std::int64_t>(value);
  ASSERT_GE(integer ? H5Awrite(a, H5T_NATIVE_INT64, &i) : H5Awrite(a, H5T_NATIVE_DOUBLE, &value), 0);
  H5Tclose(t), H5Aclose(a), H5Gclose(g), H5Fclose(f);
}
void h5_set_string_attr(const fs::path& p, const char* group, const char* attr, const std::string& value) {
  auto f = thicken::io::h5::File::open_rw(p.string());
  f.open_group(group).set_attr(attr, value);
  f.close();
}
// The element at `at` (one coordinate per dimension) of a dataset set to `value` (converted to its type).
void h5_poke(const fs::path& p, const char* dataset, std::vector<hsize_t> at, double value) {
  const hid_t f = H5Fopen(p.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
  ASSERT_GE(f, 0);
  const hid_t d = H5Dopen2(f, dataset, H5P_DEFAULT);
  ASSERT_GE(d, 0);
  const hid_t space = H5Dget_space(d);
  const hsize_t one = 1;
  ASSERT_EQ(H5Sget_simple_extent_ndims(space), static_cast<int>(at.size()));
  H5Sselect_elements(space, H5S_SELECT_SET, 1, at.data());
  const hid_t mem = H5Screate_simple(1, &one, nullptr);
  ASSERT_GE(H5Dwrite(d, H5T_NATIVE_DOUBLE, mem, space, H5P_DEFAULT, &value), 0);
  H5Sclose(mem), H5Sclose(space), H5Dclose(d), H5Fclose(f);
}
// The second half of a file overwritten with zeros (a disk that lost it), the size unchanged.
void zero_second_half(const fs::path& p) {
  const auto size = fs::file_size(p);
  std::fstream f(p, std::ios::in | std::ios::out | std::ios::binary);
  f.seekp(static_cast<std::streamoff>(size / 2));
  f << std::string(size - size / 2, '\0');
}

// A trajectory whose position dataset claims 1 frame of 1e11 x 3 values (2.4 TB) but holds no data: its
// chunks are never written, so the file is tiny. A reader must not allocate it.
void write_huge_shape(const fs::path& p) {
  const hid_t f = H5Fcreate(p.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
  const hid_t g = H5Gcreate2(
      f, "particles/all/position",
      [] {
        const hid_t l = H5Pcreate(H5P_LINK_CREATE);
        H5Pset_create_intermediate_group(l, 1);
        return l;
      }(),
      H5P_DEFAULT, H5P_DEFAULT);
  const hsize_t dims[3] = {1, 100000000000ull, 3}, maxd[3] = {H5S_UNLIMITED, 100000000000ull, 3},
                chunk[3] = {1, 1 << 16, 3};
  const hid_t sp = H5Screate_simple(3, dims, maxd);
  const hid_t pl = H5Pcreate(H5P_DATASET_CREATE);
  H5Pset_chunk(pl, 3, chunk);
  const hid_t ds = H5Dcreate2(g, "value", H5T_NATIVE_DOUBLE, sp, H5P_DEFAULT, pl, H5P_DEFAULT);
  H5Dclose(ds), H5Pclose(pl), H5Sclose(sp), H5Gclose(g), H5Fclose(f);
}

std::string repeat(const std::string& s, int times) {
  std::string out;
  for (int i = 0; i < times; ++i) out += s;
  return out;
}

// "a.a.a...": a key path of `levels` components.
std::string dotted(int levels) {
  std::string s = "a";
  for (int i = 1; i < levels; ++i) s += ".a";
  return s;
}

struct Case {
  std::string name;
  std::function<void(const fs::path&)> make;  // writes the case's inputs into its folder
  std::string args;                           // "{d}": the case's folder, "{s}": the shared one
  std::vector<std::string> expect;            // substrings of the output
};

void PrintTo(const Case& c, std::ostream* os) { *os << c.name; }

std::string expand(std::string s, const fs::path& d) {
  if (s.find("{s}") != std::string::npos) make_shared_runs();
  for (const auto& [from, to] :
       {std::pair{std::string("{d}"), d.string()}, std::pair{std::string("{s}"), shared().string()}})
    for (std::size_t at; (at = s.find(from)) != std::string::npos;) s.replace(at, from.size(), to);
  return s;
}

auto file(const std::string& name, const std::string& content) {
  return [=](const fs::path& d) { write_bytes(d / name, content); };
}
auto files(std::vector<std::pair<std::string, std::string>> list) {
  return [=](const fs::path& d) {
    for (const auto& [n, c] : list) write_bytes(d / n, c);
  };
}
auto scene(const std::map<std::string, std::string>& repl, const std::string& extra = "") {
  return file("scene.toml", scene_text(repl, extra));
}
auto with_data(const std::string& data, const std::string& extra = "") {
  return files({{"scene.toml", init_scene(extra)}, {"data.data", data}});
}
auto nothing() {
  return [](const fs::path&) {};
}
auto shared_runs() {
  return [](const fs::path&) { make_shared_runs(); };
}
// A copy of a shared file, then an edit of it.
auto copy_of(const fs::path& from, const std::string& name, std::function<void(const fs::path&)> edit = {}) {
  return [=](const fs::path& d) {
    make_shared_runs();
    fs::copy_file(from, d / name, fs::copy_options::overwrite_existing);
    if (edit) edit(d / name);
  };
}
auto truncated(std::size_t keep) {
  return [=](const fs::path& p) { fs::resize_file(p, keep); };
}

const std::string RUN = "run {d}/scene.toml -o {d}/out.h5 ";
const std::string RESTART = "run {s}/scene.toml -o {d}/out.h5 --restart ";
const std::string ANALYZE_TO = " -o {d}/out.h5";
const std::string STRESS_LOG = "analyze {d}/in.dump --dt 0.01 --rate 2 --stress-log {d}/log.lammps -o {d}/out.h5";

// A LAMMPS log with a thermo block of `header` (rows every 10 steps at dt 0.01, strain to 0.4 at
// rate 2) ended by `end`; `third` is the second row's sxz.
std::string log_text(const std::string& header = "Step Time v_sxz", const std::string& end = "Loop time",
                     const std::string& third = "7.5") {
  return "LAMMPS (29 Sep 2021 - Update 2)\n" + header +
         " \n       0            0    401.02 \n      10          0.1    " + third +
         "\n      20          0.2    9.25\n" + (end.empty() ? "" : end + " of 1.5 on 1 procs for 20 steps\n");
}

std::vector<Case> cases() {
  const std::string sweep_head = "scene = \"scene.toml\"\n";
  auto sweep = [&](const std::string& text) { return files({{"scene.toml", scene_text()}, {"sweep.toml", text}}); };
  const std::string SWEEP = "sweep {d}/sweep.toml --dry-run";
  return {
      // ---- scene file
      {"SceneMissing", nothing(), RUN, {"scene.toml", "scene file not found"}},
      {"SceneIsADevice",
       nothing(),
       "run /dev/zero -o {d}/out.h5",
       {"/dev/zero", "the scene file is not a regular file"}},
      {"SceneIsAFolder", nothing(), "run {d} -o {d}/out.h5", {"is a directory, not a scene file"}},
      {"SceneBinary", file("scene.toml", garbage(false)), RUN, {"scene.toml:", "TOML syntax error"}},
      {"SceneTruncated",
       file("scene.toml", "[system]\nN = 400\nphi = 0.5\n[flo"),
       RUN,
       {"scene.toml:4:", "TOML syntax error"}},
      {"SceneDuplicateKey",
       file("scene.toml", scene_text({}, "[drag]\neta0 = 1\neta0 = 2\n")),
       RUN,
       {"scene.toml:", "cannot redefine", "eta0"}},
      {"SceneDuplicateTable",
       file("scene.toml", scene_text({}, "[run]\nstrain = 1\n")),
       RUN,
       {"scene.toml:", "cannot redefine existing table 'run'"}},
      {"SceneUnknownKey",
       scene({}, "[drag]\neta = 1\n"),
       RUN,
       {"scene.toml:", "drag.eta", "unknown key", "did you mean"}},
      {"SceneUnknownTable",
       scene({}, "[contcat]\nmu = 1\n"),
       RUN,
       {"scene.toml:", "contcat", "did you mean 'contact'"}},
      {"SceneTableIsAValue",
       file("scene.toml", "drag = 5\n" + scene_text()),
       RUN,
       {"scene.toml:", "drag", "expected a table [drag]"}},
      {"ScenePhiIsAString",
       scene({{"system.phi", "\"0.5\""}}),
       RUN,
       {"scene.toml:", "system.phi", "expected a number, got the string \"0.5\""}},
      {"SceneNIsFractional", scene({{"system.N", "400.5"}}), RUN, {"scene.toml:", "system.N", "expected an integer"}},
      {"SceneBoolIsAnInteger",
       scene({}, "[lubrication]\nenabled = 1\n"),
       RUN,
       {"lubrication.enabled", "expected true or false, got an integer"}},
      {"SceneRateIsNan", scene({{"flow.rate", "nan"}}), RUN, {"scene.toml:", "flow.rate", "must be a finite number"}},
      {"SceneK0IsInf", scene({{"contact.k0", "inf"}}), RUN, {"scene.toml:", "contact.k0", "must be a finite number"}},
      {"SceneRateNegative", scene({{"flow.rate", "-1.0"}}), RUN, {"scene.toml:", "flow.rate", "must be >= 0, got -1"}},
      // issue 36: the repulsion's keys and stress control's
      {"SceneRepulsionForceNegative",
       scene({}, "[repulsion]\nforce = -1.0\n"),
       RUN,
       {"scene.toml:", "repulsion.force", "must be >= 0"}},
      {"SceneRepulsionForceNan",
       scene({}, "[repulsion]\nforce = nan\n"),
       RUN,
       {"scene.toml:", "repulsion.force", "must be a finite number"}},
      {"SceneRepulsionForceIsAString",
       scene({}, "[repulsion]\nforce = \"10\"\n"),
       RUN,
       {"scene.toml:", "repulsion.force", "expected a number"}},
      {"SceneRepulsionLengthNegative",
       scene({}, "[repulsion]\nforce = 10.0\nlength = -0.01\n"),
       RUN,
       {"scene.toml:", "repulsion.length", "must be > 0"}},
      {"SceneRepulsionLengthNan",
       scene({}, "[repulsion]\nlength = nan\n"),
       RUN,
       {"scene.toml:", "repulsion.length", "must be a finite number"}},
      {"SceneRepulsionLengthIsABool",
       scene({}, "[repulsion]\nlength = true\n"),
       RUN,
       {"scene.toml:", "repulsion.length", "expected a number"}},
      {"SceneRepulsionLongerThanTheLubrication",
       scene({}, "[repulsion]\nforce = 10.0\nlength = 0.05\n"),
       RUN,
       {"scene.toml:", "repulsion.length", "exceeds the lubrication range"}},
      {"SceneStressNegative",
       scene({{"flow.rate", "0.0\nstress = -3.0"}}),
       RUN,
       {"scene.toml:", "flow.stress", "must be >= 0"}},
      {"SceneStressNan",
       scene({{"flow.rate", "0.0\nstress = nan"}}),
       RUN,
       {"scene.toml:", "flow.stress", "must be a finite number"}},
      {"SceneStressIsAString",
       scene({{"flow.rate", "0.0\nstress = \"high\""}}),
       RUN,
       {"scene.toml:", "flow.stress", "expected a number"}},
      {"SceneStressWithRate",
       scene({{"flow.rate", "5.0\nstress = 10.0"}}),
       RUN,
       {"scene.toml:", "flow.stress", "give flow.rate or flow.stress, not both"}},
      {"SceneStressTauZero",
       scene({{"flow.rate", "5.0\nstress_tau = 0.0"}}),
       RUN,
       {"scene.toml:", "flow.stress_tau", "must be > 0"}},
      {"SceneStressTauNan",
       scene({{"flow.rate", "5.0\nstress_tau = nan"}}),
       RUN,
       {"scene.toml:", "flow.stress_tau", "must be a finite number"}},
      {"SceneStressTauIsAString",
       scene({{"flow.rate", "5.0\nstress_tau = \"1\""}}),
       RUN,
       {"scene.toml:", "flow.stress_tau", "expected a number"}},
      {"SceneStressWithK0",
       scene({{"flow.rate", "0.0\nstress = 10.0"}}),
       RUN,
       {"scene.toml:", "contact.k", "must be > 0 under stress control"}},
      {"ScenePhiAboveRandomClosePacking",
       scene({{"system.phi", "0.7"}}),
       RUN,
       {"scene.toml:", "system.phi", "random close packing"}},
      {"SceneHugeN", scene({{"system.N", "1e15"}}), RUN, {"scene.toml:", "system.N", "needs about", "is available"}},
      {"SceneNBeyond64Bits", scene({{"system.N", "1e30"}}), RUN, {"scene.toml:", "system.N", "expected an integer"}},
      {"SceneSeedTooLarge", scene({{"system.seed", "5000000000"}}), RUN, {"system.seed", "must be < 2^32"}},
      {"SceneIntegratorUnknown",
       scene({}, "[integrator]\ntype = \"rk4\"\n"),
       RUN,
       {"integrator.type", "\"rk4\" is not one of"}},
      {"SceneDtIsAWord",
       scene({}, "[integrator]\ndt = \"fast\"\n"),
       RUN,
       {"integrator.dt", "expected a number or \"auto\", got \"fast\""}},
      {"SceneDtErrorAboveOne",
       scene({}, "[integrator]\ndt_error = 1.5\n"),
       RUN,
       {"scene.toml:", "integrator.dt_error", "must be in [0, 1]", "got 1.5"}},
      {"SceneDtErrorWithAFixedDt",
       scene({}, "[integrator]\ndt = 1e-5\ndt_error = 0.25\n"),
       RUN,
       {"integrator.dt_error", "needs integrator.dt = \"auto\"", "got dt = 1e-05"}},
      {"SceneDtErrorImplicit",
       scene({}, "[integrator]\ntype = \"implicit\"\ndt_error = 0.25\n"),
       RUN,
       {"integrator.dt_error", "integrator.type = \"verlet\" only", "got \"implicit\""}},
      {"SceneDtErrorWithoutShear",
       scene({{"flow.rate", "0.0"}, {"contact.k0", "1e5\nk = 1e5"}}, "[integrator]\ndt_error = 0.25\n"),
       RUN,
       {"integrator.dt_error", "needs flow.rate > 0"}},
      {"SceneDtWindowZero",
       scene({}, "[integrator]\ndt_error = 0.25\ndt_window = 0\n"),
       RUN,
       {"scene.toml:", "integrator.dt_window", "must be > 0, got 0"}},
      {"SceneDtSettleNegative",
       scene({}, "[integrator]\ndt_settle = -1\n"),
       RUN,
       {"scene.toml:", "integrator.dt_settle", "must be >= 0, got -1"}},
      {"SceneAnalysisKOutOfRange",
       scene({}, "[analysis]\nk = [4, 13]\n"),
       RUN,
       {"analysis.k", "contact counts from 1 to 12, got 13"}},
      {"SceneAnalysisKStrings",
       scene({}, "[analysis]\nk = [\"four\"]\n"),
       RUN,
       {"analysis.k", "expected an array of integers"}},
      {"SceneOutputFileEmpty", scene({}, "file = \"\"\n"), "run {d}/scene.toml", {"output.file", "must not be empty"}},
      {"SceneStrainIsADate",
       scene({{"run.strain", "1979-05-27"}}),
       RUN,
       {"run.strain", "expected a number, got a date"}},
      {"SceneSampleEveryZero", scene({{"output.sample_every", "0"}}), RUN, {"output.sample_every", "must be > 0"}},
      {"SceneBoxTooSmall", scene({{"system.N", "10"}}), RUN, {"system.N", "smaller than twice the interaction range"}},
      {"ScenePhiDisagreesWithNAndL",
       scene({}),
       RUN + "--set system.L=10",
       {"scene.toml:", "system.phi", "disagrees with N = 400 and L = 10"}},
      {"SceneStrainOverflowsTheStepCount",
       scene({{"run.strain", "1e20"}}),
       RUN,
       {"scene.toml:", "run.strain", "1e+20 is", "steps of dt", "more than 2^53"}},
      {"SetSampleEveryOverflowsTheStepCount",
       scene({}),
       RUN + "--set output.sample_every=1e300",
       {"--set output.sample_every=1e300", "output.sample_every", "more than 2^53"}},
      // ---- hostile text: nesting toml++ would recurse into, huge keys and values, NUL bytes
      {"SceneTableHeaderTooDeep",
       file("scene.toml", scene_text() + "[" + dotted(70000) + "]\nx = 1\n"),
       RUN,
       {"scene.toml:14:", "nesting", "more than 64 levels"}},
      {"SceneDottedKeyTooDeep",
       file("scene.toml", scene_text() + "[drag]\n" + dotted(70000) + " = 1\n"),
       RUN,
       {"scene.toml:", "nesting", "more than 64 levels"}},
      {"SceneInlineTablesTooDeep",
       file("scene.toml", scene_text() + "[drag]\nx = " + repeat("{a = ", 300) + "1" + std::string(300, '}') + "\n"),
       RUN,
       {"scene.toml:15:", "nesting", "more than 64 levels"}},
      {"SceneArraysTooDeep",
       file("scene.toml", scene_text() + "[drag]\nx = " + std::string(300, '[') + std::string(300, ']') + "\n"),
       RUN,
       {"scene.toml:15:", "nesting", "more than 64 levels"}},
      {"SetTableHeaderTooDeep",
       scene({}),
       RUN + "--set 'run.strain=1\n[" + dotted(30000) + "]'",
       {"--set run.strain=1\\x0a[a.a.a", "...", "nesting", "more than 64 levels"}},
      {"SceneHugeKey",
       file("scene.toml", scene_text() + "[drag]\n" + std::string(1 << 20, 'x') + " = 1\n"),
       RUN,
       {"scene.toml:", "drag.xxxxxxxxxx", "...: unknown key", "[drag] has eta0"}},
      {"SceneHugeValue",
       scene({}, "[integrator]\ntype = \"" + std::string(1 << 20, 'x') + "\"\n"),
       RUN,
       {"scene.toml:", "integrator.type", "xxx...\" is not one of"}},
      {"SetHugeValue",
       scene({}),
       RUN + "--set integrator.type=" + std::string(100000, 'x'),
       {"--set integrator.type=xxx", "...: integrator.type", "is not one of"}},
      {"SceneOutputFileWithNul",
       scene({{"output.sample_every", "0.005\nfile = \"out.h5\\u0000x\""}}),
       "run {d}/scene.toml",
       {"scene.toml:", "output.file", "control character \\x00"}},
      {"SetInitWithNul",
       scene({}),
       RUN + "--set 'system.init=\"data.data\\u0000x\"'",
       {"--set system.init=", "system.init", "control character \\x00"}},
      {"RunOutputIsADevice", scene({}), "run {d}/scene.toml -o /dev/null", {"-o /dev/null", "is not a regular file"}},
      // ---- --set
      {"SetWithoutEquals", scene({}), RUN + "--set flow.rate", {"--set flow.rate", "expected --set table.key=value"}},
      {"SetTypoSuggestsTheKey", scene({}), RUN + "--set anaylsis.k=4", {"anaylsis.k", "did you mean 'analysis.k'"}},
      {"SetNan",
       scene({}),
       RUN + "--set flow.rate=nan",
       {"--set flow.rate=nan", "flow.rate", "must be a finite number"}},
      {"SetMinusInf", scene({}), RUN + "--set contact.k0=-inf", {"--set contact.k0=-inf", "must be a finite number"}},
      {"SetWordForInteger", scene({}), RUN + "--set system.N=many", {"system.N", "expected an integer", "many"}},
      {"SetWordForBoolean",
       scene({}),
       RUN + "--set lubrication.enabled=yes",
       {"lubrication.enabled", "expected true or false"}},
      {"SetEmptyValue", scene({}), RUN + "--set flow.rate=", {"--set flow.rate=", "expected a number"}},
      {"SetHugeN", scene({}), RUN + "--set system.N=1e13", {"--set system.N=1e13", "needs about"}},
      {"SetPhiZero", scene({}), RUN + "--set system.phi=0", {"--set system.phi=0", "system.phi"}},
      {"SetUnknownTable", scene({}), RUN + "--set foo.bar=1", {"--set foo.bar=1", "unknown key 'foo.bar'"}},
      {"SetTargetErrorAboveOne",
       scene({}),
       RUN + "--set run.target_error=1.5",
       {"run.target_error", "must be in [0, 1)"}},
      {"SetTargetRErrorNaN", scene({}), RUN + "--set run.target_R_error=nan", {"run.target_R_error", "finite"}},
      {"SetTargetSErrorNegative", scene({}), RUN + "--set run.target_S_error=-0.1", {"run.target_S_error", "[0, 1)"}},
      {"SetTargetKNotAnalysed",
       scene({}),
       RUN + "--set run.target_P_error=0.05 --set run.target_k=9",
       {"run.target_k", "analysis.k"}},
      // ---- LAMMPS data file (system.init)
      {"DataMissing", file("scene.toml", init_scene()), RUN, {"system.init", "data.data", "not found"}},
      {"DataIsADevice",
       scene({}),
       RUN + "--set system.init=/dev/zero",
       {"system.init", "'/dev/zero' is not a regular file"}},
      {"DataEmpty", with_data(""), RUN, {"system.init", "data.data", "empty file"}},
      {"DataBinary", with_data(garbage(false)), RUN, {"system.init", "data.data", "the header has no 'N atoms' line"}},
      {"DataTruncatedAtoms",
       with_data(data_text("1 1 1 1.9 0.5 0.5 0.5", "3")),
       RUN,
       {"data.data:", "the Atoms section has 1 lines but the header says 3 atoms"}},
      {"DataNanPosition",
       with_data(data_text("1 1 1 1.9 nan 0.5 0.5\n2 1 1 1.9 2 2 2")),
       RUN,
       {"data.data:", "'nan' is not a finite number (x)"}},
      {"DataInfDiameter",
       with_data(data_text("1 1 inf 1.9 0.5 0.5 0.5\n2 1 1 1.9 2 2 2")),
       RUN,
       {"data.data:", "'inf' is not a finite number (diameter)"}},
      {"DataAtomFarOutsideTheBox",
       with_data(data_text("1 1 1 1.9 1e300 0.5 0.5\n2 1 1 1.9 2 2 2")),
       RUN,
       {"data.data:", "atom id 1", "outside the box"}},
      {"DataHugeAtomCount",
       with_data(data_text("", "1000000000000000")),
       RUN,
       {"system.init", "data.data", "needs about", "is available"}},
      {"DataBoxNotCubic",
       with_data(data_text("1 1 1 1.9 0.5 0.5 0.5\n2 1 1 1.9 2 2 2", "2", "0 5 xlo xhi\n0 6 ylo yhi\n0 5 zlo zhi")),
       RUN,
       {"system.init", "needs a cubic box"}},
      {"DataBoxTilted",
       with_data(data_text("1 1 1 1.9 0.5 0.5 0.5\n2 1 1 1.9 2 2 2", "2",
                           "0 5 xlo xhi\n0 5 ylo yhi\n0 5 zlo zhi\n1 0 0 xy xz yz")),
       RUN,
       {"system.init", "tilted box"}},
      {"DataBoxInverted",
       with_data(data_text("", "2", "5 0 xlo xhi\n0 5 ylo yhi\n0 5 zlo zhi")),
       RUN,
       {"data.data:", "xhi must be larger than xlo"}},
      {"DataWrongColumns",
       with_data(data_text("1 1 0.5 0.5 0.5\n2 1 2 2 2")),
       RUN,
       {"data.data:", "expected 7 or 10 columns", "got 5"}},
      {"DataDuplicateId",
       with_data(data_text("1 1 1 1.9 0.5 0.5 0.5\n1 1 1 1.9 2 2 2")),
       RUN,
       {"data.data:", "atom id 1 appears twice"}},
      {"DataBadNumber",
       with_data(data_text("1 1 1 1.9 1.2.3 0.5 0.5\n2 1 1 1.9 2 2 2")),
       RUN,
       {"data.data:", "cannot read '1.2.3' as a number (x)"}},
      {"DataAtomStyleAtomic",
       with_data(data_text("1 1 0.5 0.5 0.5\n2 1 2 2 2", "2", "0 5 xlo xhi\n0 5 ylo yhi\n0 5 zlo zhi", "atomic")),
       RUN,
       {"data.data:", "atom_style 'atomic'"}},
      {"DataNDisagreesWithScene",
       with_data(data_text(), "[output]\nsample_every = 0.005\n"),
       RUN + "--set system.N=400",
       {"system.N", "has 2 atoms"}},
      // ---- LAMMPS dump (thicken analyze)
      {"DumpTruncated",
       file("in.dump", dump_text().substr(0, 70)),
       "analyze {d}/in.dump" + ANALYZE_TO,
       {"in.dump:", "unexpected end of file"}},
      {"DumpBinary",
       file("in.dump", garbage(false)),
       "analyze {d}/in.dump" + ANALYZE_TO,
       {"in.dump:1:", "expected 'ITEM: TIMESTEP'"}},
      {"DumpEmpty", file("in.dump", ""), "analyze {d}/in.dump" + ANALYZE_TO, {"in.dump", "no frames in this file"}},
      {"DumpNanPosition",
       file("in.dump", dump_text("pp pp pp\n0 5\n0 5\n0 5", "id x y z", "1 nan 0.5 0.5\n2 2 2 2")),
       "analyze {d}/in.dump" + ANALYZE_TO,
       {"in.dump:", "'nan' is not a finite number (x)"}},
      {"DumpInfBox",
       file("in.dump", dump_text("pp pp pp\n0 inf\n0 5\n0 5")),
       "analyze {d}/in.dump" + ANALYZE_TO,
       {"in.dump:", "'inf' is not a finite number (xhi)"}},
      {"DumpHugeAtomCount",
       file("in.dump", dump_text("pp pp pp\n0 5\n0 5\n0 5", "id x y z", "1 0.5 0.5 0.5", "1000000000000000")),
       "analyze {d}/in.dump" + ANALYZE_TO,
       {"in.dump:", "truncated frame", "promises 1000000000000000 atom lines"}},
      {"DumpNoIdColumn",
       file("in.dump", dump_text("pp pp pp\n0 5\n0 5\n0 5", "x y z", "0.5 0.5 0.5\n2 2 2")),
       "analyze {d}/in.dump" + ANALYZE_TO,
       {"in.dump:", "no 'id'"}},
      {"DumpNotPeriodic",
       file("in.dump", dump_text("ff pp pp\n0 5\n0 5\n0 5")),
       "analyze {d}/in.dump" + ANALYZE_TO,
       {"in.dump:", "boundary 'ff'", "periodic"}},
      {"DumpBadNumber",
       file("in.dump", dump_text("pp pp pp\n0 5\n0 5\n0 5", "id x y z", "1 x1 0.5 0.5\n2 2 2 2")),
       "analyze {d}/in.dump" + ANALYZE_TO,
       {"in.dump:", "cannot read 'x1' as a number (x)"}},
      {"DumpDuplicateId",
       file("in.dump", dump_text("pp pp pp\n0 5\n0 5\n0 5", "id x y z", "1 0.5 0.5 0.5\n1 2 2 2")),
       "analyze {d}/in.dump" + ANALYZE_TO,
       {"in.dump:", "atom id 1 appears twice"}},
      {"DumpColumnCount",
       file("in.dump", dump_text("pp pp pp\n0 5\n0 5\n0 5", "id x y z", "1 0.5 0.5\n2 2 2 2")),
       "analyze {d}/in.dump" + ANALYZE_TO,
       {"in.dump:", "expected 4 columns (id x y z), got 3"}},
      {"DumpZeroBox",
       file("in.dump", dump_text("pp pp pp\n0 0\n0 5\n0 5")),
       "analyze {d}/in.dump" + ANALYZE_TO,
       {"in.dump:", "no extent along x"}},
      {"DumpXyTilt",
       file("in.dump", dump_text("xy xz yz pp pp pp\n0 6 1\n0 5 0\n0 5 0")),
       "analyze {d}/in.dump" + ANALYZE_TO,
       {"in.dump:", "only an xz tilt"}},
      // ---- thicken analyze: options
      {"AnalyzeMissingInput", nothing(), "analyze {d}/none.dump" + ANALYZE_TO, {"none.dump", "file not found"}},
      {"AnalyzeInputIsADevice", nothing(), "analyze /dev/zero" + ANALYZE_TO, {"/dev/zero", "is not a regular file"}},
      {"AnalyzeStrainMinKeepsNoFrame",
       file("in.dump", dump_text()),
       "analyze {d}/in.dump --strain-min 100" + ANALYZE_TO,
       {"--strain-min 100 keeps no frame", "--rate and --dt"}},
      {"AnalyzeStrainMinNan",
       file("in.dump", dump_text()),
       "analyze {d}/in.dump --strain-min nan" + ANALYZE_TO,
       {"--strain-min", "must be a finite number"}},
      {"AnalyzeOutputIsTheInput",
       copy_of(good_h5(), "run.h5"),
       "analyze {d}/run.h5 -o {d}/run.h5",
       {"-o", "run.h5", "is also an input"}},
      {"AnalyzeKZero",
       file("in.dump", dump_text()),
       "analyze {d}/in.dump --k 0" + ANALYZE_TO,
       {"--k", "contact counts from 1 to 12, got 0"}},
      {"AnalyzeKTwice",
       file("in.dump", dump_text()),
       "analyze {d}/in.dump --k 4,4" + ANALYZE_TO,
       {"--k", "4 is listed twice"}},
      {"AnalyzeKWord", file("in.dump", dump_text()), "analyze {d}/in.dump --k four" + ANALYZE_TO, {"--k", "four"}},
      {"AnalyzeSlabWidthNan",
       file("in.dump", dump_text()),
       "analyze {d}/in.dump --slab-width nan" + ANALYZE_TO,
       {"--slab-width", "must be > 0"}},
      {"AnalyzeRateNan",
       file("in.dump", dump_text()),
       "analyze {d}/in.dump --dt 0.001 --rate nan" + ANALYZE_TO,
       {"--rate", "finite shear rate >= 0, got nan"}},
      {"AnalyzeRateNegative",
       file("in.dump", dump_text()),
       "analyze {d}/in.dump --dt 0.001 --rate -2" + ANALYZE_TO,
       {"--rate", "got -2"}},
      {"AnalyzeDtNegative",
       file("in.dump", dump_text()),
       "analyze {d}/in.dump --dt -1" + ANALYZE_TO,
       {"--dt", "finite time step > 0, got -1"}},
      {"AnalyzeDtInf", file("in.dump", dump_text()), "analyze {d}/in.dump --dt inf" + ANALYZE_TO, {"--dt", "got inf"}},
      {"AnalyzeDtZero", file("in.dump", dump_text()), "analyze {d}/in.dump --dt 0" + ANALYZE_TO, {"--dt", "got 0"}},
      {"AnalyzeRateWithoutDt",
       file("in.dump", dump_text()),
       "analyze {d}/in.dump --rate 5" + ANALYZE_TO,
       {"--rate", "needs --dt"}},
      {"AnalyzeRateOfAThickenOutput",
       copy_of(good_h5(), "run.h5"),
       "analyze {d}/run.h5 --dt 1 --rate 5" + ANALYZE_TO,
       {"--rate", "for LAMMPS dumps only"}},
      {"AnalyzeSlabWidthInf",
       file("in.dump", dump_text()),
       "analyze {d}/in.dump --slab-width inf" + ANALYZE_TO,
       {"--slab-width", "must be > 0 and finite"}},
      {"AnalyzeOutputIsADevice",
       file("in.dump", dump_text()),
       "analyze {d}/in.dump -o /dev/null",
       {"-o /dev/null", "is not a regular file"}},
      {"AnalyzeCriterionUnknown",
       file("in.dump", dump_text()),
       "analyze {d}/in.dump --criterion cube" + ANALYZE_TO,
       {"--criterion", "cube"}},
      {"AnalyzeOutputFolderMissing",
       file("in.dump", dump_text()),
       "analyze {d}/in.dump -o {d}/nodir/out.h5",
       {"-o", "nodir", "does not exist"}},
      {"AnalyzeOutputFolderIsAFile",
       files({{"in.dump", dump_text()}, {"afile", "x"}}),
       "analyze {d}/in.dump -o {d}/afile/out.h5",
       {"-o", "afile", "is not a folder"}},
      // ---- the LAMMPS peer's log (thicken analyze --stress-log)
      {"StressLogWithoutItsThermoBlock",
       files({{"in.dump", dump_text()}, {"log.lammps", log_text("Step Temp E_pair")}}),
       STRESS_LOG,
       {"log.lammps", "no thermo block 'Step Time v_sxz'", "thermo_style custom step time v_sxz"}},
      {"StressLogUnfinished",
       files({{"in.dump", dump_text()}, {"log.lammps", log_text("Step Time v_sxz", "")}}),
       STRESS_LOG,
       {"log.lammps", "without LAMMPS' 'Loop time' line", "did not finish"}},
      {"StressLogRowNotANumber",
       files({{"in.dump", dump_text()}, {"log.lammps", log_text("Step Time v_sxz", "Loop time", "x1")}}),
       STRESS_LOG,
       {"log.lammps:4:", "cannot read 'x1' as a number (v_sxz)"}},
      {"StressLogTwoRuns",
       files({{"in.dump", dump_text()}, {"log.lammps", log_text() + log_text()}}),
       STRESS_LOG,
       {"log.lammps:", "a second thermo block", "one run per log"}},
      {"StressLogOfAnotherTimeStep",
       files({{"in.dump", dump_text()}, {"log.lammps", log_text()}}),
       "analyze {d}/in.dump --dt 0.02 --rate 2 --stress-log {d}/log.lammps" + ANALYZE_TO,
       {"log.lammps", "step 10 is at time 0.1", "--dt 0.02 puts it at 0.2"}},
      {"StressLogStrainMinKeepsNoRow",
       files({{"in.dump", dump_text()}, {"log.lammps", log_text()}}),
       STRESS_LOG + " --strain-min 5",
       {"log.lammps", "--strain-min 5 keeps no row", "strain 0 to 0.4"}},
      {"StressLogMissing", file("in.dump", dump_text()), STRESS_LOG, {"--stress-log", "log.lammps"}},
      {"StressLogWithoutRate",
       files({{"in.dump", dump_text()}, {"log.lammps", log_text()}}),
       "analyze {d}/in.dump --stress-log {d}/log.lammps" + ANALYZE_TO,
       {"--stress-log", "needs --rate > 0"}},
      {"Eta0WithoutStressLog",
       file("in.dump", dump_text()),
       "analyze {d}/in.dump --eta0 2" + ANALYZE_TO,
       {"--eta0", "only with --stress-log"}},
      {"Eta0Zero",
       files({{"in.dump", dump_text()}, {"log.lammps", log_text()}}),
       STRESS_LOG + " --eta0 0",
       {"--eta0", "finite viscosity > 0, got 0"}},
      {"Eta0SoSmallEtaROverflows",
       files({{"in.dump", dump_text()}, {"log.lammps", log_text()}}),
       STRESS_LOG + " --eta0 1e-320",
       {"log.lammps", "--eta0", "eta_r = sxz / (eta0 rate) = inf, not a finite number"}},
      // '' was read as 0 (a strain_min, a rate): refused as the empty value it is.
      {"AnalyzeStrainMinEmpty",
       file("in.dump", dump_text()),
       "analyze {d}/in.dump --strain-min ''" + ANALYZE_TO,
       {"--strain-min", "an empty value"}},
      {"AnalyzeRateEmpty",
       file("in.dump", dump_text()),
       "analyze {d}/in.dump --dt 0.001 --rate ''" + ANALYZE_TO,
       {"--rate", "an empty value"}},
      // ---- HDF5 trajectory (thicken analyze)
      {"TrajectoryAbsent",
       copy_of(shared() / "notraj.h5", "run.h5"),
       "analyze {d}/run.h5" + ANALYZE_TO,
       {"run.h5", "/particles/all/position/value", "no trajectory in this file"}},
      {"TrajectoryTruncated",
       copy_of(good_h5(), "run.h5", truncated(20000)),
       "analyze {d}/run.h5" + ANALYZE_TO,
       {"run.h5", "cannot open HDF5 file", "truncated file"}},
      {"TrajectoryGarbageAfterSignature",
       file("run.h5", garbage(true)),
       "analyze {d}/run.h5" + ANALYZE_TO,
       {"run.h5", "HDF5 file"}},
      {"TrajectoryFramesDisagree",
       copy_of(good_h5(), "run.h5",
               [](const fs::path& p) {
                 auto f = thicken::io::h5::File::open_rw(p.string());
                 f.open_group("observables").open_dataset("strain/value").append(1.0);
                 f.close();
               }),
       "analyze {d}/run.h5" + ANALYZE_TO,
       {"run.h5", "/observables/strain/value", "rows for", "frames of positions"}},
      {"TrajectoryHugeShape",
       [](const fs::path& d) { write_huge_shape(d / "run.h5"); },
       "analyze {d}/run.h5" + ANALYZE_TO,
       {"run.h5", "/particles/all/position/value", "need about", "is available"}},
      {"TrajectoryZeroedHalf",
       copy_of(good_h5(), "run.h5", zero_second_half),
       "analyze {d}/run.h5" + ANALYZE_TO,
       {"run.h5", "a damaged file?"}},
      {"TrajectoryStepGoesBack",
       copy_of(good_h5(), "run.h5", [](const fs::path& p) { h5_poke(p, "particles/all/position/step", {1}, 0); }),
       "analyze {d}/run.h5" + ANALYZE_TO,
       {"run.h5", "/particles/all/position/step: frame 1", "frames go forward"}},
      {"TrajectoryStrainRewound",
       copy_of(good_h5(), "run.h5", [](const fs::path& p) { h5_poke(p, "observables/strain/value", {1}, 0.0); }),
       "analyze {d}/run.h5" + ANALYZE_TO,
       {"run.h5", "/observables/le_offset/value: frame 1", "is not that of strain 0"}},
      {"TrajectoryOffsetIsNotTheTilt",
       copy_of(good_h5(), "run.h5", [](const fs::path& p) { h5_poke(p, "observables/le_offset/value", {0}, 1.5); }),
       "analyze {d}/run.h5" + ANALYZE_TO,
       {"run.h5", "/observables/le_offset/value: frame 0", "is not the box's tilt"}},
      {"TrajectoryParticlesCoincide",
       copy_of(good_h5(), "run.h5",
               [](const fs::path& p) {
                 for (const hsize_t i : {0, 1})
                   for (const hsize_t d : {0, 1, 2}) h5_poke(p, "particles/all/position/value", {0, i, d}, 1.0);
               }),
       "analyze {d}/run.h5" + ANALYZE_TO,
       {"run.h5", "frame 0", "particles 0 and 1 are both at (1, 1, 1)"}},
      {"OvitoOfAZeroedHalf",
       copy_of(good_h5(), "run.h5", zero_second_half),
       "export ovito {d}/run.h5 -o {d}/frame",
       {"run.h5", "a damaged file?"}},
      {"OvitoVelocityNan",
       copy_of(good_h5(), "run.h5",
               [](const fs::path& p) {
                 h5_poke(p, "particles/all/velocity/value", {1, 5, 0}, NAN);
               }),
       "export ovito {d}/run.h5 --frame 1 -o {d}/frame",
       {"run.h5", "/particles/all/velocity/value: frame 1", "particle 5"}},
      // Positions are written wrapped: 1e300 is damage (analyze wrapped it; export overflowed its image).
      {"TrajectoryPositionOutsideTheBox",
       copy_of(good_h5(), "run.h5",
               [](const fs::path& p) {
                 h5_poke(p, "particles/all/position/value", {0, 0, 0}, 1e300);
               }),
       "analyze {d}/run.h5" + ANALYZE_TO,
       {"run.h5", "frame 0: particle 0 at (1e+300", "outside the box"}},
      {"OvitoPositionOutsideTheBoxInAnEarlierFrame",
       copy_of(good_h5(), "run.h5",
               [](const fs::path& p) {
                 h5_poke(p, "particles/all/position/value", {0, 0, 0}, 1e300);
               }),
       "export ovito {d}/run.h5 -o {d}/frame",
       {"run.h5", "frame 0: particle 0 at (1e+300", "outside the box"}},
      {"OvitoVirialNan",
       copy_of(good_h5(), "run.h5",
               [](const fs::path& p) {
                 h5_poke(p, "particles/all/virial/value", {1, 5, 4}, NAN);
               }),
       "export ovito {d}/run.h5 -o {d}/frame",
       {"run.h5", "/particles/all/virial/value: frame 1", "particle 5", "not a finite number"}},
      {"OvitoFrameEmpty",
       shared_runs(),
       "export ovito {s}/good.h5 --frame '' -o {d}/frame",
       {"--frame", "an empty value"}},
      {"OvitoKEmpty", shared_runs(), "export ovito {s}/good.h5 --k '' -o {d}/frame", {"--k", "an empty value"}},
      {"OvitoSlabWidthTiny",
       shared_runs(),
       "export ovito {s}/good.h5 --slab-width 1e-320 -o {d}/frame",
       {"--slab-width", "more than 1e7 slabs"}},
      {"OvitoPrefixIsADevice",
       shared_runs(),
       "export ovito {s}/good.h5 -o /dev/null",
       {"-o /dev/null", "is not a regular file"}},
      {"CheckpointParticlesCoincide",
       copy_of(good_ckpt(), "in.ckpt",
               [](const fs::path& p) {
                 for (const char* x : {"checkpoint/particles/x", "checkpoint/particles/y", "checkpoint/particles/z"})
                   for (const hsize_t i : {4, 9}) h5_poke(p, x, {i}, 2.5);
               }),
       RESTART + "{d}/in.ckpt",
       {"in.ckpt", "/checkpoint/particles", "particles 4 and 9 are both at (2.5, 2.5, 2.5)"}},
      // Two spheres overlapping beyond the limit at which a run stops: a corrupt checkpoint, not a
      // numerical failure that says "reduce integrator.dt".
      {"CheckpointParticlesOverlapDeeply",
       copy_of(good_ckpt(), "in.ckpt",
               [](const fs::path& p) {
                 for (const char* x : {"checkpoint/particles/x", "checkpoint/particles/y", "checkpoint/particles/z"})
                   h5_poke(p, x, {4}, 2.5), h5_poke(p, x, {9}, 2.55);
               }),
       RESTART + "{d}/in.ckpt",
       {"in.ckpt", "/checkpoint/particles", "overlap by", "beyond the 0.25 d at which a run stops"}},
      {"CheckpointSpringHuge",
       copy_of(good_ckpt(), "in.ckpt", [](const fs::path& p) { h5_poke(p, "checkpoint/pairs/hx", {0}, 1e300); }),
       RESTART + "{d}/in.ckpt",
       {"in.ckpt", "/checkpoint/pairs/hx, hy, hz", "pair 0", "more than the box edge"}},
      // ---- checkpoint (--restart)
      {"CheckpointMissing", shared_runs(), RESTART + "{d}/none.ckpt", {"--restart", "none.ckpt"}},
      {"CheckpointIsADevice", shared_runs(), RESTART + "/dev/zero", {"/dev/zero", "is not a regular file"}},
      {"CheckpointTruncated",
       copy_of(good_ckpt(), "in.ckpt", truncated(5000)),
       RESTART + "{d}/in.ckpt",
       {"in.ckpt", "truncated file"}},
      {"CheckpointGarbage", file("in.ckpt", garbage(false)), RESTART + "{d}/in.ckpt", {"in.ckpt", "HDF5 file"}},
      {"CheckpointIsARunOutput",
       copy_of(good_h5(), "in.ckpt"),
       RESTART + "{d}/in.ckpt",
       {"in.ckpt", "/checkpoint: not a thicken checkpoint"}},
      {"CheckpointOfOtherPhysics",
       copy_of(good_ckpt(), "in.ckpt"),
       RESTART + "{d}/in.ckpt --set contact.k0=2e5",
       {"in.ckpt", "contact.k0"}},
      {"CheckpointWithoutFormat",
       copy_of(good_ckpt(), "in.ckpt", [](const fs::path& p) { h5_delete_attr(p, "checkpoint", "format"); }),
       RESTART + "{d}/in.ckpt",
       {"in.ckpt", "/checkpoint", "format 'none' is not 'thicken checkpoint 2'"}},
      {"CheckpointMissingArray",
       copy_of(good_ckpt(), "in.ckpt", [](const fs::path& p) { h5_unlink(p, "checkpoint/particles/x"); }),
       RESTART + "{d}/in.ckpt",
       {"in.ckpt", "particles/x", "no dataset here"}},
      {"CheckpointStepNegative",
       copy_of(good_ckpt(), "in.ckpt", [](const fs::path& p) { h5_set_attr(p, "checkpoint", "step", -5); }),
       RESTART + "{d}/in.ckpt",
       {"in.ckpt", "/checkpoint", "step = -5 is negative", "a corrupt checkpoint"}},
      {"CheckpointStepDisagreesWithTime",
       copy_of(good_ckpt(), "in.ckpt", [](const fs::path& p) { h5_set_attr(p, "checkpoint", "step", 1e6); }),
       RESTART + "{d}/in.ckpt",
       {"in.ckpt", "/checkpoint", "step = 1000000 and time", "disagree"}},
      {"CheckpointTimeInf",
       copy_of(good_ckpt(), "in.ckpt", [](const fs::path& p) { h5_set_attr(p, "checkpoint", "time", INFINITY); }),
       RESTART + "{d}/in.ckpt",
       {"in.ckpt", "/checkpoint", "time = inf is not a finite number"}},
      {"CheckpointStrainShifted",
       copy_of(good_ckpt(), "in.ckpt", [](const fs::path& p) { h5_set_attr(p, "checkpoint", "strain0", 3.5); }),
       RESTART + "{d}/in.ckpt",
       {"in.ckpt", "/checkpoint", "strain0 = 3.5"}},
      {"CheckpointPositionHuge",
       copy_of(good_ckpt(), "in.ckpt", [](const fs::path& p) { h5_poke(p, "checkpoint/particles/x", {3}, 1e300); }),
       RESTART + "{d}/in.ckpt",
       {"in.ckpt", "/checkpoint/particles/x", "particle 3", "outside the box", "a corrupt checkpoint"}},
      {"CheckpointPositionNegative",
       copy_of(good_ckpt(), "in.ckpt", [](const fs::path& p) { h5_poke(p, "checkpoint/particles/z", {0}, -2.0); }),
       RESTART + "{d}/in.ckpt",
       {"in.ckpt", "/checkpoint/particles/z", "outside the box"}},
      {"CheckpointVelocityNan",
       copy_of(good_ckpt(), "in.ckpt", [](const fs::path& p) { h5_poke(p, "checkpoint/particles/vx", {0}, NAN); }),
       RESTART + "{d}/in.ckpt",
       {"in.ckpt", "/checkpoint/particles/vx", "not a finite number"}},
      {"CheckpointForceInf",
       copy_of(good_ckpt(), "in.ckpt",
               [](const fs::path& p) { h5_poke(p, "checkpoint/particles/fz", {7}, -INFINITY); }),
       RESTART + "{d}/in.ckpt",
       {"in.ckpt", "/checkpoint/particles/fz", "value 7 is -inf"}},
      {"CheckpointVelocityHuge",
       copy_of(good_ckpt(), "in.ckpt", [](const fs::path& p) { h5_poke(p, "checkpoint/particles/vy", {0}, 1e12); }),
       RESTART + "{d}/in.ckpt",
       {"in.ckpt", "/checkpoint/particles/vx, vy, vz", "more than the box edge"}},
      {"CheckpointForceHuge",
       copy_of(good_ckpt(), "in.ckpt", [](const fs::path& p) { h5_poke(p, "checkpoint/particles/fz", {2}, 1e20); }),
       RESTART + "{d}/in.ckpt",
       {"in.ckpt", "/checkpoint/particles/fx, fy, fz", "particle 2 would move"}},
      {"CheckpointFirstAfterSteps",
       copy_of(good_ckpt(), "in.ckpt", [](const fs::path& p) { h5_set_attr(p, "checkpoint", "first", 1); }),
       RESTART + "{d}/in.ckpt",
       {"in.ckpt", "/checkpoint", "attribute first = 1 at step"}},
      {"CheckpointBuildsBeyondSteps",
       copy_of(good_ckpt(), "in.ckpt", [](const fs::path& p) { h5_set_attr(p, "checkpoint", "builds", 1e9); }),
       RESTART + "{d}/in.ckpt",
       {"in.ckpt", "/checkpoint", "builds = 1000000000"}},
      {"CheckpointDisplacementBeyondTheSkin",
       copy_of(good_ckpt(), "in.ckpt", [](const fs::path& p) { h5_poke(p, "checkpoint/particles/dx", {2}, 5.0); }),
       RESTART + "{d}/in.ckpt",
       {"in.ckpt", "/checkpoint/particles/dx", "more than the skin"}},
      {"CheckpointListBuiltInTheFuture",
       copy_of(good_ckpt(), "in.ckpt", [](const fs::path& p) { h5_set_attr(p, "checkpoint", "built_strain", 7.0); }),
       RESTART + "{d}/in.ckpt",
       {"in.ckpt", "/checkpoint", "built_strain = 7"}},
      {"CheckpointListRadiusChanged",
       copy_of(good_ckpt(), "in.ckpt", [](const fs::path& p) { h5_set_attr(p, "checkpoint", "r_list", 0.5); }),
       RESTART + "{d}/in.ckpt",
       {"in.ckpt", "/checkpoint", "r_list = 0.5"}},
      {"CheckpointRowsNegative",
       copy_of(good_ckpt(), "in.ckpt",
               [](const fs::path& p) { h5_set_attr(p, "checkpoint/run", "timeseries_rows", -1); }),
       RESTART + "{d}/in.ckpt",
       {"in.ckpt", "/checkpoint/run", "timeseries_rows = -1"}},
      {"CheckpointSampleInProgressNan",
       copy_of(good_ckpt(), "in.ckpt",
               [](const fs::path& p) { h5_set_attr(p, "checkpoint/run", "interval_overlap", NAN); }),
       RESTART + "{d}/in.ckpt",
       {"in.ckpt", "/checkpoint/run", "interval_overlap = nan"}},
      {"CheckpointSceneGarbage",
       copy_of(good_ckpt(), "in.ckpt",
               [](const fs::path& p) { h5_set_string_attr(p, "checkpoint", "scene_toml", "[run\n"); }),
       RESTART + "{d}/in.ckpt",
       {"in.ckpt: scene_toml:1:", "TOML syntax error", "the scene it was written with"}},
      {"CheckpointZeroedHalf",
       copy_of(good_ckpt(), "in.ckpt", zero_second_half),
       RESTART + "{d}/in.ckpt",
       {"in.ckpt", "/checkpoint"}},
      // A run resumed into its own output keeps that output's analysis and sampling.
      {"RestartIntoItsOutputChangesAnalysisK",
       [](const fs::path& d) {
         make_shared_runs();
         fs::copy_file(good_h5(), d / "run.h5");
         fs::copy_file(good_ckpt(), d / "run.h5.ckpt");
       },
       "run {s}/scene.toml --restart {d}/run.h5.ckpt -o {d}/run.h5 --set run.strain=0.03 --set 'analysis.k=[4]'",
       {"run.h5.ckpt", "analysis.k", "its output was written with [2, 3, 4, 5, 6]", "[4]"}},
      {"RestartIntoAnOutputWhoseTrajectoryWasCut",
       [](const fs::path& d) {
         make_shared_runs();
         fs::copy_file(good_h5(), d / "run.h5");
         fs::copy_file(good_ckpt(), d / "run.h5.ckpt");
         auto f = thicken::io::h5::File::open_rw((d / "run.h5").string());
         f.open_group("particles/all/position").open_dataset("value").truncate(1);
         f.close();
       },
       "run {s}/scene.toml --restart {d}/run.h5.ckpt -o {d}/run.h5",
       {"run.h5.ckpt", "does not hold the run it belongs to"}},
      {"RestartIntoAnOutputWhoseTimeSeriesWasCut",
       [](const fs::path& d) {
         make_shared_runs();
         fs::copy_file(good_h5(), d / "run.h5");
         fs::copy_file(good_ckpt(), d / "run.h5.ckpt");
         auto f = thicken::io::h5::File::open_rw((d / "run.h5").string());
         f.open_group("timeseries").open_dataset("eta_r").truncate(1);
         f.close();
       },
       "run {s}/scene.toml --restart {d}/run.h5.ckpt -o {d}/run.h5",
       {"run.h5.ckpt", "does not hold the run it belongs to"}},
      // A nan or inf in the rows a restart keeps (a damaged output whose shape is whole) reached the
      // averages: its /summary held eta_r_mean = nan. Such an output is not continued.
      {"RestartIntoAnOutputWithANanInItsTimeSeries",
       copy_of(good_h5(), "run.h5",
               [](const fs::path& p) {
                 fs::copy_file(good_ckpt(), p.string() + ".ckpt");
                 h5_poke(p, "timeseries/eta_r", {1}, NAN);
               }),
       "run {s}/scene.toml --restart {d}/run.h5.ckpt -o {d}/run.h5",
       {"run.h5.ckpt", "does not hold the run it belongs to"}},
      {"RestartIntoAnOutputWithAnInfiniteStress",
       copy_of(good_h5(), "run.h5",
               [](const fs::path& p) {
                 fs::copy_file(good_ckpt(), p.string() + ".ckpt");
                 h5_poke(p, "timeseries/stress", {2, 4}, INFINITY);
               }),
       "run {s}/scene.toml --restart {d}/run.h5.ckpt -o {d}/run.h5",
       {"run.h5.ckpt", "does not hold the run it belongs to"}},
      {"RestartIntoItsOutputChangesSampleEvery",
       [](const fs::path& d) {
         make_shared_runs();
         fs::copy_file(good_h5(), d / "run.h5");
         fs::copy_file(good_ckpt(), d / "run.h5.ckpt");
       },
       "run {s}/scene.toml --restart {d}/run.h5.ckpt -o {d}/run.h5 --set output.sample_every=0.002",
       {"run.h5.ckpt", "output.sample_every", "its output was written with 0.005"}},
      {"CheckpointIsTheOutput",
       copy_of(good_ckpt(), "in.ckpt"),
       "run {s}/scene.toml --restart {d}/in.ckpt -o {d}/in.ckpt",
       {"-o", "in.ckpt", "is also an input"}},
      // ---- thicken run: options and the output
      {"RunOutputIsTheScene",
       scene({}),
       "run {d}/scene.toml -o {d}/scene.toml",
       {"-o", "scene.toml", "is also an input"}},
      {"RunThreadsZero", scene({}), RUN + "--threads 0", {"--threads", "must be a whole number >= 1, got '0'"}},
      {"RunThreadsWord", scene({}), RUN + "--threads many", {"--threads", "got 'many'"}},
      {"RunUnknownOption", scene({}), RUN + "--frobnicate", {"--frobnicate"}},
      {"RunOutputFolderMissing",
       scene({}),
       "run {d}/scene.toml -o {d}/nodir/out.h5",
       {"-o", "nodir", "does not exist"}},
      {"RunOutputFolderIsAFile",
       files({{"scene.toml", scene_text()}, {"afile", "x"}}),
       "run {d}/scene.toml -o {d}/afile/out.h5",
       {"-o", "afile", "is not a folder"}},
      {"RunOutputIsAFolder", files({{"scene.toml", scene_text()}}), "run {d}/scene.toml -o {d}", {"-o", "is a folder"}},
      {"RunOutputFileFolderMissing",
       [](const fs::path& d) {
         write_bytes(d / "scene.toml", scene_text({}, "file = \"" + (d / "nodir/x.h5").string() + "\"\n"));
       },
       "run {d}/scene.toml",
       {"output.file", "nodir", "does not exist"}},
      {"RunCheckpointIsAFolder",
       [](const fs::path& d) {
         write_bytes(d / "scene.toml", scene_text());
         fs::create_directories(d / "out.h5.ckpt");
       },
       RUN + "--set output.checkpoint_every=0.01",
       {"-o", "out.h5: its checkpoint", "out.h5.ckpt: is a folder"}},
      {"RunCheckpointIsTheScene",
       [](const fs::path& d) { write_bytes(d / "run.ckpt", scene_text()); },
       "run {d}/run.ckpt -o {d}/run --set output.checkpoint_every=0.01",
       {"its checkpoint", "is also an input"}},
      // A scene '' was read as no scene file: the run started the defaults (N = 1688, minutes).
      {"RunSceneEmpty", nothing(), "run '' -o {d}/out.h5", {"scene", "an empty value"}},
      // `-o ''` was read as no -o: the run wrote thicken.h5 in the working folder.
      {"RunOutputEmpty", scene({}), "run {d}/scene.toml -o ''", {"-o", "an empty value"}},
      // A lock that is a folder or a link is not one thicken left: taking it over removed it.
      {"RunOutputLockIsAFolder",
       [](const fs::path& d) {
         write_bytes(d / "scene.toml", scene_text());
         fs::create_directories(d / "out.h5.lock");
       },
       RUN,
       {"out.h5.lock", "is not a regular file"}},
      {"RunCheckpointLockIsALink",
       [](const fs::path& d) {
         write_bytes(d / "scene.toml", scene_text());
         write_bytes(d / "precious.txt", "keep me");
         fs::create_symlink("precious.txt", d / "out.h5.ckpt.lock");
       },
       RUN + "--set output.checkpoint_every=0.01",
       {"out.h5.ckpt.lock", "is not a regular file"}},
      {"RunOutputNameTooLong",
       scene({}),
       "run {d}/scene.toml -o {d}/" + std::string(300, 'n') + ".h5",
       {"-o", "bytes long, more than 255"}},
      {"NoCommand", nothing(), "", {"subcommand is required"}},
      {"UnknownCommand", nothing(), "frob {d}/x", {"unknown command 'frob'"}},
      // ---- sweep files (thicken sweep)
      {"SweepMissing", nothing(), SWEEP, {"sweep.toml", "sweep file not found"}},
      {"SweepFileIsADevice", nothing(), "sweep /dev/zero", {"/dev/zero", "the sweep file is not a regular file"}},
      {"SweepBinary", sweep(garbage(false)), SWEEP, {"sweep.toml:", "TOML syntax error"}},
      {"SweepUnknownKey",
       sweep(sweep_head + "jbos = 2\n[grid]\n\"flow.rate\" = [1]\n"),
       SWEEP,
       {"sweep.toml", "jbos", "unknown key"}},
      {"SweepDuplicateKey",
       sweep(sweep_head + "jobs = 1\njobs = 2\n[grid]\n\"flow.rate\" = [1]\n"),
       SWEEP,
       {"sweep.toml:", "cannot redefine", "jobs"}},
      {"SweepNoGrid", sweep(sweep_head), SWEEP, {"sweep.toml", "grid", "required"}},
      {"SweepGridNan",
       sweep(sweep_head + "[grid]\n\"flow.rate\" = [1, nan]\n"),
       SWEEP,
       {"sweep.toml", "grid.flow.rate", "every value must be a finite number"}},
      {"SweepGridBoolean",
       sweep(sweep_head + "[grid]\n\"flow.rate\" = [true]\n"),
       SWEEP,
       {"sweep.toml", "grid.flow.rate", "finite number"}},
      {"SweepGridValueTwice",
       sweep(sweep_head + "[grid]\n\"flow.rate\" = [1, 1]\n"),
       SWEEP,
       {"sweep.toml", "grid.flow.rate", "listed twice"}},
      {"SweepGridNotAList",
       sweep(sweep_head + "[grid]\n\"flow.rate\" = \"fast\"\n"),
       SWEEP,
       {"sweep.toml", "grid.flow.rate", "non-empty list of numbers"}},
      {"SweepJobsZero",
       sweep(sweep_head + "jobs = 0\n[grid]\n\"flow.rate\" = [1]\n"),
       SWEEP,
       {"sweep.toml", "jobs", "whole number >= 1"}},
      {"SweepCheckpointEveryNan",
       sweep(sweep_head + "checkpoint_every = nan\n[grid]\n\"flow.rate\" = [1]\n"),
       SWEEP,
       {"sweep.toml", "checkpoint_every", "strain > 0"}},
      {"SweepSceneMissing",
       file("sweep.toml", "scene = \"none.toml\"\n[grid]\n\"flow.rate\" = [1]\n"),
       SWEEP,
       {"sweep.toml", "scene", "none.toml", "not found"}},
      {"SweepPointInvalid",
       sweep(sweep_head + "[grid]\n\"flow.rate\" = [1, -1]\n"),
       SWEEP,
       {"sweep.toml", "point rate--1", "flow.rate", "must be >= 0"}},
      {"SweepSetUnknownKey",
       sweep(sweep_head + "[set]\n\"contact.mu_s\" = 1\n[grid]\n\"flow.rate\" = [1]\n"),
       SWEEP,
       {"sweep.toml", "contact.mu_s", "did you mean 'contact.mu'"}},
      {"SweepKeyInSetAndGrid",
       sweep(sweep_head + "[set]\n\"flow.rate\" = 2\n[grid]\n\"flow.rate\" = [1]\n"),
       SWEEP,
       {"sweep.toml", "grid.flow.rate", "is also in [set]"}},
      {"SweepHugeGrid",
       sweep(sweep_head + "[grid]\n" +
             [] {
               std::string g;
               for (const char* k : {"flow.rate", "contact.k0", "run.strain"}) {
                 g += std::string("\"") + k + "\" = [";
                 for (int i = 0; i < 100; ++i) g += (i ? ", " : "") + std::to_string(1 + i);
                 g += "]\n";
               }
               return g;
             }()),
       SWEEP,
       {"sweep.toml", "grid", "1000000 points is more than 10000"}},
      {"SweepOutputIsAFile",
       [](const fs::path& d) {
         write_bytes(d / "scene.toml", scene_text());
         write_bytes(d / "afile", "x");
         write_bytes(d / "sweep.toml", "scene = \"scene.toml\"\noutput = \"afile\"\n[grid]\n\"flow.rate\" = [1]\n");
       },
       SWEEP,
       {"sweep.toml", "output", "cannot create the folder", "afile"}},
      {"SweepStrainOverflowsTheStepCount",
       sweep(sweep_head + "[set]\n\"run.strain\" = 1e20\n[grid]\n\"flow.rate\" = [1]\n"),
       SWEEP,
       {"sweep.toml", "run.strain", "more than 2^53"}},
      // A point run before, whose physics the sweep file then changes: named by the key the file changed
      // (system.phi), not by the box edge it derives (system.L).
      {"SweepPointRunWithAnotherPhi",
       [](const fs::path& d) {
         write_bytes(d / "scene.toml", scene_text());
         write_bytes(d / "sweep.toml", "scene = \"scene.toml\"\n[grid]\n\"flow.rate\" = [5]\n");
         ASSERT_EQ(sh("sweep " + (d / "sweep.toml").string() + " --quiet").code, 0);
         write_bytes(d / "sweep.toml",
                     "scene = \"scene.toml\"\n[set]\n\"system.phi\" = 0.45\n[grid]\n\"flow.rate\" = [5]\n");
       },
       SWEEP,
       {"rate-5.h5.ckpt: system.phi: it was run with 0.5, the scene now says 0.45"}},
      {"SweepPointResumedWithAnotherAnalysisK",
       [](const fs::path& d) {
         write_bytes(d / "scene.toml", scene_text());
         write_bytes(d / "sweep.toml", "scene = \"scene.toml\"\n[grid]\n\"flow.rate\" = [5]\n");
         ASSERT_EQ(sh("sweep " + (d / "sweep.toml").string() + " --quiet").code, 0);
         fs::remove(d / "sweep-points/rate-5.done");  // as if killed at its last checkpoint
         write_bytes(d / "sweep.toml",
                     "scene = \"scene.toml\"\n[set]\n\"analysis.k\" = [4]\n[grid]\n\"flow.rate\" = [5]\n");
       },
       "sweep {d}/sweep.toml",
       {"rate-5.h5.ckpt: analysis.k: its output was written with [2, 3, 4, 5, 6]"}},
      {"SweepPointBeyond64Bits",
       sweep(sweep_head + "output = \"pts\"\n[grid]\n\"flow.rate\" = [1]\n"),
       "sweep {d}/sweep.toml --point 99999999999999999999999",
       {"sweep.toml", "--point 99999999999999999999999", "no such point"}},
      {"SweepPointOutOfRangeCreatesNoFolder",
       sweep(sweep_head + "output = \"pts\"\n[grid]\n\"flow.rate\" = [1]\n"),
       "sweep {d}/sweep.toml --point 999",
       {"sweep.toml", "--point 999", "an index 0 to 0"}},
      {"SweepSummaryIsAFolder",
       [](const fs::path& d) {
         write_bytes(d / "scene.toml", scene_text());
         write_bytes(d / "sweep.toml", "scene = \"scene.toml\"\noutput = \"pts\"\n[grid]\n\"flow.rate\" = [5]\n");
         fs::create_directories(d / "pts/summary.csv");
       },
       "sweep {d}/sweep.toml --summary",
       {"sweep.toml: output", "summary.csv: is a folder"}},
      {"SweepCheckpointEveryOverflowsTheStepCount",
       sweep(sweep_head + "checkpoint_every = 1e300\n[grid]\n\"flow.rate\" = [5]\n"),
       SWEEP,
       {"sweep.toml: checkpoint_every", "steps of point rate-5", "more than 2^53"}},
      {"SweepRateGivesNotOneStep",
       sweep(sweep_head + "[grid]\n\"flow.rate\" = [1e300]\n"),
       SWEEP,
       {"sweep.toml", "point rate-1e+300", "run.strain", "less than one step"}},
      {"SweepTableHeaderTooDeep",
       sweep(sweep_head + "[grid]\n\"flow.rate\" = [1]\n[" + dotted(70000) + "]\n"),
       SWEEP,
       {"sweep.toml:4:", "nesting", "more than 64 levels"}},
      {"SweepHugeKey",
       sweep(sweep_head + std::string(1 << 20, 'j') + " = 2\n[grid]\n\"flow.rate\" = [1]\n"),
       SWEEP,
       {"sweep.toml", "jjjjjjjj...", "unknown key"}},
      {"SweepOutputWithNul",
       sweep(sweep_head + "output = \"pts\\u0000x\"\n[grid]\n\"flow.rate\" = [1]\n"),
       SWEEP,
       {"sweep.toml: output", "control character \\x00"}},
      // issue 32, verified again: a key given as a quoted key and in a table is one key given twice
      // (the second silently won, while the point's name listed both).
      {"SweepGridKeyGivenTwice",
       sweep(sweep_head + "[grid]\n\"flow.rate\" = [1, 2]\n[grid.flow]\nrate = [3]\n"),
       SWEEP,
       {"sweep.toml", "grid.flow.rate", "given twice"}},
      {"SweepSetKeyGivenTwice",
       sweep(sweep_head + "[set]\n\"flow.rate\" = 1\n[set.flow]\nrate = 2\n[grid]\n\"contact.k0\" = [1e5]\n"),
       SWEEP,
       {"sweep.toml", "set.flow.rate", "given twice"}},
      // A name its files cannot have (over 255 bytes with .h5.ckpt.tmp.lock): refused before any point runs.
      {"SweepPointNameTooLong",
       sweep(sweep_head + "[grid]\n" +
             [] {
               std::string g;
               for (const char* k : {"flow.rate", "contact.k0", "contact.kt_ratio", "contact.mu", "drag.eta0",
                                     "thermal.kT", "lubrication.delta", "lubrication.max_gap", "integrator.safety",
                                     "integrator.skin", "analysis.slab_width", "run.strain_min"})
                 g += std::string("\"") + k + "\" = [0.0123456789012345]\n";
               return g;
             }()),
       SWEEP,
       {"sweep.toml", "its name is", "bytes, more than 238"}},
      // A string in [set] is quoted with its escapes: its quote does not end it and leave '#' a comment
      // (which made the point start from data.data).
      {"SweepSetStringWithAQuote",
       [](const fs::path& d) {
         write_bytes(d / "scene.toml", init_scene());
         write_bytes(d / "data.data", data_text());
         write_bytes(d / "sweep.toml", "scene = \"scene.toml\"\n[set]\n\"system.init\" = \"" +
                                           (d / "data.data").string() + "\\\" #\"\n[grid]\n\"flow.rate\" = [5]\n");
       },
       SWEEP,
       {"sweep.toml", "system.init", "data.data\" #' not found"}},
      // A [refine] by that no point's table has was refused only after every point had run.
      {"SweepRefineByIsNoColumn",
       sweep(sweep_head + "output = \"pts\"\n[grid]\n\"flow.rate\" = [4, 5]\n[refine]\nkey = \"flow.rate\"\nby = "
                          "\"R_99\"\nthreshold = 0.1\n"),
       "sweep {d}/sweep.toml --quiet",
       {"sweep.toml: refine.by: 'R_99' is not a column of the sweep's table for point rate-4"}},
      {"SweepRefineByRWithoutAnalysis",
       sweep(sweep_head +
             "output = \"pts\"\n[set]\n\"analysis.enabled\" = false\n[grid]\n\"flow.rate\" = [4, 5]\n[refine]\nkey "
             "= \"flow.rate\"\nby = \"R_4\"\nthreshold = 0.1\n"),
       "sweep {d}/sweep.toml --quiet",
       {"refine.by: 'R_4' is not a column"}},
      // --merge '' ran the whole sweep; a refused merge left the points' folder it had made.
      {"SweepMergeEmpty",
       sweep(sweep_head + "[grid]\n\"flow.rate\" = [5]\n"),
       "sweep {d}/sweep.toml --merge ''",
       {"--merge", "an empty value"}},
      {"SweepMergeFromAFileMakesNoFolder",
       files({{"scene.toml", scene_text()},
              {"sweep.toml", sweep_head + "[grid]\n\"flow.rate\" = [5]\n"},
              {"other", "x"}}),
       "sweep {d}/sweep.toml --merge {d}/other",
       {"--merge", "other: not a folder"}},
      {"SweepMergeOfADamagedPointMakesNoFolder",
       [](const fs::path& d) {
         write_bytes(d / "scene.toml", scene_text());
         write_bytes(d / "sweep.toml", "scene = \"scene.toml\"\n[grid]\n\"flow.rate\" = [5]\n");
         fs::create_directories(d / "other");
         write_bytes(d / "other/rate-5.done", "ok\n");
         write_bytes(d / "other/rate-5.h5", garbage(true));
       },
       "sweep {d}/sweep.toml --merge {d}/other",
       {"other/rate-5.h5: point rate-5 cannot be merged"}},
      {"SweepPointEmpty",
       sweep(sweep_head + "output = \"pts\"\n[grid]\n\"flow.rate\" = [1]\n"),
       "sweep {d}/sweep.toml --point ''",
       {"--point", "an empty value"}},
      {"SweepPointFileIsAFolder",
       [](const fs::path& d) {
         write_bytes(d / "scene.toml", scene_text());
         write_bytes(d / "sweep.toml", "scene = \"scene.toml\"\noutput = \"pts\"\n[grid]\n\"flow.rate\" = [5]\n");
         fs::create_directories(d / "pts/rate-5.h5");
       },
       "sweep {d}/sweep.toml --quiet",
       {"sweep.toml: point rate-5:", "rate-5.h5: is a folder"}},
      // A done point's file swapped with another point's: its row would carry the other's results.
      {"SweepDonePointHoldsAnotherPointsFile",
       [](const fs::path& d) {
         write_bytes(d / "scene.toml", scene_text());
         write_bytes(d / "sweep.toml", "scene = \"scene.toml\"\noutput = \"pts\"\n[grid]\n\"flow.rate\" = [5, 6]\n");
         ASSERT_EQ(sh("sweep " + (d / "sweep.toml").string() + " --quiet").code, 0);
         fs::rename(d / "pts/rate-5.h5", d / "pts/x.h5");
         fs::rename(d / "pts/rate-6.h5", d / "pts/rate-5.h5");
         fs::rename(d / "pts/x.h5", d / "pts/rate-6.h5");
       },
       "sweep {d}/sweep.toml --summary",
       {"rate-5.h5: flow.rate: it was run with 6.0, the scene now says 5.0"}},
      // A done point whose run the sweep file now makes longer: it said "done" with the shorter run's row.
      {"SweepDonePointRunStrainChanged",
       [](const fs::path& d) {
         write_bytes(d / "scene.toml", scene_text());
         write_bytes(d / "sweep.toml", "scene = \"scene.toml\"\noutput = \"pts\"\n[grid]\n\"flow.rate\" = [5]\n");
         ASSERT_EQ(sh("sweep " + (d / "sweep.toml").string() + " --quiet").code, 0);
         write_bytes(d / "sweep.toml",
                     "scene = \"scene.toml\"\noutput = \"pts\"\n[set]\n\"run.strain\" = 0.03\n[grid]\n\"flow.rate\" = "
                     "[5]\n");
       },
       "sweep {d}/sweep.toml --quiet",
       {"rate-5.h5: run.strain: it was run with 0.02, the scene now says 0.03", ".done marker"}},
      // ---- sweep summaries (thicken fss)
      {"FssMissing", nothing(), "fss {d}/summary.h5", {"summary", "summary.h5"}},
      {"FssSummaryIsADevice", nothing(), "fss /dev/zero", {"/dev/zero", "is not a regular file"}},
      {"FssGarbage", file("summary.h5", garbage(true)), "fss {d}/summary.h5", {"summary.h5", "HDF5 file"}},
      {"FssNotASummary",
       copy_of(shared() / "notraj.h5", "summary.h5"),
       "fss {d}/summary.h5",
       {"summary.h5", "/points: not a sweep summary"}},
      {"FssMissingColumn",
       [](const fs::path& d) {
         auto c = fss_columns();
         c.erase("R_4");
         write_summary(d / "summary.h5", c, 6);
       },
       "fss {d}/summary.h5",
       {"summary.h5", "/points/R_4", "no such column"}},
      {"FssTableWithoutIndependentSnapshots",  // a table of thicken before R_k_n_eff
       [](const fs::path& d) {
         auto c = fss_columns();
         c.erase("R_4_n_eff");
         write_summary(d / "summary.h5", c, 6);
       },
       "fss {d}/summary.h5",
       {"summary.h5", "/points/R_4_n_eff", "no such column", "--summary"}},
      {"FssTooFewPoints",
       [](const fs::path& d) { write_summary(d / "summary.h5", fss_columns(2), 2); },
       "fss {d}/summary.h5",
       {"summary.h5", "/points", "at least 2 system sizes"}},
      {"FssColumnsOfUnequalLength",
       [](const fs::path& d) {
         auto c = fss_columns();
         c["L"] = {8, 8};
         write_summary(d / "summary.h5", c, 6);
       },
       "fss {d}/summary.h5",
       {"summary.h5", "/points/L: 2 values, but /points/flow.rate has 6"}},
      {"FssRateInf",
       [](const fs::path& d) {
         auto c = fss_columns();
         c["flow.rate"][0] = INFINITY;
         write_summary(d / "summary.h5", c, 6);
       },
       "fss {d}/summary.h5",
       {"summary.h5", "/points/flow.rate", "point 0 has rate inf"}},
      {"FssNoCrossing",
       [](const fs::path& d) {
         auto c = fss_columns();
         c["R_4"] = {0, 0, 0, 0, 0, 0};
         write_summary(d / "summary.h5", c, 6);
       },
       "fss {d}/summary.h5",
       {"summary.h5", "/points/R_4: no crossing", "0 of the 2 sizes", "nothing written"}},
      {"FssPercolatingEverywhere",
       [](const fs::path& d) {
         auto c = fss_columns();
         c["R_4"] = {1, 1, 1, 1, 1, 1};
         write_summary(d / "summary.h5", c, 6);
       },
       "fss {d}/summary.h5",
       {"summary.h5", "/points/R_4: no crossing", "L = 8: 1 to 1"}},
      {"FssCrossingInOneSizeOnly",
       [](const fs::path& d) {
         auto c = fss_columns();
         c["R_4"] = {0.1, 0.5, 0.9, 0, 0.1, 0.2};
         write_summary(d / "summary.h5", c, 6);
       },
       "fss {d}/summary.h5",
       {"summary.h5", "no crossing", "1 of the 2 sizes"}},
      // R and P are fractions (within 5 errors), every error >= 0: a damaged table was fitted (R = 5
      // gave rate_c +- 0).
      {"FssFractionAboveOne",
       [](const fs::path& d) {
         auto c = fss_columns();
         c["R_4"][1] = 5;
         write_summary(d / "summary.h5", c, 6);
       },
       "fss {d}/summary.h5",
       {"summary.h5", "/points/R_4: point 1 has 5 +- 0.05, outside [0, 1]"}},
      {"FssErrorNegative",
       [](const fs::path& d) {
         auto c = fss_columns();
         c["R_4_error"][2] = -0.05;
         write_summary(d / "summary.h5", c, 6);
       },
       "fss {d}/summary.h5",
       {"summary.h5", "/points/R_4_error: point 2 has -0.05"}},
      // A negative count of snapshots left its point out without a word; an infinite (or 1e18) one
      // never ended (the binomial replicas draw that many); a point past the last status line was
      // left out.
      {"FssIndependentSnapshotsNegative",
       [](const fs::path& d) {
         auto c = fss_columns();
         c["R_4_n_eff"][1] = -5;
         write_summary(d / "summary.h5", c, 6);
       },
       "fss {d}/summary.h5",
       {"/points/R_4_n_eff: point 1 has -5", "not a number of independent snapshots"}},
      {"FssIndependentSnapshotsInfinite",
       [](const fs::path& d) {
         auto c = fss_columns();
         c["R_4_n_eff"][4] = INFINITY;
         write_summary(d / "summary.h5", c, 6);
       },
       "fss {d}/summary.h5",
       {"/points/R_4_n_eff: point 4 has inf"}},
      {"FssStatusOfFewerPoints",
       [](const fs::path& d) { write_summary(d / "summary.h5", fss_columns(), 4); },
       "fss {d}/summary.h5",
       {"summary.h5: /points: status has 4 lines, but /points/flow.rate has 6 values"}},
      {"FssKOutOfRange", shared_runs(), "fss {s}/good.h5 --k 13", {"--k", "13"}},
      {"FssBootstrapNegative", shared_runs(), "fss {s}/good.h5 --bootstrap -1", {"--bootstrap", "-1"}},
      // ---- thicken summary
      {"SummaryMissing", nothing(), "summary {d}/none.h5", {"none.h5"}},
      {"SummaryGarbage", file("run.h5", garbage(true)), "summary {d}/run.h5", {"run.h5", "HDF5 file"}},
      {"SummaryOfASweepTable",
       [](const fs::path& d) { write_summary(d / "summary.h5", fss_columns(), 6); },
       "summary {d}/summary.h5",
       {"summary.h5", "/summary: none", "not the output of thicken run or thicken analyze"}},
      {"SummaryOfTwoPoints",
       [](const fs::path& d) {
         make_shared_runs();
         fs::copy_file(good_h5(), d / "a.h5"), fs::copy_file(good_h5(), d / "b.h5");
         h5_set_string_attr(d / "b.h5", "parameters", "flow.rate", "6");
       },
       "summary {d}/a.h5 {d}/b.h5",
       {"b.h5", "/parameters flow.rate: 6", "a.h5 has 5", "not runs of one point"}},
      // One run twice, or a copy of it, is not two runs: combined, its error shrank by sqrt(2).
      {"SummaryOfOneRunTwice",
       shared_runs(),
       "summary {s}/good.h5 {s}/good.h5",
       {"good.h5", "/parameters system.seed: 3", "the same run twice"}},
      {"SummaryOfACopyOfARun",
       copy_of(good_h5(), "copy.h5"),
       "summary {s}/good.h5 {d}/copy.h5",
       {"copy.h5", "the same run twice"}},
      // ---- thicken summary of a LAMMPS log, over a window, against a reference
      {"SummaryNoInput", nothing(), "summary", {"summary", "no input"}},
      {"SummaryStressLogMissing",
       nothing(),
       "summary --stress-log {d}/log.lammps --rate 2",
       {"--stress-log", "log.lammps"}},
      {"SummaryStressLogWithoutRate",
       file("log.lammps", log_text()),
       "summary --stress-log {d}/log.lammps",
       {"--stress-log", "needs --rate"}},
      {"SummaryStressLogRateZero",
       file("log.lammps", log_text()),
       "summary --stress-log {d}/log.lammps --rate 0",
       {"--rate", "finite shear rate > 0, got 0"}},
      {"SummaryStressLogRateNan",
       file("log.lammps", log_text()),
       "summary --stress-log {d}/log.lammps --rate nan",
       {"--rate", "nan"}},
      {"SummaryStressLogUnfinished",
       file("log.lammps", log_text("Step Time v_sxz", "")),
       "summary --stress-log {d}/log.lammps --rate 2",
       {"log.lammps", "did not finish"}},
      {"SummaryStressLogKeepsNoRow",
       file("log.lammps", log_text()),
       "summary --stress-log {d}/log.lammps --rate 2 --strain-min 5",
       {"log.lammps", "--strain-min 5 keeps no row", "strain 0 to 0.4"}},
      {"SummaryStressLogWindowKeepsNoRow",
       file("log.lammps", log_text()),
       "summary --stress-log {d}/log.lammps --rate 2 --strain-min 0.25 --strain-max 0.3",
       {"log.lammps", "--strain-min 0.25 --strain-max 0.3 keeps no row"}},
      {"SummaryStressLogWithOutputs",
       [](const fs::path& d) {
         make_shared_runs();
         write_bytes(d / "log.lammps", log_text());
       },
       "summary {s}/good.h5 --stress-log {d}/log.lammps --rate 2",
       {"--stress-log", "a log alone"}},
      {"SummaryRateWithoutStressLog",
       shared_runs(),
       "summary {s}/good.h5 --rate 2",
       {"--rate", "only with --stress-log"}},
      {"SummaryStrainMinInf", shared_runs(), "summary {s}/good.h5 --strain-min inf", {"--strain-min", "finite"}},
      {"SummaryStrainMaxNotAboveMin",
       shared_runs(),
       "summary {s}/good.h5 --strain-min 0.02 --strain-max 0.01",
       {"--strain-max 0.01", "above --strain-min 0.02"}},
      {"SummaryWindowKeepsNoSample",
       shared_runs(),
       "summary {s}/good.h5 --strain-min 5",
       {"good.h5", "keeps no sample", "have strain"}},
      {"SummaryReferenceWithoutTrajectory",
       shared_runs(),
       "summary {s}/good.h5 --reference {s}/notraj.h5",
       {"notraj.h5", "no trajectory"}},
      {"SummaryReferenceFrameOutOfRange",
       shared_runs(),
       "summary {s}/good.h5 --reference {s}/good.h5 --frame 5",
       {"--frame 5", "the trajectory has"}},
      {"SummaryFrameWithoutReference",
       shared_runs(),
       "summary {s}/good.h5 --frame 0",
       {"--frame", "only with --reference"}},
      {"SummaryReferenceOfALog",
       file("log.lammps", log_text()),
       "summary --stress-log {d}/log.lammps --rate 2 --reference {d}/log.lammps",
       {"--reference", "not a LAMMPS log"}},
      // ---- thicken export
      {"ExportOvitoPrefixEmpty", shared_runs(), "export ovito {s}/good.h5 -o ''", {"-o ''", "must end in a file name"}},
      {"ExportOvitoPrefixIsAFolder",
       shared_runs(),
       "export ovito {s}/good.h5 -o {d}/",
       {"-o", "must end in a file name"}},
      {"ExportOvitoOutputIsTheInput",
       copy_of(good_h5(), "run.h5.dump"),
       "export ovito {d}/run.h5.dump -o {d}/run.h5",
       {"-o", "run.h5.dump", "is also an input"}},
      {"ExportOvitoSlabWidthInf",
       shared_runs(),
       "export ovito {s}/good.h5 --slab-width inf -o {d}/f",
       {"--slab-width inf", "finite number > 0"}},
      {"ExportLammpsFolderEmpty", scene({}), "export lammps {d}/scene.toml -o ''", {"-o", "empty folder name"}},
      {"ExportLammpsFolderIsAFile",
       files({{"scene.toml", scene_text()}, {"afile", "x"}}),
       "export lammps {d}/scene.toml -o {d}/afile",
       {"afile", "cannot create the folder"}},
      // ---- thicken pack
      {"PackSeedNegative",
       nothing(),
       "pack --N 100 --seed -1 -o {d}/out.data",
       {"--seed", "must be a whole number >= 0, got '-1'"}},
      {"PackOutputIsADevice", nothing(), "pack --N 100 -o /dev/null", {"-o /dev/null", "is not a regular file"}},
      {"PackPhiNan", nothing(), "pack --N 100 --phi nan -o {d}/out.data", {"--phi", "got nan"}},
      {"PackPhiAboveRandomClosePacking", nothing(), "pack --N 100 --phi 0.7 -o {d}/out.data", {"--phi", "got 0.7"}},
      {"PackNZero", nothing(), "pack --N 0 -o {d}/out.data", {"--N", "got 0"}},
      {"PackNHuge", nothing(), "pack --N 1000000000000 -o {d}/out.data", {"--N", "1000000000000"}},
      {"PackNWord", nothing(), "pack --N many -o {d}/out.data", {"--N", "many"}},
      {"PackOutputFolderMissing", nothing(), "pack --N 100 -o {d}/nodir/out.data", {"-o", "nodir", "does not exist"}},
      // ---- thicken plot
      {"PlotFolderMissing", nothing(), "plot {d}/nodir", {"folder", "nodir"}},
      {"PlotNotASweepFolder", nothing(), "plot {d}", {"summary.h5", "not a sweep folder"}},
      // One line, not argparse's usage text; -o '' is no folder.
      {"PlotUnknownOption",
       nothing(),
       "plot {d} --frobnicate",
       {"thicken plot:", "unrecognized arguments: --frobnicate"}},
      {"PlotKNotANumber", nothing(), "plot {d} --k nan", {"thicken plot:", "--k", "invalid int value"}},
      {"PlotOutputEmpty", nothing(), "plot {d} -o ''", {"thicken plot: -o ''", "empty folder name"}},
  };
}

// Every file in a folder (recursively) with its bytes.
std::map<std::string, std::string> snapshot(const fs::path& d) {
  std::map<std::string, std::string> m;
  for (const auto& e : fs::recursive_directory_iterator(d))
    m[fs::relative(e.path(), d).string()] = e.is_regular_file() ? read_bytes(e.path()) : std::string("<folder>");
  return m;
}

class BadInput : public ::testing::TestWithParam<Case> {};

TEST_P(BadInput, ExitsWith2NamingTheKeyAndWritesNothing) {
  const Case& c = GetParam();
  const fs::path d = thicken::testing::scratch_path("thicken-test-bad-input", c.name);
  fs::remove_all(d);
  fs::create_directories(d);
  c.make(d);
  if (HasFailure()) return;
  const auto before = snapshot(d);
  const auto r = sh(expand(c.args, d));
  EXPECT_EQ(r.code, 2) << r.out;
  for (const auto& s : c.expect)
    EXPECT_NE(r.out.find(expand(s, d)), std::string::npos) << "'" << s << "' in:\n" << r.out;
  // One clear line: no HDF5 error stack, no CLI11 help text.
  EXPECT_EQ(r.out.find("HDF5-DIAG"), std::string::npos) << r.out;
  EXPECT_EQ(r.out.find("o_flags"), std::string::npos) << r.out;
  // One line of reasonable length, whatever the input echoed (a 1 MB key is clipped), and nothing
  // else (no usage text, no warning before it).
  EXPECT_LT(r.out.size(), 2048u) << r.out.substr(0, 4096);
  EXPECT_EQ(std::count(r.out.begin(), r.out.end(), '\n'), 1) << r.out.substr(0, 4096);
  EXPECT_EQ(snapshot(d), before) << "the case's folder changed: an output was created or overwritten";
}

INSTANTIATE_TEST_SUITE_P(Matrix, BadInput, ::testing::ValuesIn(cases()),
                         [](const ::testing::TestParamInfo<Case>& i) { return i.param.name; });

// Permissions do not bind root, so this one case needs an ordinary user.
TEST(BadInputPermissions, UnwritableOutputFolderIsRefusedAtStart) {
  if (::geteuid() == 0)
    GTEST_SKIP() << "running as root: a read-only folder is still writable (see FullDisk for a "
                    "read-only mount)";
  const fs::path d = thicken::testing::scratch_path("thicken-test-bad-input", "readonly");
  fs::create_directories(d / "ro");
  write_bytes(d / "scene.toml", scene_text());
  fs::permissions(d / "ro", fs::perms::owner_read | fs::perms::owner_exec);
  const auto r = sh("run " + (d / "scene.toml").string() + " -o " + (d / "ro/out.h5").string());
  fs::permissions(d / "ro", fs::perms::owner_all);
  EXPECT_EQ(r.code, 2) << r.out;
  EXPECT_NE(r.out.find("is not writable"), std::string::npos) << r.out;
  EXPECT_FALSE(fs::exists(d / "ro/out.h5"));
}

}  // namespace
