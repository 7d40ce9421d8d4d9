#include "engine/pair_forces.hpp"
#include "engine/parallel.hpp"

#include <algorithm>
#include <cmath>

namespace thicken {

namespace {
constexpr std::int64_t kChunkRows = 64;  // fixed, so the stress sum order never depends on threads
}

template <bool Contact, bool Friction, bool Lub, bool LubNoise, bool Stress>
void PairForces::pass(Particles& p, const Box& box, PairList& list, std::uint64_t step, double spring_dt) {
  const auto n = static_cast<std::int64_t>(p.size());
  const std::int64_t nchunks = (n + kChunkRows - 1) / kChunkRows;
  chunks_.resize(nchunks);
  const Physics ph = phys_;
  const double a = ph.radius, inv_a = 1.0 / ph.radius;
  const double jump = box.velocity_jump();
  const double cut2 = ph.cutoff * ph.cutoff;
  const double noise_scale = LubNoise ? std::sqrt(2 * ph.kT / ph.dt) : 0.0;
  const double sqrt_c_shear = std::sqrt(ph.c_shear), sqrt_c_pump = std::sqrt(ph.c_pump);

  const double* __restrict x = p.x.data();
  const double* __restrict y = p.y.data();
  const double* __restrict z = p.z.data();
  const double* __restrict vx = p.vx.data();
  const double* __restrict vy = p.vy.data();
  const double* __restrict vz = p.vz.data();
  const double* __restrict wx = p.wx.data();
  const double* __restrict wy = p.wy.data();
  const double* __restrict wz = p.wz.data();
  const std::int32_t* row = list.row.data();
  const std::int32_t* col = list.col.data();

#pragma omp parallel for schedule(static) if (n >= kParallelMinParticles)
  for (std::int64_t c = 0; c < nchunks; ++c) {
    ChunkPartial part{};
    part.worst_i = part.worst_j = -1;
    part.finite = true;
    const std::int64_t i_end = std::min(n, (c + 1) * kChunkRows);
    for (std::int64_t i = c * kChunkRows; i < i_end; ++i) {
      double Fx = 0, Fy = 0, Fz = 0, Tx = 0, Ty = 0, Tz = 0;
      for (std::int32_t q = row[i]; q < row[i + 1]; ++q) {
        const std::int32_t j = col[q];
        double dx = x[j] - x[i], dy = y[j] - y[i], dz = z[j] - z[i];
        const int s = box.minimum_image(dx, dy, dz);
        const double r2 = dx * dx + dy * dy + dz * dz;
        double fx = 0, fy = 0, fz = 0;       // force on i
        double tjx = 0, tjy = 0, tjz = 0;    // torque on j (torque on i accumulates into T)
        if (r2 < cut2) {
          const double r = std::sqrt(r2), inv_r = 1.0 / r;
          const double nx = dx * inv_r, ny = dy * inv_r, nz = dz * inv_r;
          // Relative velocity of j's surface point with respect to i's, image jump included (§1, §4).
          const double dvx = vx[j] - vx[i] + s * jump, dvy = vy[j] - vy[i], dvz = vz[j] - vz[i];
          const double sx = wx[i] + wx[j], sy = wy[i] + wy[j], sz = wz[i] + wz[j];
          const double vn = dvx * nx + dvy * ny + dvz * nz;
          // du = dv - a (w_i + w_j) x n; its tangential part
          double utx = dvx - a * (sy * nz - sz * ny) - vn * nx;
          double uty = dvy - a * (sz * nx - sx * nz) - vn * ny;
          double utz = dvz - a * (sx * ny - sy * nx) - vn * nz;
          const double overlap = 2 * a - r;
          if constexpr (Contact) {
            if (overlap > 0) {
              const double fn = ph.kn * overlap;  // Hookean repulsion (§1.2)
              const double cx = -fn * nx, cy = -fn * ny, cz = -fn * nz;
              fx += cx, fy += cy, fz += cz;
              ++part.contacts;
              if (overlap > part.max_overlap) {
                part.max_overlap = overlap;
                part.worst_i = p.tag[i];
                part.worst_j = p.tag[j];
              }
              if constexpr (Stress) add_virial(part.virial.term[CONTACT], dx, dy, dz, cx, cy, cz);
              if constexpr (Friction) {
                // Cundall-Strack spring: increment, project onto the tangent plane, cap (§1.3).
                double hx = list.hx[q] + utx * spring_dt;
                double hy = list.hy[q] + uty * spring_dt;
                double hz = list.hz[q] + utz * spring_dt;
                const double hn = hx * nx + hy * ny + hz * nz;
                hx -= hn * nx, hy -= hn * ny, hz -= hn * nz;
                double ftx = ph.kt * hx, fty = ph.kt * hy, ftz = ph.kt * hz;
                const double ft2 = ftx * ftx + fty * fty + ftz * ftz;
                const double cap = ph.mu * fn;
                if (ft2 > cap * cap) {  // slip: the stored spring sits on the Coulomb cone
                  const double scale = cap / std::sqrt(ft2);
                  hx *= scale, hy *= scale, hz *= scale;
                  ftx *= scale, fty *= scale, ftz *= scale;
                }
                list.hx[q] = hx, list.hy[q] = hy, list.hz[q] = hz;
                fx += ftx, fy += fty, fz += ftz;
                const double tx = a * (ny * ftz - nz * fty), ty = a * (nz * ftx - nx * ftz),
                             tz = a * (nx * fty - ny * ftx);
                Tx += tx, Ty += ty, Tz += tz;
                tjx += tx, tjy += ty, tjz += tz;
                if constexpr (Stress) add_virial(part.virial.term[FRICTION], dx, dy, dz, ftx, fty, ftz);
              }
            } else if constexpr (Friction) {
              list.hx[q] = list.hy[q] = list.hz[q] = 0.0;  // springs die when the contact opens
            }
          }
          if constexpr (Lub) {
            // Regularised lubrication, coefficients at max(xi, 0) + delta (§1.1).
            const double xi = std::max(-overlap * inv_a, 0.0) + ph.lub_delta;
            const double X = 1.0 / xi;
            const double Lg = xi < 1.0 ? -std::log(xi) : 0.0;
            const double a_sq = ph.c_squeeze * X + (ph.squeeze_log ? ph.c_squeeze * 0.9 * Lg : 0.0);
            const double a_sh = ph.c_shear * Lg;
            const double a_pu = ph.c_pump * Lg;
            const double lfx = a_sq * vn * nx + a_sh * utx;
            const double lfy = a_sq * vn * ny + a_sh * uty;
            const double lfz = a_sq * vn * nz + a_sh * utz;
            fx += lfx, fy += lfy, fz += lfz;
            const double shx = a_sh * utx, shy = a_sh * uty, shz = a_sh * utz;
            double tx = a * (ny * shz - nz * shy), ty = a * (nz * shx - nx * shz), tz = a * (nx * shy - ny * shx);
            Tx += tx, Ty += ty, Tz += tz;
            tjx += tx, tjy += ty, tjz += tz;
            if (a_pu != 0.0) {  // pump torque -c_p (I - nn)(w_i - w_j) on i, the opposite on j
              const double ox = wx[i] - wx[j], oy = wy[i] - wy[j], oz = wz[i] - wz[j];
              const double on = ox * nx + oy * ny + oz * nz;
              const double px = a_pu * (ox - on * nx), py = a_pu * (oy - on * ny), pz = a_pu * (oz - on * nz);
              Tx -= px, Ty -= py, Tz -= pz;
              tjx += px, tjy += py, tjz += pz;
            }
            if constexpr (Stress) add_virial(part.virial.term[LUBRICATION], dx, dy, dz, lfx, lfy, lfz);
            if constexpr (LubNoise) {
              // Pairwise noise on the squeeze, shear and pump modes, obeying FDT mode by mode (§1.5):
              // amplitude sqrt(2 kT A / dt) per mode; tangential vectors are 3 numbers projected.
              double g[8];
              const std::uint32_t ti = static_cast<std::uint32_t>(p.tag[i]), tj = static_cast<std::uint32_t>(p.tag[j]);
              noise_.unit8(step, std::min(ti, tj), std::max(ti, tj), g);
              // The same physical noise whichever particle is i: the normal term flips with n by
              // itself, the tangential and pump vectors (built from g, not n) need the sign.
              const double sgn = ti < tj ? noise_scale : -noise_scale;
              const double sqrt_l = std::sqrt(Lg);
              const double bn = noise_scale * std::sqrt(a_sq) * g[0];
              const double bt = sgn * sqrt_c_shear * sqrt_l;
              const double gn = g[1] * nx + g[2] * ny + g[3] * nz;
              const double btx = bt * (g[1] - gn * nx), bty = bt * (g[2] - gn * ny), btz = bt * (g[3] - gn * nz);
              const double bx = bn * nx + btx, by = bn * ny + bty, bz = bn * nz + btz;
              fx += bx, fy += by, fz += bz;
              tx = a * (ny * btz - nz * bty), ty = a * (nz * btx - nx * btz), tz = a * (nx * bty - ny * btx);
              Tx += tx, Ty += ty, Tz += tz;
              tjx += tx, tjy += ty, tjz += tz;
              const double bp = sgn * sqrt_c_pump * sqrt_l;
              const double gp = g[4] * nx + g[5] * ny + g[6] * nz;
              const double qx = bp * (g[4] - gp * nx), qy = bp * (g[5] - gp * ny), qz = bp * (g[6] - gp * nz);
              Tx += qx, Ty += qy, Tz += qz;
              tjx -= qx, tjy -= qy, tjz -= qz;
              if constexpr (Stress) add_virial(part.virial.term[BROWNIAN], dx, dy, dz, bx, by, bz);
            }
          }
        } else if constexpr (Friction) {
          list.hx[q] = list.hy[q] = list.hz[q] = 0.0;
        }
        Fx += fx, Fy += fy, Fz += fz;
        list.fjx[q] = -fx, list.fjy[q] = -fy, list.fjz[q] = -fz;
        list.tjx[q] = tjx, list.tjy[q] = tjy, list.tjz[q] = tjz;
      }
      p.fx[i] = Fx, p.fy[i] = Fy, p.fz[i] = Fz;
      p.tx[i] = Tx, p.ty[i] = Ty, p.tz[i] = Tz;
      if (!std::isfinite(Fx + Fy + Fz + Tx + Ty + Tz)) part.finite = false;
    }
    chunks_[c] = part;
  }

  gather(p, list);
}


void PairForces::gather(Particles& p, const PairList& list) const {
  const auto n = static_cast<std::int64_t>(p.size());
  // What each particle received as the second member of its pairs, in ascending pair order.
  const std::int32_t* trow = list.trow.data();
  const std::int32_t* tpair = list.tpair.data();
#pragma omp parallel for schedule(static) if (n >= kParallelMinParticles)
  for (std::int64_t j = 0; j < n; ++j) {
    double Fx = 0, Fy = 0, Fz = 0, Tx = 0, Ty = 0, Tz = 0;
    for (std::int32_t k = trow[j]; k < trow[j + 1]; ++k) {
      const std::int32_t q = tpair[k];
      Fx += list.fjx[q], Fy += list.fjy[q], Fz += list.fjz[q];
      Tx += list.tjx[q], Ty += list.tjy[q], Tz += list.tjz[q];
    }
    p.fx[j] += Fx, p.fy[j] += Fy, p.fz[j] += Fz;
    p.tx[j] += Tx, p.ty[j] += Ty, p.tz[j] += Tz;
  }
}

PairForceResult PairForces::compute(Particles& p, const Box& box, PairList& list, std::uint64_t step,
                                    double spring_dt, bool want_stress, bool noise) {
  const bool c = phys_.contact, f = phys_.friction, l = phys_.lubrication, ln = phys_.lubrication_noise && noise;
  // Five flags -> 32 instantiations, selected by a switch on the bit pattern.
  const int code = (c ? 16 : 0) | (f ? 8 : 0) | (l ? 4 : 0) | (ln ? 2 : 0) | (want_stress ? 1 : 0);
  switch (code) {
#define THICKEN_CASE(k)                                                                                \
  case k:                                                                                              \
    pass<bool((k) & 16), bool((k) & 8), bool((k) & 4), bool((k) & 2), bool((k) & 1)>(p, box, list, step, \
                                                                                      spring_dt);      \
    break;
    THICKEN_CASE(0) THICKEN_CASE(1) THICKEN_CASE(2) THICKEN_CASE(3) THICKEN_CASE(4) THICKEN_CASE(5)
    THICKEN_CASE(6) THICKEN_CASE(7) THICKEN_CASE(8) THICKEN_CASE(9) THICKEN_CASE(10) THICKEN_CASE(11)
    THICKEN_CASE(12) THICKEN_CASE(13) THICKEN_CASE(14) THICKEN_CASE(15) THICKEN_CASE(16) THICKEN_CASE(17)
    THICKEN_CASE(18) THICKEN_CASE(19) THICKEN_CASE(20) THICKEN_CASE(21) THICKEN_CASE(22) THICKEN_CASE(23)
    THICKEN_CASE(24) THICKEN_CASE(25) THICKEN_CASE(26) THICKEN_CASE(27) THICKEN_CASE(28) THICKEN_CASE(29)
    THICKEN_CASE(30) THICKEN_CASE(31)
#undef THICKEN_CASE
  }
  PairForceResult out;
  for (const auto& ch : chunks_) {  // fixed chunk order: the same sum with any thread count
    out.virial.add(ch.virial);
    out.contacts += ch.contacts;
    out.finite = out.finite && ch.finite;
    if (ch.max_overlap > out.max_overlap) {
      out.max_overlap = ch.max_overlap;
      out.worst_i = ch.worst_i;
      out.worst_j = ch.worst_j;
    }
  }
  return out;
}

}  // namespace thicken
