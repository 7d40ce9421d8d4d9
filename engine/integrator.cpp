#include "engine/integrator.hpp"
#include "engine/parallel.hpp"

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <vector>

namespace thicken {

namespace {
constexpr std::int64_t kChunk = kChunkRows;  // fixed chunks: kinetic sums in an order independent of threads
}

VerletIntegrator::VerletIntegrator(const Physics& phys, std::uint64_t seed)
    : ph_(phys), noise_(seed, NoiseConsumer::particle, phys.gaussian_noise) {
  c_ = std::exp(-ph_.zeta * ph_.dt / ph_.mass);
  c_rot_ = std::exp(-ph_.zeta_r * ph_.dt / ph_.inertia);
  sigma_ = ph_.thermal ? std::sqrt((1 - c_ * c_) * ph_.kT / ph_.mass) : 0.0;
  sigma_rot_ = ph_.thermal ? std::sqrt((1 - c_rot_ * c_rot_) * ph_.kT / ph_.inertia) : 0.0;
}

double VerletIntegrator::advance(Particles& p, const Box& box, std::uint64_t step, bool first, Stress* kinetic) {
  const auto n = static_cast<std::int64_t>(p.size());
  const double hdt = 0.5 * ph_.dt;
  const double kick = first ? 0.0 : hdt / ph_.mass, kick_rot = first ? 0.0 : hdt / ph_.inertia;
  const double hkick = hdt / ph_.mass, hkick_rot = hdt / ph_.inertia;
  const double rate = ph_.rate, wflow = ph_.omega_flow_y(), m = ph_.mass;
  const double c = c_, cr = c_rot_, sg = sigma_, sgr = sigma_rot_;
  const bool thermal = ph_.thermal, gaussian = noise_.gaussian();
  const std::int64_t nchunks = (n + kChunk - 1) / kChunk;
  if (kinetic) partial_.assign(nchunks, Stress{});
  Stress* partial = partial_.data();
  double max_d2 = 0.0;
  bool finite = true;

  const bool parallel = n >= kParallelMinParticles;
  const int nthreads = parallel ? omp_get_max_threads() : 1;
  split_.plan(nthreads, nchunks, [n](std::int64_t c) { return std::min(n, c * kChunk); });
#pragma omp parallel num_threads(nthreads) if (parallel) reduction(max : max_d2) reduction(&& : finite)
  {
  const int t = omp_get_thread_num(), nt = omp_get_num_threads();
  const double t_start = omp_get_wtime();
  const auto [ch_begin, ch_end] = split_.range(t, nt, nchunks);
  for (std::int64_t ch = ch_begin; ch < ch_end; ++ch) {
    const std::int64_t begin = ch * kChunk, end = std::min(n, (ch + 1) * kChunk);
    // The chunk's Philox words in one vectorised call (uniform noise); Gaussian noise draws per particle.
    std::uint64_t ctr[kChunk], w0[kChunk], w1[kChunk], w2[kChunk], w3[kChunk];
    if (thermal && !gaussian) {
      for (std::int64_t i = begin; i < end; ++i) ctr[i - begin] = std::uint64_t(static_cast<std::uint32_t>(p.tag[i])) << 32;
      noise_.words_batch(step, ctr, static_cast<std::int32_t>(end - begin), w0, w1, w2, w3);
    }
    for (std::int64_t i = begin; i < end; ++i) {
      // B (closing the previous step)
      double vx = p.vx[i] + kick * p.fx[i], vy = p.vy[i] + kick * p.fy[i], vz = p.vz[i] + kick * p.fz[i];
      double wx = p.wx[i] + kick_rot * p.tx[i], wy = p.wy[i] + kick_rot * p.ty[i], wz = p.wz[i] + kick_rot * p.tz[i];
      if (kinetic) {
        const double ux = vx - rate * p.z[i];
        Stress& k = partial[ch];
        k[XX] += m * ux * ux, k[YY] += m * vy * vy, k[ZZ] += m * vz * vz;
        k[XY] += m * ux * vy, k[XZ] += m * ux * vz, k[YZ] += m * vy * vz;
      }
      // B (opening this step)
      vx += hkick * p.fx[i], vy += hkick * p.fy[i], vz += hkick * p.fz[i];
      wx += hkick_rot * p.tx[i], wy += hkick_rot * p.ty[i], wz += hkick_rot * p.tz[i];
      // A
      double x = p.x[i] + hdt * vx, y = p.y[i] + hdt * vy, z = p.z[i] + hdt * vz;
      double dx = p.dx[i] + hdt * (vx - rate * p.z[i]), dy = p.dy[i] + hdt * vy, dz = p.dz[i] + hdt * vz;
      // O: exact relaxation of the peculiar velocity, with noise that keeps <m v'^2> = kT.
      const double uflow = rate * z;
      vx = uflow + c * (vx - uflow), vy = c * vy, vz = c * vz;
      wx = cr * wx, wy = wflow + cr * (wy - wflow), wz = cr * wz;
      if (thermal) {
        double g[8];
        if (gaussian) {
          noise_.unit8(step, static_cast<std::uint32_t>(p.tag[i]), 0, g);
        } else {  // unit8's numbers from the batched words
          const std::int64_t l = i - begin;
          for (int k = 0; k < 3; ++k) {
            const std::uint64_t w = k == 0 ? w0[l] : k == 1 ? w1[l] : w2[l];
            g[2 * k] = ThermalNoise::uniform_unit(static_cast<std::uint32_t>(w));
            g[2 * k + 1] = ThermalNoise::uniform_unit(static_cast<std::uint32_t>(w >> 32));
          }
        }
        vx += sg * g[0], vy += sg * g[1], vz += sg * g[2];
        wx += sgr * g[3], wy += sgr * g[4], wz += sgr * g[5];
      }
      // A
      dx += hdt * (vx - rate * z), dy += hdt * vy, dz += hdt * vz;
      x += hdt * vx, y += hdt * vy, z += hdt * vz;
      box.wrap(x, y, z, vx);
      p.x[i] = x, p.y[i] = y, p.z[i] = z;
      p.vx[i] = vx, p.vy[i] = vy, p.vz[i] = vz;
      p.wx[i] = wx, p.wy[i] = wy, p.wz[i] = wz;
      p.dx[i] = dx, p.dy[i] = dy, p.dz[i] = dz;
      max_d2 = std::max(max_d2, dx * dx + dy * dy + dz * dz);
      finite = finite && std::isfinite(vx + vy + vz + wx + wy + wz);  // max() would hide a NaN
    }
  }
  split_.done(t, nt, std::min(n, ch_end * kChunk) - std::min(n, ch_begin * kChunk), omp_get_wtime() - t_start);
  }
  split_.learn();
  finite_ = finite;
  if (kinetic) {
    for (const auto& k : partial_)
      for (int c2 = 0; c2 < 6; ++c2) (*kinetic)[c2] += k[c2];
  }
  return std::sqrt(max_d2);
}

void VerletIntegrator::kinetic_sum(const Particles& p, double rate, double mass, Stress& k) {
  for (std::size_t i = 0; i < p.size(); ++i) {
    const double ux = p.vx[i] - rate * p.z[i];
    k[XX] += mass * ux * ux, k[YY] += mass * p.vy[i] * p.vy[i], k[ZZ] += mass * p.vz[i] * p.vz[i];
    k[XY] += mass * ux * p.vy[i], k[XZ] += mass * ux * p.vz[i], k[YZ] += mass * p.vy[i] * p.vz[i];
  }
}

}  // namespace thicken
