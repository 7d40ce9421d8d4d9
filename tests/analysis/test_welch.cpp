// Welch PSD (welch.hpp): a sine, white noise, and scipy.signal.welch on the same data.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <random>
#include <string>

#include "analysis/welch.hpp"

namespace thicken::analysis {
namespace {

// An on-bin sine of amplitude A: peak at its frequency, peak value A^2 M / (3 fs) for the periodic
// Hann window (sum w = M/2, sum w^2 = 3M/8), and total power A^2 / 2.
TEST(Welch, SinePeaksAtItsFrequencyWithItsPower) {
  const double fs = 20.0, A = 3.0;
  const int M = 256, k0 = 37;
  const double f0 = k0 * fs / M;
  std::vector<double> x(M * 20);
  for (std::size_t n = 0; n < x.size(); ++n) x[n] = A * std::sin(2 * std::numbers::pi * f0 * n / fs);
  WelchOptions o;
  o.segment = M;
  const Spectrum sp = welch(x, fs, o);
  ASSERT_EQ(sp.psd.size(), std::size_t(M / 2 + 1));
  EXPECT_EQ(sp.n_segments, 39);
  std::size_t kmax = 0;
  for (std::size_t k = 0; k < sp.psd.size(); ++k)
    if (sp.psd[k] > sp.psd[kmax]) kmax = k;
  EXPECT_DOUBLE_EQ(sp.frequency[kmax], f0);
  EXPECT_NEAR(sp.psd[kmax], A * A * M / (3 * fs), 1e-9 * A * A * M / fs);
  double total = 0;
  for (const double p : sp.psd) total += p * fs / M;
  EXPECT_NEAR(total, A * A / 2, 1e-9);

  // off-bin: the peak is the nearest bin and the integral is still the variance
  const double f1 = 41.3 * fs / M;
  for (std::size_t n = 0; n < x.size(); ++n) x[n] = A * std::sin(2 * std::numbers::pi * f1 * n / fs);
  const Spectrum s2 = welch(x, fs, o);
  kmax = 0;
  total = 0;
  for (std::size_t k = 0; k < s2.psd.size(); ++k) {
    if (s2.psd[k] > s2.psd[kmax]) kmax = k;
    total += s2.psd[k] * fs / M;
  }
  EXPECT_EQ(kmax, 41u);
  EXPECT_NEAR(total, A * A / 2, 0.01 * A * A / 2);
}

// Gaussian white noise of variance s2: flat at 2 s2 / fs. With K segments (50 % overlap, Hann) a
// bin's relative scatter is about sqrt(1.06 / K); the bin mean and every bin must sit inside it.
TEST(Welch, WhiteNoiseIsFlatAtTwoSigmaSquaredOverFs) {
  const double fs = 50.0, sigma = 1.7;
  const int M = 256;
  std::mt19937_64 rng(4242);
  std::normal_distribution<double> g(0.0, sigma);
  std::vector<double> x(1 << 18);
  for (auto& v : x) v = 5.0 + g(rng);  // a mean, which the per-segment detrend removes
  WelchOptions o;
  o.segment = M;
  const Spectrum sp = welch(x, fs, o);
  const double level = 2 * sigma * sigma / fs;
  const double rel = std::sqrt(1.06 / sp.n_segments);
  double mean = 0;
  int nb = 0;
  // Bin 1 is left out: removing the segment mean also removes the part of bin 1 that the Hann
  // window leaks from f = 0, so its expectation is 5/6 of the level (checked separately).
  EXPECT_NEAR(sp.psd[1] / level, 5.0 / 6.0, 5 * rel);
  for (int k = 2; k < M / 2; ++k) {
    EXPECT_NEAR(sp.psd[k] / level, 1.0, 5 * rel) << "bin " << k;
    mean += sp.psd[k] / level;
    ++nb;
  }
  mean /= nb;
  EXPECT_NEAR(mean, 1.0, 4 * rel / std::sqrt(nb));
}

TEST(Welch, RejectsBadInput) {
  const std::vector<double> x(100, 1.0);
  EXPECT_THROW(welch(x, 0.0), std::invalid_argument);
  EXPECT_THROW(welch(std::vector<double>(1, 1.0), 1.0), std::invalid_argument);
  WelchOptions o;
  o.segment = 64;
  o.overlap = 64;
  EXPECT_THROW(welch(x, 1.0, o), std::invalid_argument);
  o.segment = 1;
  o.overlap = -1;
  EXPECT_THROW(welch(x, 1.0, o), std::invalid_argument);
}

struct Case {
  int seg, overlap;
  std::size_t n;
};

// Runs scipy.signal.welch through Debian's interpreter on data written to a temporary file, once
// for all cases (starting Python with scipy costs a second). Returns one output block per case.
std::vector<std::string> run_scipy(const std::vector<double>& x, double fs, const std::vector<Case>& cases) {
  const auto dir = std::filesystem::temp_directory_path();
  const std::string stem = "thicken_welch_" + std::to_string(::getpid());
  const auto data = dir / (stem + ".txt");
  const auto script = dir / (stem + ".py");
  {
    std::ofstream f(data);
    char buf[40];
    for (const double v : x) {
      std::snprintf(buf, sizeof buf, "%.17g\n", v);
      f << buf;
    }
  }
  {
    std::ofstream f(script);
    char fsbuf[40];
    std::snprintf(fsbuf, sizeof fsbuf, "%.17g", fs);
    f << "import sys, numpy as np, scipy.signal as ss, warnings\n"
         "warnings.simplefilter('ignore')\n"
         "x = np.loadtxt(sys.argv[1])\n";
    for (const Case& c : cases) {
      f << "f, p = ss.welch(x[:" << c.n << "], fs=" << fsbuf << ", nperseg=" << c.seg
        << ", noverlap=" << (c.overlap < 0 ? std::string("None") : std::to_string(c.overlap))
        << ")\n"
           "for a, b in zip(f, p): print(repr(float(a)), repr(float(b)))\n"
           "print('end')\n";
    }
  }
  const std::string cmd = "/usr/bin/python3 " + script.string() + " " + data.string();
  std::vector<std::string> out(1);
  if (FILE* p = ::popen(cmd.c_str(), "r")) {
    char line[256];
    while (std::fgets(line, sizeof line, p)) {
      if (std::string(line) == "end\n")
        out.emplace_back();
      else
        out.back() += line;
    }
    ::pclose(p);
  }
  out.pop_back();
  std::filesystem::remove(data);
  std::filesystem::remove(script);
  return out;
}

TEST(Welch, EqualsScipy) {
  if (std::system("/usr/bin/python3 -c 'import scipy.signal' > /dev/null 2>&1") != 0)
    GTEST_SKIP() << "/usr/bin/python3 has no scipy (Debian package python3-scipy)";
  std::mt19937_64 rng(7);
  std::normal_distribution<double> g(0.0, 1.0);
  std::vector<double> x(5000);
  double ar = 0;
  for (std::size_t n = 0; n < x.size(); ++n) {  // coloured noise on a trend, sampled per strain
    ar = 0.9 * ar + g(rng);
    x[n] = 400.0 + 0.01 * n + 30.0 * ar;
  }
  const double fs = 20.0;
  // even and odd segments (Nyquist bin), explicit and zero overlap, a series shorter than a segment
  const std::vector<Case> cases = {{256, -1, 5000}, {255, -1, 5000}, {128, 100, 5000}, {512, -1, 300}, {64, 0, 4999}};
  const std::vector<std::string> outs = run_scipy(x, fs, cases);
  ASSERT_EQ(outs.size(), cases.size());
  for (std::size_t ci = 0; ci < cases.size(); ++ci) {
    const Case c = cases[ci];
    SCOPED_TRACE("segment " + std::to_string(c.seg) + " overlap " + std::to_string(c.overlap) + " n " +
                 std::to_string(c.n));
    const std::vector<double> xs(x.begin(), x.begin() + c.n);
    WelchOptions o;
    o.segment = c.seg;
    o.overlap = c.overlap;
    const Spectrum sp = welch(xs, fs, o);
    std::vector<double> f, p;
    double a, b;
    const char* s = outs[ci].c_str();
    int used = 0;
    while (std::sscanf(s, "%lf %lf%n", &a, &b, &used) == 2) {
      f.push_back(a);
      p.push_back(b);
      s += used;
    }
    ASSERT_EQ(f.size(), sp.psd.size()) << outs[ci].substr(0, 500);
    for (std::size_t k = 0; k < f.size(); ++k) {
      EXPECT_NEAR(sp.frequency[k], f[k], 1e-12 * fs);
      EXPECT_NEAR(sp.psd[k], p[k], 1e-10 * std::abs(p[k])) << "bin " << k;
    }
  }
}

}  // namespace
}  // namespace thicken::analysis
