// The sweep table's R_k_n_eff (io/sweep_summary.hpp): the run's /analysis/k<K> R_n_eff where it has
// one, else (the output of a thicken before it) from its snapshot series as the run summary would.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <random>

#include <unistd.h>

#include "analysis/run_summary.hpp"
#include "io/h5.hpp"
#include "io/sweep_summary.hpp"

namespace thicken::io {
namespace {

double figure(const Figures& f, const std::string& name) {
  for (const auto& [c, v] : f)
    if (c == name) return v;
  return NAN;
}

TEST(SweepNeff, OlderOutputsGetRsIndependentSnapshotsFromTheirSeries) {
  const auto path =
      std::filesystem::temp_directory_path() / ("thicken-sweep-neff-" + std::to_string(::getpid()) + ".h5");
  std::mt19937_64 rng(9);
  std::normal_distribution<double> g;
  std::vector<double> strain, degree;
  std::vector<std::uint8_t> R;
  double z = 0;
  for (int i = 0; i < 400; ++i) {
    z = 0.8 * z + 0.6 * g(rng);
    strain.push_back(0.05 * i), degree.push_back(2 + z), R.push_back(z > 1.0);
  }
  {
    auto f = h5::File::create(path.string());
    f.group("summary");
    f.group("parameters");
    auto an = f.group("analysis");
    an.set_attr("strain_min", 2.0);
    an.create_dataset<double>("strain").append(strain);
    an.create_dataset<double>("mean_degree").append(degree);
    auto k4 = an.group("k4");
    k4.create_dataset<std::uint8_t>("percolating").append(R);
    k4.set_attr("R_mean", 0.2);
    f.close();
  }
  const double older = figure(read_run_figures(h5::File::open(path.string())), "R_4_n_eff");
  // what the run summary would have written: the same series past strain 2
  std::vector<double> x, ref;
  for (std::size_t i = 0; i < strain.size(); ++i)
    if (strain[i] > 2.0) x.push_back(R[i]), ref.push_back(degree[i]);
  const auto reference = analysis::autocorrelation_time(ref);
  const double expected = analysis::independent_samples(
      analysis::autocorrelation_time(x, analysis::kSokalWindow, reference.window), reference);
  EXPECT_GT(older, 0);
  EXPECT_DOUBLE_EQ(older, expected);
  {
    auto f = h5::File::open_rw(path.string());
    f.open_group("analysis/k4").set_attr("R_n_eff", 42.0);
    f.close();
  }
  EXPECT_EQ(figure(read_run_figures(h5::File::open(path.string())), "R_4_n_eff"), 42.0);  // the run's own
  std::filesystem::remove(path);
}

}  // namespace
}  // namespace thicken::io
