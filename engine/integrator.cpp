#include "engine/integrator.hpp"
#include "engine/parallel.hpp"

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

void VerletIntegrator::prepare(std::int64_t n, bool kinetic, int max_threads) {
  if (kinetic) partial_.assign((n + kChunk - 1) / kChunk, Stress{});
  thread_results_.assign(max_threads, ChunkResult{});  // no allocation after the first step
}

VerletIntegrator::ChunkResult VerletIntegrator::combined() const {
  ChunkResult out;
  for (const auto& r : thread_results_)
    out.max_d2 = std::max(out.max_d2, r.max_d2), out.finite = out.finite && r.finite;
  return out;
}

double VerletIntegrator::finish(Stress* kinetic) {
  const ChunkResult r = combined();
  finite_ = r.finite;
  if (kinetic)
    for (const auto& k : partial_)
      for (int c2 = 0; c2 < 6; ++c2) (*kinetic)[c2] += k[c2];
  return std::sqrt(r.max_d2);
}

void VerletIntegrator::advance_chunks(int t, Particles& p, const Box& box, std::uint64_t step, bool first, bool kinetic,
                                      std::int64_t ch_begin, std::int64_t ch_end) {
  const auto n = static_cast<std::int64_t>(p.size());
  const double hdt = 0.5 * ph_.dt;
  const double kick = first ? 0.0 : hdt / ph_.mass, kick_rot = first ? 0.0 : hdt / ph_.inertia;
  const double hkick = hdt / ph_.mass, hkick_rot = hdt / ph_.inertia;
  const double rate = ph_.rate, wflow = ph_.omega_flow_y(), m = ph_.mass;
  const double c = c_, cr = c_rot_, sg = sigma_, sgr = sigma_rot_;
  const bool thermal = ph_.thermal, gaussian = noise_.gaussian();
  const double z_top = std::nextafter(box.L[2], 0.0);
  Stress* partial = partial_.data();
  double max_d2 = 0.0;
  bool finite = true;
  const Box bx = box;  // a local copy: the vectoriser must see its fields as loop-invariant
  for (std::int64_t ch = ch_begin; ch < ch_end; ++ch) {
    const std::int64_t begin = ch * kChunk, end = std::min(n, (ch + 1) * kChunk);
    if (ch + 1 < ch_end) {  // the next chunk's lines, for writing: other threads' passes read them last step
      const std::int64_t next_end = std::min(n, (ch + 2) * kChunk);
      for (double* a : {p.x.data(), p.y.data(), p.z.data(), p.vx.data(), p.vy.data(), p.vz.data(), p.wx.data(),
                        p.wy.data(), p.wz.data()})
        for (std::int64_t k = end; k < next_end; k += 8) __builtin_prefetch(a + k, 1, 3);
    }
    const std::int32_t len = static_cast<std::int32_t>(end - begin);
    // The chunk's noise numbers first: one Philox call per particle, vectorised (uniform noise), or unit8
    // per particle (Gaussian), so that the update loop below has no branch and vectorises.
    alignas(64) double g[6][kChunk];
    if (thermal) {
      if (gaussian) {
        for (std::int32_t l = 0; l < len; ++l) {
          double u[8];
          noise_.unit8(step, static_cast<std::uint32_t>(p.tag[begin + l]), 0, u);
          for (int k = 0; k < 6; ++k) g[k][l] = u[k];
        }
      } else {
        std::uint64_t ctr[kChunk], w[2][kChunk];
        for (std::int32_t l = 0; l < len; ++l)
          ctr[l] = std::uint64_t(static_cast<std::uint32_t>(p.tag[begin + l])) << 32;
        noise_.words128_batch(step, ctr, len, w[0], w[1]);
        for (std::int32_t l = 0; l < len; ++l)  // vectorised
          for (int k = 0; k < 6; ++k) g[k][l] = ThermalNoise::uniform16(w[k / 4][l], k % 4);
      }
    }
    alignas(64) double ku[3][kChunk], d2[kChunk], check[kChunk];
    double* __restrict px = p.x.data() + begin, * __restrict py = p.y.data() + begin, * __restrict pz = p.z.data() + begin;
    double* __restrict pvx = p.vx.data() + begin, * __restrict pvy = p.vy.data() + begin, * __restrict pvz = p.vz.data() + begin;
    double* __restrict pwx = p.wx.data() + begin, * __restrict pwy = p.wy.data() + begin, * __restrict pwz = p.wz.data() + begin;
    double* __restrict pdx = p.dx.data() + begin, * __restrict pdy = p.dy.data() + begin, * __restrict pdz = p.dz.data() + begin;
    const double* __restrict fx = p.fx.data() + begin, * __restrict fy = p.fy.data() + begin, * __restrict fz = p.fz.data() + begin;
    const double* __restrict tx = p.tx.data() + begin, * __restrict ty = p.ty.data() + begin, * __restrict tz = p.tz.data() + begin;
#pragma GCC ivdep
    for (std::int32_t l = 0; l < len; ++l) {  // vectorised
      // B (closing the previous step)
      double vx = pvx[l] + kick * fx[l], vy = pvy[l] + kick * fy[l], vz = pvz[l] + kick * fz[l];
      double wx = pwx[l] + kick_rot * tx[l], wy = pwy[l] + kick_rot * ty[l], wz = pwz[l] + kick_rot * tz[l];
      ku[0][l] = vx - rate * pz[l], ku[1][l] = vy, ku[2][l] = vz;  // the full-step peculiar velocity
      // B (opening this step)
      vx += hkick * fx[l], vy += hkick * fy[l], vz += hkick * fz[l];
      wx += hkick_rot * tx[l], wy += hkick_rot * ty[l], wz += hkick_rot * tz[l];
      // A
      double x = px[l] + hdt * vx, y = py[l] + hdt * vy, z = pz[l] + hdt * vz;
      double dx = pdx[l] + hdt * (vx - rate * pz[l]), dy = pdy[l] + hdt * vy, dz = pdz[l] + hdt * vz;
      // O: exact relaxation of the peculiar velocity, with noise that keeps <m v'^2> = kT.
      const double uflow = rate * z;
      vx = uflow + c * (vx - uflow), vy = c * vy, vz = c * vz;
      wx = cr * wx, wy = wflow + cr * (wy - wflow), wz = cr * wz;
      if (thermal) {  // loop-invariant: the vectoriser versions the loop on it
        vx += sg * g[0][l], vy += sg * g[1][l], vz += sg * g[2][l];
        wx += sgr * g[3][l], wy += sgr * g[4][l], wz += sgr * g[5][l];
      }
      // A
      dx += hdt * (vx - rate * z), dy += hdt * vy, dz += hdt * vz;
      x += hdt * vx, y += hdt * vy, z += hdt * vz;
      bx.wrap_select(x, y, z, vx, z_top);
      px[l] = x, py[l] = y, pz[l] = z;
      pvx[l] = vx, pvy[l] = vy, pvz[l] = vz;
      pwx[l] = wx, pwy[l] = wy, pwz[l] = wz;
      pdx[l] = dx, pdy[l] = dy, pdz[l] = dz;
      d2[l] = dx * dx + dy * dy + dz * dz;
      check[l] = vx + vy + vz + wx + wy + wz;
    }
    // Reductions in particle order (the same sums as a scalar loop: bitwise independent of threads).
    for (std::int32_t l = 0; l < len; ++l) {
      max_d2 = std::max(max_d2, d2[l]);
      finite = finite && std::isfinite(check[l]);  // max() would hide a NaN
    }
    if (kinetic) {
      Stress& k = partial[ch];
      for (std::int32_t l = 0; l < len; ++l) {
        const double ux = ku[0][l], vy = ku[1][l], vz = ku[2][l];
        k[XX] += m * ux * ux, k[YY] += m * vy * vy, k[ZZ] += m * vz * vz;
        k[XY] += m * ux * vy, k[XZ] += m * ux * vz, k[YZ] += m * vy * vz;
      }
    }
  }
  thread_results_[t] = {max_d2, finite};
}

void VerletIntegrator::close_step(Particles& p) const {
  const double kick = 0.5 * ph_.dt / ph_.mass, kick_rot = 0.5 * ph_.dt / ph_.inertia;
  const auto n = static_cast<std::int64_t>(p.size());
#pragma omp parallel for if (n >= kParallelMinParticles)  // per particle: the same bits on any threads
  for (std::int64_t i = 0; i < n; ++i) {
    p.vx[i] += kick * p.fx[i], p.vy[i] += kick * p.fy[i], p.vz[i] += kick * p.fz[i];
    p.wx[i] += kick_rot * p.tx[i], p.wy[i] += kick_rot * p.ty[i], p.wz[i] += kick_rot * p.tz[i];
  }
}

void VerletIntegrator::kinetic_sum(const Particles& p, double rate, double mass, Stress& k) {
  for (std::size_t i = 0; i < p.size(); ++i) {
    const double ux = p.vx[i] - rate * p.z[i];
    k[XX] += mass * ux * ux, k[YY] += mass * p.vy[i] * p.vy[i], k[ZZ] += mass * p.vz[i] * p.vz[i];
    k[XY] += mass * ux * p.vy[i], k[XZ] += mass * ux * p.vz[i], k[YZ] += mass * p.vy[i] * p.vz[i];
  }
}

}  // namespace thicken
