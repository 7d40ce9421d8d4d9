#include "io/run_output.hpp"

#include <unistd.h>

#include "engine/physics.hpp"
#include "io/scene.hpp"
#include "io/version.hpp"

namespace thicken::io {

RunOutput::RunOutput(const std::string& path, const Scene& scene, const std::array<bool, NTERMS>& terms, int threads)
    : RunOutput(h5::File::create(path), scene, terms, threads) {}

RunOutput::RunOutput(h5::File file, const Scene& scene, const std::array<bool, NTERMS>& terms, int threads)
    : file_(std::move(file)), terms_(terms), last_flush_(std::chrono::steady_clock::now()) {
  auto params = file_.group("parameters");
  for (const auto& [key, value] : scene_flat(scene)) params.set_attr(key, value);
  params.set_attr("scene_toml", scene_to_toml(scene));
  std::string warnings;
  for (const auto& w : scene_warnings(scene)) warnings += (warnings.empty() ? "" : "\n") + w;
  params.set_attr("warnings", warnings.empty() ? std::string("none") : warnings);
  params.set_attr("thicken_version", thicken_version());
  params.set_attr("git_revision", git_revision());
  params.set_attr("threads", threads);
  char host[256] = {0};
  gethostname(host, sizeof(host) - 1);
  params.set_attr("host", std::string(host));

  auto ts = file_.group("timeseries");
  strain_ = ts.dataset<double>("strain");
  time_ = ts.dataset<double>("time");
  dt_ = ts.dataset<double>("dt");
  stress_ = ts.dataset<double>("stress", 6);
  h5::set_stress_components(stress_);
  stress_.set_attr("definition", "virial, symmetrised: (1/V)[sum_pairs sym(r_ij F_i) - sum_i m v' v'] (model.md 3)");
  for (int t = 0; t < NTERMS; ++t) {
    if (!terms_[t]) continue;
    term_[t] = ts.dataset<double>(std::string("stress_") + kTermNames[t], 6);
    h5::set_stress_components(term_[t]);
  }
  eta_r_ = ts.dataset<double>("eta_r");
  eta_r_.set_attr("definition", kEtaRDefinition);
  max_overlap_ = ts.dataset<double>("max_overlap");
  mean_contacts_ = ts.dataset<double>("mean_contacts");
  has_rate_ = scene.flow.stress > 0;
  if (has_rate_) {
    rate_ = ts.dataset<double>("rate");
    rate_.set_attr("definition", "the shear rate over the sample, the response to flow.stress (docs/numerics.md)");
  }
  file_.flush();
}

void RunOutput::append(const TimeSample& s) {
  strain_.append(s.strain);
  time_.append(s.time);
  dt_.append(s.dt);
  const Stress total = s.stress.total();
  stress_.append(std::span<const double>(total.data(), 6));
  for (int t = 0; t < NTERMS; ++t)
    if (terms_[t]) term_[t].append(std::span<const double>(s.stress.term[t].data(), 6));
  eta_r_.append(s.eta_r);
  max_overlap_.append(s.max_overlap);
  mean_contacts_.append(s.mean_contacts);
  if (has_rate_) rate_.append(s.rate);
}

void RunOutput::flush(double min_interval) {
  const auto now = std::chrono::steady_clock::now();
  if (min_interval > 0 && std::chrono::duration<double>(now - last_flush_).count() < min_interval) return;
  file_.flush();
  last_flush_ = now;
}

h5::Group RunOutput::summary() { return file_.group("summary"); }

}  // namespace thicken::io
