#include "apps/run_command.hpp"

#include <fmt/format.h>
#include <omp.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "apps/block_average.hpp"
#include "apps/initial_state.hpp"
#include "apps/progress.hpp"
#include "engine/errors.hpp"
#include "engine/simulation.hpp"
#include "io/run_output.hpp"
#include "io/scene.hpp"

namespace thicken::app {

namespace {

// When things happen, in steps. Without shear, strain-valued keys are read as times.
struct Cadence {
  std::uint64_t total = 0, sample = 1;
  int stress = 1;
};

Cadence make_cadence(const Scene& s, const Physics& ph) {
  const double per_step = ph.rate > 0 ? ph.rate * ph.dt : ph.dt;
  Cadence c;
  c.total = static_cast<std::uint64_t>(std::ceil(s.run.strain / per_step - 1e-9));
  c.sample = std::max<std::uint64_t>(1, std::llround(s.output.sample_every / per_step));
  c.stress = std::max(1, s.output.stress_every);
  return c;
}

double eta_r_of(const Stress& s, const Physics& ph) {
  return ph.rate > 0 && ph.eta0 > 0 ? s[XZ] / (ph.eta0 * ph.rate) : NAN;
}

struct Series {
  std::vector<double> strain, eta_r, sxz, n1, n2, overlap, contacts;
};

void write_summary(io::RunOutput& out, const Series& ser, double strain_min, double wall, double psps,
                   std::uint64_t steps, const std::string& status, const Physics& ph, std::size_t n) {
  auto sum = out.summary();
  auto after = [&](const std::vector<double>& v) {
    std::vector<double> w;
    for (std::size_t i = 0; i < v.size(); ++i)
      if (ser.strain[i] > strain_min) w.push_back(v[i]);
    return w;
  };
  const std::string method = "block averaging (Flyvbjerg-Petersen), largest error over levels with >= 8 blocks";
  auto put = [&](const std::string& name, const std::vector<double>& v) {
    const BlockEstimate e = block_average(after(v));
    sum.set_attr(name + "_mean", e.mean);
    sum.set_attr(name + "_error", e.error);
    sum.set_attr(name + "_samples", e.n);
    sum.set_attr(name + "_block", e.block);
    sum.set_attr(name + "_method", method);
    return e;
  };
  put("eta_r", ser.eta_r);
  put("sigma_xz", ser.sxz);
  put("N1", ser.n1);
  put("N2", ser.n2);
  put("mean_contacts", ser.contacts);
  double max_ov = 0;
  for (double v : ser.overlap) max_ov = std::max(max_ov, v);
  sum.set_attr("max_overlap", max_ov);
  sum.set_attr("strain_min", strain_min);
  sum.set_attr("wall_s", wall);
  sum.set_attr("particle_steps_per_s", psps);
  sum.set_attr("steps", static_cast<std::int64_t>(steps));
  sum.set_attr("N", static_cast<std::int64_t>(n));
  sum.set_attr("dt", ph.dt);
  sum.set_attr("status", status);
  sum.set_attr("eta_r_definition", "sigma_xz / (eta0 rate); the solvent's 1 is not included");
}

}  // namespace

int run_command(const RunOptions& opt) {
  Scene scene = io::load_scene(opt.scene, opt.sets);
  if (!opt.output.empty()) scene.output.file = opt.output;
  if (opt.threads > 0) omp_set_num_threads(opt.threads);
  const InitialState init = make_initial_state(scene);
  Simulation sim(scene, init);
  const Physics& ph = sim.physics();
  const Cadence cad = make_cadence(scene, ph);
  const std::array<bool, NTERMS> terms = {ph.contact, ph.friction, ph.lubrication, ph.lubrication_noise, true};

  // Everything is validated: only now is the output file created (or overwritten).
  io::RunOutput out(scene.output.file, scene, terms, omp_get_max_threads());
  Progress progress(opt.quiet, scene.run.progress_every);
  const std::size_t n = sim.particles().size();
  if (!opt.quiet)
    std::fprintf(stderr, "thicken run %s -> %s: N %zu, L %.4g, rate %.4g, k %.4g, dt %.4g, %llu steps, %d threads\n",
                 opt.scene.c_str(), scene.output.file.c_str(), n, sim.box().L[0], ph.rate, ph.kn, ph.dt,
                 static_cast<unsigned long long>(cad.total), omp_get_max_threads());

  Series ser;
  StressByTerm acc;
  int acc_count = 0;
  double interval_overlap = 0;
  double eta_sum = 0;
  int eta_count = 0;
  std::string status = "completed";
  int code = 0;
  std::uint64_t done = 0;
  try {
    for (std::uint64_t k = 1; k <= cad.total; ++k) {
      const bool sample = k % cad.sample == 0;
      const bool want = sample || k % cad.stress == 0;
      sim.step(want, &acc);
      done = k;
      acc_count += want;
      interval_overlap = std::max(interval_overlap, sim.last_forces().max_overlap);
      if (sample) {
        io::TimeSample s;
        s.strain = sim.strain();
        s.time = sim.time();
        s.dt = ph.dt;
        s.stress = acc;
        s.stress.scale(1.0 / acc_count);
        const Stress total = s.stress.total();
        s.eta_r = eta_r_of(total, ph);
        s.max_overlap = interval_overlap;
        s.mean_contacts = 2.0 * sim.last_forces().contacts / n;
        out.append(s);
        out.flush(1.0);
        ser.strain.push_back(s.strain);
        ser.eta_r.push_back(s.eta_r);
        ser.sxz.push_back(total[XZ]);
        ser.n1.push_back(total[XX] - total[ZZ]);
        ser.n2.push_back(total[ZZ] - total[YY]);
        ser.overlap.push_back(s.max_overlap);
        ser.contacts.push_back(s.mean_contacts);
        if (s.strain > scene.run.strain_min || eta_count == 0) eta_sum += s.eta_r, ++eta_count;
        acc = StressByTerm{};
        acc_count = 0;
        interval_overlap = 0;
      }
      if ((k & 255) == 0)
        progress.update(sim.strain(), ph.rate, eta_count ? eta_sum / eta_count : NAN,
                        k / std::max(progress.elapsed(), 1e-9), double(k) / cad.total);
    }
  } catch (const NumericalError& e) {
    status = std::string("numerical failure: ") + e.what();
    code = 3;
  }
  progress.finish();
  const double wall = progress.elapsed();
  const double psps = double(done) * n / std::max(wall, 1e-9);
  write_summary(out, ser, scene.run.strain_min, wall, psps, done, status, ph, n);
  out.flush();

  if (code == 3) {
    std::fprintf(stderr, "thicken: %s\n", status.c_str());
    std::fprintf(stderr, "thicken: the output %s holds the %zu samples written before the failure\n",
                 scene.output.file.c_str(), ser.strain.size());
    return code;
  }
  std::vector<double> late;
  for (std::size_t i = 0; i < ser.eta_r.size(); ++i)
    if (ser.strain[i] > scene.run.strain_min) late.push_back(ser.eta_r[i]);
  const BlockEstimate e = block_average(late);
  double max_ov = 0, contacts = 0;
  for (double v : ser.overlap) max_ov = std::max(max_ov, v);
  if (!ser.contacts.empty()) contacts = block_average(ser.contacts).mean;
  std::printf("summary: %s\n", scene.output.file.c_str());
  std::printf("  eta_r            %.5g +- %.2g  (%lld samples with strain > %g, block %lld; solvent 1 not included)\n",
              e.mean, e.error, static_cast<long long>(e.n), scene.run.strain_min, static_cast<long long>(e.block));
  std::printf("  max overlap      %.4g d\n", max_ov);
  std::printf("  contacts/particle %.4g\n", contacts);
  std::printf("  wall time        %.3f s  (%llu steps, dt %.4g)\n", wall, static_cast<unsigned long long>(done), ph.dt);
  std::printf("  throughput       %.4g particle-steps/s  (%d threads)\n", psps, omp_get_max_threads());
  return 0;
}

}  // namespace thicken::app
