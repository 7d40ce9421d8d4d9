#include "engine/pair_dissipation.hpp"

#include <omp.h>

#include <algorithm>

#include "engine/contact_law.hpp"
#include "engine/exact_pairs.hpp"
#include "engine/lubrication_law.hpp"
#include "engine/parallel.hpp"

namespace thicken {

PairDissipation::PairDissipation(const Physics& phys, std::uint64_t seed)
    : ph_(phys), noise_(seed, NoiseConsumer::pair_normal, phys.gaussian_noise) {}

void PairDissipation::apply(Particles& p, const Box& box_in, const PairList& list, std::uint64_t step,
                            StressByTerm* virial) {
  const std::size_t n = p.size();
  if (coloured_builds_ != list.builds || coloured_pairs_ != list.pairs()) {  // a new list: new colours
    colours_ = colour_pairs(n, list);
    coloured_builds_ = list.builds, coloured_pairs_ = list.pairs();
    block_start_.assign(colours_.colours() + 1, 0);
    for (std::size_t c = 0; c < colours_.colours(); ++c)
      block_start_[c + 1] = block_start_[c] + (colours_.start[c + 1] - colours_.start[c] + kBlock - 1) / kBlock;
  }
  if (virial) partial_.assign(block_start_.back(), StressByTerm{});
  const Box box = box_in;
  const LubricationLaw lub_law(ph_);
  const ExactPairRule exact_rule(ph_);
  const ContactLaw contact_law(ph_);
  const double a = ph_.radius, mu = ph_.mass / 2, inv_m = 1.0 / ph_.mass, dt = ph_.dt, inv_dt = 1.0 / ph_.dt;
  const double jump = box.velocity_jump();
  const bool lubrication = ph_.lubrication, noisy = ph_.lubrication_noise;  // the noise the explicit pass gives
  const double kT = noisy ? ph_.kT : 0.0;
  const double *x = p.x.data(), *y = p.y.data(), *z = p.z.data();
  double *vx = p.vx.data(), *vy = p.vy.data(), *vz = p.vz.data();
  const std::int32_t* tag = p.tag.data();
  const std::int32_t *row = list.pair_row.data(), *col = list.col.data();
  const std::int32_t* order = colours_.order.data();
  const std::size_t ncolours = colours_.colours();
  const bool parallel = static_cast<std::int64_t>(n) >= kParallelMinParticles;
  // Colour after colour (the worksharing loop's barrier between them); within a colour no two pairs
  // share a particle, so its blocks may run anywhere in any order.
#pragma omp parallel num_threads(parallel ? omp_get_max_threads() : 1) if (parallel)
  for (std::size_t c = 0; c < ncolours; ++c) {
    const std::int32_t b0 = block_start_[c], blocks = block_start_[c + 1] - b0;
    const std::int32_t first = colours_.start[c], last = colours_.start[c + 1];
#pragma omp for schedule(static)
    for (std::int32_t b = 0; b < blocks; ++b) {
      StressByTerm* s = virial ? &partial_[b0 + b] : nullptr;
      const std::int32_t k_end = std::min(last, first + (b + 1) * kBlock);
      for (std::int32_t k = first + b * kBlock; k < k_end; ++k) {
        const std::int32_t q = order[k], i = row[q], j = col[q];
        double dx = x[j] - x[i], dy = y[j] - y[i], dz = z[j] - z[i];
        const double shift = box.minimum_image_select(dx, dy, dz);
        const double r2 = dx * dx + dy * dy + dz * dz, r = std::sqrt(r2), overlap = 2 * a - r;
        const double squeeze = lubrication ? lub_law.resistance(r2, overlap).squeeze : 0.0;
        const double dashpot = contact_law.dashpot(overlap);
        if (!exact_rule.takes(squeeze, overlap)) continue;  // the force pass has its squeeze
        const double resistance = squeeze + dashpot;
        const double nx = dx / r, ny = dy / r, nz = dz / r;
        const double vn = (vx[j] - vx[i] + shift * jump) * nx + (vy[j] - vy[i]) * ny + (vz[j] - vz[i]) * nz;
        double xi = 0.0;
        if (noisy) {  // counter (step, lower tag, higher tag): the same number whichever is i
          double g[8];
          const auto ti = static_cast<std::uint32_t>(tag[i]), tj = static_cast<std::uint32_t>(tag[j]);
          noise_.unit8(step, std::min(ti, tj), std::max(ti, tj), g);
          xi = g[0];
        }
        const NormalImpulse J = normal_ou_impulse(resistance * dt / mu, vn, mu, kT, xi);
        const double dv = (J.damping + J.noise) * inv_m;
        vx[i] -= dv * nx, vy[i] -= dv * ny, vz[i] -= dv * nz;
        vx[j] += dv * nx, vy[j] += dv * ny, vz[j] += dv * nz;
        if (s) {  // the mean force on i over the sub-step, -J n / dt, by term
          const double fd = -J.damping * inv_dt, fb = -J.noise * inv_dt;
          const double fl = fd * (squeeze / resistance), fc = fd * (dashpot / resistance);
          add_virial(s->term[LUBRICATION], dx, dy, dz, fl * nx, fl * ny, fl * nz);
          add_virial(s->term[CONTACT], dx, dy, dz, fc * nx, fc * ny, fc * nz);
          add_virial(s->term[BROWNIAN], dx, dy, dz, fb * nx, fb * ny, fb * nz);
        }
      }
    }
  }
  if (virial)
    for (const StressByTerm& s : partial_) virial->add(s);  // block order: the same sum for any threads
}

}  // namespace thicken
