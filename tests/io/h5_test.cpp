// The HDF5 layer: append and read back, attributes, errors naming file and dataset, and files that
// stay readable while (and after) a writer has them open.
#include "io/h5.hpp"

#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <numeric>

#include "engine/errors.hpp"

namespace fs = std::filesystem;
using thicken::InputError;
namespace h5 = thicken::io::h5;

namespace {

class H5Test : public ::testing::Test {
 protected:
  fs::path dir;
  void SetUp() override {
    dir = fs::path(THICKEN_BINARY_DIR) / "test-scratch" / "h5" /
          ::testing::UnitTest::GetInstance()->current_test_info()->name();
    fs::remove_all(dir);
    fs::create_directories(dir);
  }
  void TearDown() override { fs::remove_all(dir); }
  std::string path(const std::string& name) const { return (dir / name).string(); }
};

// The message of the InputError (reading) or IoError (writing) that f throws.
std::string message_of(auto&& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  } catch (const thicken::IoError& e) {
    return e.what();
  }
  return "(no InputError or IoError)";
}

bool have_h5py() { return std::system("/usr/bin/python3 -c 'import h5py' >/dev/null 2>&1") == 0; }

}  // namespace

TEST_F(H5Test, AppendAcrossChunksAndReadBack) {
  const std::string p = path("a.h5");
  {
    auto f = h5::File::create(p);
    auto ts = f.group("timeseries");
    auto strain = ts.create_dataset<double>("strain", 0, 4);  // tiny chunks: appends cross them
    auto stress = ts.create_dataset<double>("stress", 6, 3);
    auto count = f.group("analysis/k4").create_dataset<std::int64_t>("n_kparticles");
    auto flags = f.group("analysis/k4").create_dataset<std::uint8_t>("percolating_axes", 3);
    for (int batch = 0; batch < 5; ++batch) {
      std::vector<double> s(3), sig(3 * 6);
      for (int i = 0; i < 3; ++i) s[i] = batch * 3 + i;
      std::iota(sig.begin(), sig.end(), batch * 18.0);
      strain.append(s);
      stress.append(sig);
      count.append({std::int64_t{batch}});
      flags.append({std::uint8_t(batch & 1), std::uint8_t(1), std::uint8_t(0)});
    }
    strain.append(15.0);
    h5::set_stress_components(stress);
    EXPECT_EQ(stress.rows(), 15u);
    EXPECT_EQ(stress.cols(), 6u);
    EXPECT_EQ(strain.rows(), 16u);
    EXPECT_EQ(strain.cols(), 0u);
  }
  const auto f = h5::File::open(p);
  const auto strain = f.read<double>("timeseries/strain");
  ASSERT_EQ(strain.size(), 16u);
  for (int i = 0; i < 16; ++i) EXPECT_EQ(strain[i], i);
  const auto stress = f.open_dataset("timeseries/stress");
  EXPECT_EQ(stress.dims(), (std::vector<std::uint64_t>{15, 6}));
  const auto sig = stress.read<double>();
  for (int i = 0; i < 90; ++i) EXPECT_EQ(sig[i], i);
  EXPECT_EQ(stress.attr_string("components"), "xx yy zz xy xz yz");
  EXPECT_EQ(f.read<std::int64_t>("analysis/k4/n_kparticles"), (std::vector<std::int64_t>{0, 1, 2, 3, 4}));
  const auto flags = f.read<std::uint8_t>("analysis/k4/percolating_axes");
  ASSERT_EQ(flags.size(), 15u);
  EXPECT_EQ(flags[3], 1);
  EXPECT_EQ(flags[4], 1);
  // HDF5 converts on read: integers come back as doubles too.
  EXPECT_EQ(f.read<double>("analysis/k4/n_kparticles").back(), 4.0);
  EXPECT_TRUE(f.exists("analysis/k4/n_kparticles"));
  EXPECT_FALSE(f.exists("analysis/k5/n_kparticles"));
  EXPECT_EQ(f.children(), (std::vector<std::string>{"analysis", "timeseries"}));
}

TEST_F(H5Test, Attributes) {
  const std::string p = path("attr.h5");
  {
    auto f = h5::File::create(p);
    auto g = f.group("parameters");
    g.set_attr("system.init", "pack");
    g.set_attr("flow.rate", 5.0);
    g.set_attr("system.N", std::int64_t{1688});
    g.set_attr("threads", 2);
    g.set_attr("window", std::vector<double>{1.5, 2.5});
    g.set_attr("flow.rate", 2.0);  // replaces
    g.set_attr("unicode", std::string("η_r ± σ"));
  }
  const auto g = h5::File::open(p).open_group("parameters");
  EXPECT_EQ(g.attr_string("system.init"), "pack");
  EXPECT_EQ(g.attr_double("flow.rate"), 2.0);
  EXPECT_EQ(g.attr_int64("system.N"), 1688);
  EXPECT_EQ(g.attr_double("system.N"), 1688.0);
  EXPECT_EQ(g.attr_int64("threads"), 2);
  EXPECT_EQ(g.attr_doubles("window"), (std::vector<double>{1.5, 2.5}));
  EXPECT_EQ(g.attr_string("unicode"), "η_r ± σ");
  EXPECT_TRUE(g.has_attr("threads"));
  EXPECT_FALSE(g.has_attr("nope"));
  EXPECT_EQ(g.attr_names().size(), 6u);
  const std::string m = message_of([&] { g.attr_string("nope"); });
  EXPECT_NE(m.find("attr.h5: /parameters: no attribute 'nope'"), std::string::npos) << m;
  EXPECT_NE(message_of([&] { g.attr_double("system.init"); }).find("is not a number"), std::string::npos);
}

TEST_F(H5Test, ErrorsNameFileAndDataset) {
  std::string m = message_of([&] { h5::File::open(path("missing.h5")); });
  EXPECT_NE(m.find("missing.h5: HDF5 file not found"), std::string::npos) << m;

  std::ofstream(path("text.h5")) << "this is not HDF5\n";
  m = message_of([&] { h5::File::open(path("text.h5")); });
  EXPECT_NE(m.find("text.h5: not a readable HDF5 file"), std::string::npos) << m;

  {
    auto f = h5::File::create(path("e.h5"));
    auto d = f.group("timeseries").create_dataset<double>("stress", 6);
    m = message_of([&] { d.append(std::vector<double>{1, 2, 3}); });
    EXPECT_NE(m.find("e.h5: /timeseries/stress: 3 values are not whole rows of 6"), std::string::npos) << m;
    m = message_of([&] { d.append(std::vector<std::int64_t>(6)); });
    EXPECT_NE(m.find("/timeseries/stress: appending int64 values to a double dataset"), std::string::npos) << m;
    m = message_of([&] { f.group("timeseries").create_dataset<double>("stress"); });
    EXPECT_NE(m.find("e.h5: /timeseries/stress: cannot create dataset"), std::string::npos) << m;
  }
  const auto f = h5::File::open(path("e.h5"));
  m = message_of([&] { f.open_dataset("timeseries/eta_r"); });
  EXPECT_NE(m.find("e.h5: /timeseries/eta_r: no dataset here"), std::string::npos) << m;
  m = message_of([&] { f.open_group("spectrum"); });
  EXPECT_NE(m.find("e.h5: /spectrum: no group here"), std::string::npos) << m;
}

TEST_F(H5Test, TruncatedFileIsAnInputError) {
  const std::string p = path("full.h5");
  {
    auto f = h5::File::create(p);
    auto d = f.group("timeseries").create_dataset<double>("strain");
    d.append(std::vector<double>(50000, 1.0));
  }
  const auto size = fs::file_size(p);
  std::ifstream in(p, std::ios::binary);
  std::string bytes(size / 2, '\0');
  in.read(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  std::ofstream(path("half.h5"), std::ios::binary) << bytes;
  const std::string m = message_of([&] {
    const auto f = h5::File::open(path("half.h5"));
    f.read<double>("timeseries/strain");
  });
  EXPECT_NE(m.find("half.h5"), std::string::npos) << m;
}

TEST_F(H5Test, ReadableWhileOpenAfterFlush) {
  const std::string p = path("live.h5");
  auto f = h5::File::create(p);
  auto d = f.group("timeseries").create_dataset<double>("strain");
  d.append(std::vector<double>{0.01, 0.02, 0.03});
  f.flush();
  // Another process, with HDF5's default file locking, while we still hold the file open.
  if (have_h5py()) {
    const std::string cmd = "/usr/bin/python3 -c \"import h5py,sys; f=h5py.File('" + p +
                            "','r'); v=f['timeseries/strain'][:]; sys.exit(0 if list(v)==[0.01,0.02,0.03] else 1)\"";
    EXPECT_EQ(std::system(cmd.c_str()), 0) << cmd;
  }
  EXPECT_EQ(std::system(("h5dump -d /timeseries/strain " + p + " >/dev/null 2>&1").c_str()), 0);
  d.append(0.04);
  f.flush();
  if (have_h5py()) {
    const std::string cmd = "/usr/bin/python3 -c \"import h5py,sys; f=h5py.File('" + p +
                            "','r'); sys.exit(0 if f['timeseries/strain'].shape==(4,) else 1)\"";
    EXPECT_EQ(std::system(cmd.c_str()), 0) << cmd;
  }
  // And from this process, through the reader side of the layer.
  EXPECT_EQ(h5::File::open(p).read<double>("timeseries/strain").size(), 4u);
}

TEST_F(H5Test, KilledWriterLeavesAReadableFile) {
  const std::string p = path("killed.h5");
  const pid_t pid = fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    auto f = h5::File::create(p);
    auto d = f.group("timeseries").create_dataset<double>("strain", 0, 8);
    auto s = f.group("timeseries").create_dataset<double>("stress", 6, 8);
    for (int i = 0; i < 100; ++i) {
      d.append(static_cast<double>(i));
      s.append(std::vector<double>(6, i));
    }
    f.flush();
    for (int i = 100; i < 137; ++i) d.append(static_cast<double>(i));  // not flushed
    raise(SIGKILL);
  }
  int status = 0;
  waitpid(pid, &status, 0);
  ASSERT_TRUE(WIFSIGNALED(status));
  const auto f = h5::File::open(p);
  const auto strain = f.read<double>("timeseries/strain");
  ASSERT_GE(strain.size(), 100u);
  for (std::size_t i = 0; i < 100; ++i) ASSERT_EQ(strain[i], static_cast<double>(i));
  EXPECT_EQ(f.open_dataset("timeseries/stress").rows(), 100u);
}

TEST_F(H5Test, WriteFailuresAreIoErrorsNotInputErrors) {
  // A file opened for reading cannot be written: that is exit code 1 (IoError), while reading a
  // bad file stays a bad-input error (exit code 2).
  {
    auto f = h5::File::create(path("ro.h5"));
    f.set_attr("x", 1.0);
  }
  auto f = h5::File::open(path("ro.h5"));
  EXPECT_THROW(f.set_attr("y", 2.0), thicken::IoError);
  EXPECT_THROW(f.group("g"), thicken::IoError);
  EXPECT_THROW(f.attr_double("missing"), thicken::InputError);
  EXPECT_DOUBLE_EQ(f.attr_double("x"), 1.0);
}
