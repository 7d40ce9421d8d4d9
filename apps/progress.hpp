#pragma once
// The progress line on stderr: one updating line on a terminal, plain periodic lines otherwise; as
// an observer of a run, updated every 256 steps.
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>

#include "run/run.hpp"

namespace thicken::app {

class Progress : public run::Observer {
 public:
  Progress(bool quiet, double every_s)
      : quiet_(quiet),
        tty_(isatty(2)),
        every_(tty_ ? every_s : std::max(every_s, 10.0)),
        start_(std::chrono::steady_clock::now()),
        last_(start_) {}

  double elapsed() const { return seconds_since(start_); }

  // Prints a line if `every` seconds passed since the last; fraction of the run done in [0, 1].
  // eta_r is the running average, not finite before the first sample past strain_min (or at rate
  // 0): then "-".
  void update(double strain, double rate, double eta_r, double steps_per_s, double fraction) {
    if (quiet_) return;
    if (seconds_since(last_) < every_) return;
    last_ = std::chrono::steady_clock::now();
    const double eta = fraction > 0 ? elapsed() * (1 - fraction) / fraction : 0.0;
    char avg[32] = "-";
    if (std::isfinite(eta_r)) std::snprintf(avg, sizeof avg, "%.5g", eta_r);
    std::fprintf(stderr, "%sstrain %.4g  rate %.4g  eta_r %s  steps/s %.4g  ETA %.0f s%s", tty_ ? "\r" : "", strain,
                 rate, avg, steps_per_s, eta, tty_ ? "   " : "\n");
    std::fflush(stderr);
  }
  void finish() {
    if (!quiet_ && tty_) std::fprintf(stderr, "\n");
  }

  void progressed(const run::Run& r, std::uint64_t k) override {
    if ((k & 255) != 0) return;
    const std::uint64_t start = r.first_step(), total = r.cadence().total;
    update(r.sim().strain(), r.sim().physics().rate, r.series().running_eta_r(),
           (k - start) / std::max(elapsed(), 1e-9), double(k - start) / std::max<std::uint64_t>(total - start, 1));
  }
  void finished() override { finish(); }

 private:
  static double seconds_since(std::chrono::steady_clock::time_point t) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
  }
  bool quiet_, tty_;
  double every_;
  std::chrono::steady_clock::time_point start_, last_;
};

}  // namespace thicken::app
