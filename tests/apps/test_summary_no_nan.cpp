// What a user reads never holds a nan: a run whose samples all fall before run.strain_min, and a
// run without shear (eta_r = sigma_xz / (eta0 rate) is undefined at rate 0), both say so in words
// in the printed summary, and no attribute anywhere in their files is a nan; /analysis/k<K> has
// every summary attribute (counts of 0 when there is nothing to average).
#include <gtest/gtest.h>
#include <hdf5.h>
#include <sys/wait.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "io/h5.hpp"

#include "run_thicken.hpp"

namespace fs = std::filesystem;
using namespace thicken;

namespace {

using thicken::testing::Result;
using thicken::testing::sh;

fs::path tmp(const std::string& name) { return thicken::testing::scratch_path("thicken-test-summary", name); }

// 200 particles at phi 0.5, every term on, analysis every 0.02: about a second of running.
std::string tiny_scene() {
  const fs::path p = tmp("tiny.toml");
  std::ofstream(p) << "[system]\nN = 200\nphi = 0.5\nseed = 4\n[flow]\nrate = 5.0\n[contact]\nk0 = 1e5\n"
                   << "[thermal]\nlubrication_noise = true\n[run]\nstrain = 0.1\nstrain_min = 0.05\n"
                   << "[output]\nsample_every = 0.002\n[analysis]\nsample_every = 0.02\n";
  return p.string();
}

// Every floating-point attribute of every object in the file, as "path@name" -> values.
struct FloatAttrs {
  std::vector<std::pair<std::string, std::vector<double>>> all;
};

herr_t read_attr(hid_t loc, const char* name, const H5A_info_t*, void* data) {
  auto& out = *static_cast<std::pair<std::string, FloatAttrs*>*>(data);
  const hid_t a = H5Aopen(loc, name, H5P_DEFAULT);
  const hid_t t = H5Aget_type(a);
  if (H5Tget_class(t) == H5T_FLOAT) {
    const hid_t s = H5Aget_space(a);
    std::vector<double> v(static_cast<std::size_t>(H5Sget_simple_extent_npoints(s)));
    H5Aread(a, H5T_NATIVE_DOUBLE, v.data());
    out.second->all.emplace_back(out.first + "@" + name, std::move(v));
    H5Sclose(s);
  }
  H5Tclose(t);
  H5Aclose(a);
  return 0;
}

void collect(hid_t obj, const std::string& path, FloatAttrs& fa) {
  std::pair<std::string, FloatAttrs*> data{path, &fa};
  hsize_t idx = 0;
  H5Aiterate2(obj, H5_INDEX_NAME, H5_ITER_NATIVE, &idx, read_attr, &data);
  if (H5Iget_type(obj) != H5I_GROUP) return;
  hsize_t n = 0;
  H5Gget_num_objs(obj, &n);
  for (hsize_t i = 0; i < n; ++i) {
    char name[1024];
    H5Gget_objname_by_idx(obj, i, name, sizeof name);
    const hid_t child = H5Oopen(obj, name, H5P_DEFAULT);
    collect(child, path + "/" + name, fa);
    H5Oclose(child);
  }
}

// The attributes that are not finite, "path@name"; and how many float attributes were looked at.
std::vector<std::string> non_finite_attributes(const fs::path& file, std::size_t* checked) {
  const hid_t f = H5Fopen(file.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  EXPECT_GE(f, 0) << file;
  FloatAttrs fa;
  const hid_t root = H5Gopen2(f, "/", H5P_DEFAULT);
  collect(root, "", fa);
  H5Gclose(root);
  H5Fclose(f);
  std::vector<std::string> bad;
  for (const auto& [name, v] : fa.all)
    for (const double x : v)
      if (!std::isfinite(x)) bad.push_back(name);
  *checked = fa.all.size();
  return bad;
}

void expect_k_summary_attributes(const io::h5::File& f, bool some) {
  for (const char* k : {"analysis/k2", "analysis/k4", "analysis/k6"}) {
    const auto g = f.open_group(k);
    for (const char* q : {"R", "R_slab", "R_wrap", "P", "P_k", "S", "S_max", "n_kparticles"})
      for (const char* suffix : {"_mean", "_error", "_samples", "_block", "_n_eff", "_method"})
        EXPECT_TRUE(g.has_attr(std::string(q) + suffix)) << k << " " << q << suffix;
    if (some) {
      EXPECT_GT(g.attr_int64("R_samples"), 0) << k;
      EXPECT_GT(g.attr_double("R_n_eff"), 0) << k;  // R_k's independent snapshots, for fss
      EXPECT_LE(g.attr_double("R_n_eff"), double(g.attr_int64("R_samples"))) << k;
    } else {
      EXPECT_EQ(g.attr_int64("R_samples"), 0) << k;
    }
  }
}

// Neither the printed summary nor any of the file's (many) attributes holds a nan.
void expect_no_nan(const Result& r, const fs::path& out) {
  EXPECT_EQ(r.out.find("nan"), std::string::npos) << r.out;
  std::size_t checked = 0;
  const auto bad = non_finite_attributes(out, &checked);
  EXPECT_TRUE(bad.empty()) << bad.front();
  EXPECT_GT(checked, 50u);
}

}  // namespace

TEST(SummaryWithoutNan, NoSamplePastStrainMinSaysSo) {
  const fs::path out = tmp("before-strain-min.h5");
  const auto r = sh("run " + tiny_scene() + " --set run.strain_min=0.1 --quiet -o " + out.string());
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_NE(r.out.find("no sample with strain > run.strain_min = 0.1: no averages"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("no analysed snapshot with strain > 0.1"), std::string::npos) << r.out;
  expect_no_nan(r, out);
  auto f = io::h5::File::open(out.string());
  const auto sum = f.open_group("summary");
  for (const char* q : {"eta_r", "sigma_xz", "N1", "N2", "mean_contacts"}) {
    EXPECT_EQ(sum.attr_int64(std::string(q) + "_samples"), 0) << q;
    EXPECT_NE(sum.attr_string(std::string(q) + "_method").find("no sample with strain > run.strain_min"),
              std::string::npos)
        << q;
  }
  expect_k_summary_attributes(f, false);
  EXPECT_EQ(f.open_group("analysis").attr_int64("summary_samples"), 0);
  EXPECT_NE(f.open_group("analysis").attr_string("summary_status").find("no analysed snapshot"), std::string::npos);
}

TEST(SummaryWithoutNan, RateZeroAveragesOverTimeAndSaysEtaRIsUndefined) {
  // Without shear the strain-valued keys are times: 0.01 time units of 200 particles at k = 1e5.
  const fs::path out = tmp("rate0.h5");
  const auto r = sh("run " + tiny_scene() +
                    " --set flow.rate=0 --set contact.k=1e5 --set run.strain=0.01 --set run.strain_min=0.002"
                    " --set output.sample_every=0.0002 --set analysis.sample_every=0.001 --quiet -o " +
                    out.string());
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_NE(r.out.find("samples with time > 0.002"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("eta_r             undefined at rate 0"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("sigma_xz"), std::string::npos) << r.out;
  expect_no_nan(r, out);
  auto f = io::h5::File::open(out.string());
  const auto sum = f.open_group("summary");
  EXPECT_EQ(sum.attr_int64("eta_r_samples"), 0);
  EXPECT_NE(sum.attr_string("eta_r_method").find("undefined at rate 0"), std::string::npos);
  // the mean of the time series after t = 0.002 (about 40 samples; the sample interval is rounded to
  // whole steps)
  const auto n = sum.attr_int64("sigma_xz_samples");
  EXPECT_GT(n, 30);
  const auto time = f.read<double>("timeseries/time");
  const auto stress = f.read<double>("timeseries/stress");
  double s = 0;
  int m = 0;
  for (std::size_t i = 0; i < time.size(); ++i)
    if (time[i] > 0.002) s += stress[6 * i + 4], ++m;
  EXPECT_EQ(m, n);
  EXPECT_NEAR(sum.attr_double("sigma_xz_mean"), s / m, 1e-12 * (1 + std::abs(s / m)));
  EXPECT_GT(sum.attr_double("sigma_xz_error"), 0.0);
  EXPECT_EQ(sum.attr_string("averages_over"), "samples with time > strain_min");
  expect_k_summary_attributes(f, true);
}
