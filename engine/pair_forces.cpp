#include "engine/pair_forces.hpp"
#include "engine/parallel.hpp"

#include <omp.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstring>
#include <stdexcept>

#include "engine/contact_law.hpp"
#include "engine/exact_pairs.hpp"
#include "engine/friction_law.hpp"
#include "engine/lubrication_law.hpp"
#include "engine/pair_compact.hpp"
#include "engine/pair_noise.hpp"
#include "engine/repulsion_law.hpp"
#include "engine/row_expand.hpp"
#include "engine/vec3.hpp"

namespace thicken {

namespace {
constexpr int kLanes = 8;  // partial virial sums per chunk: one AVX-512 register of doubles
}  // namespace

template <bool Contact, bool Friction, bool Lub, bool LubNoise, bool Stress, bool Rep>
void PairForces::pass(Particles& p, const Box& box_in, PairList& list, std::uint64_t step, double spring_dt,
                      PassPrologue* prologue) {
  constexpr bool Noise = Lub && LubNoise;
  const auto n = static_cast<std::int64_t>(p.size());
  const std::int64_t nchunks = (n + kChunkRows - 1) / kChunkRows;
  chunks_.resize(nchunks);
  const Physics ph = phys_;
  const Box box = box_in;
  const double a = ph.radius;
  const double jump = box.velocity_jump();
  // The pair laws, evaluated per pair below (this loop does the geometry, the sums and the virials).
  const LubricationLaw lub_law(ph);
  const ContactLaw contact_law(ph);
  const FrictionLaw friction_law(ph);
  const PairNoiseLaw noise_law(ph);
  const RepulsionLaw rep_law(ph);
  const ExactPairRule exact_rule(ph);  // the squeeze of pairs the exact sub-step takes is not ours

  const double* __restrict x = p.x.data();
  const double* __restrict y = p.y.data();
  const double* __restrict z = p.z.data();
  const double* __restrict vx = p.vx.data();
  const double* __restrict vy = p.vy.data();
  const double* __restrict vz = p.vz.data();
  const double* __restrict wx = p.wx.data();
  const double* __restrict wy = p.wy.data();
  const double* __restrict wz = p.wz.data();
  const std::int32_t* __restrict tag = p.tag.data();
  const std::int32_t* __restrict row = list.row.data();
  const std::int32_t* __restrict col = list.col.data();
  double* __restrict hxs = list.hx.data();
  double* __restrict hys = list.hy.data();
  double* __restrict hzs = list.hz.data();
  double* __restrict given = list.given.data();

  // The most pairs any chunk holds: the size of every per-thread buffer.
  std::int32_t cap = 0;
  for (std::int64_t c = 0; c < nchunks; ++c)
    cap = std::max(cap, row[std::min(n, (c + 1) * kChunkRows)] - row[c * kChunkRows]);
  const bool parallel = n >= kParallelMinParticles;
  const int nthreads = parallel ? omp_get_max_threads() : 1;
  if (static_cast<int>(scratch_.size()) < nthreads) scratch_.resize(nthreads);
  // Contiguous chunk ranges whose pair counts follow the threads' measured speeds (work_split.hpp),
  // fixed before the region so that every thread reads the same boundaries.
  pass_split_.plan(nthreads, nchunks, [&](std::int64_t c) { return std::int64_t(row[std::min(n, c * kChunkRows)]); });
  pass_bounds_.assign(nthreads + 1, static_cast<std::int32_t>(n));
  int team = 1;                                   // threads the region really ran with
  prepare_gather(n, list.after_count, nthreads);  // the gather runs in the same region, after a barrier
  const std::int32_t* __restrict pair_row = list.pair_row.data();
  if (Noise && list.noise_key.size() != list.pairs())
    throw std::logic_error("pair noise on a pair list built without its noise keys (PairListBuilder(true))");
  const std::uint64_t* __restrict noise_key = list.noise_key.data();
  const std::uint8_t* __restrict noise_flip = list.noise_flip.data();
  const std::int32_t* __restrict giver_lo = list.giver_lo.data();
  const std::int32_t* __restrict after_lo = list.after_lo.data();
  const std::int32_t* __restrict after_slot = list.after_slot.data();
  double* __restrict pair_virial = nullptr;  // request_pair_virials: each pair's virial, by pair number
  if (Stress && want_pair_virials_) {
    pair_virials_.resize(6 * list.pairs());
    pair_virial = pair_virials_.data();
  }

  // firstprivate: locals of the outlined region, so the vectoriser sees loop-invariant pointers.
#pragma omp parallel num_threads(nthreads) if (parallel)                                                       \
    firstprivate(x, y, z, vx, vy, vz, wx, wy, wz, tag, row, col, hxs, hys, hzs, given, pair_row, noise_key,    \
                 noise_flip, giver_lo, after_lo, after_slot, box, a, jump, lub_law, contact_law, friction_law, \
                 noise_law, rep_law, exact_rule, n, ph, pair_virial)
  {
    const int t = omp_get_thread_num(), nt = omp_get_num_threads();
    Scratch& sc = scratch_[t];
    sc.reserve(cap);
    const Scratch::View b = sc.view();
    const auto [c_begin, c_end] = pass_split_.range(t, nt, nchunks);
    double prologue_s = 0.0;  // this thread's prologue time, without the wait at the barrier
    bool go = true;
    if (prologue) {
      const double t0 = omp_get_wtime();
      prologue->run(t, c_begin, c_end);
      prologue_s = omp_get_wtime() - t0;
      barrier_.arrive_and_wait(nt);
      go = prologue->go();
      if (t == 0) passed_ = go;
    }
    const std::int64_t c_stop = go ? c_end : c_begin;  // the same on every thread
    // This thread's rows start at row_lo: a particle whose first giver is one of them is summed here.
    const auto row_lo = static_cast<std::int32_t>(std::min(n, c_begin * kChunkRows));
    double* __restrict received = received_[t].data();
    double* __restrict after = after_[t].data();
    std::int32_t* __restrict pending = pending_[t].data();
    std::int32_t npending = 0;
    pass_bounds_[t] = row_lo;
    if (t == 0) team = nt;
    const double t_start = omp_get_wtime();
    for (std::int64_t c = c_begin; c < c_stop; ++c) {
      ChunkPartial part{};
      part.worst_i = part.worst_j = -1;
      part.finite = true;
      const std::int64_t i0 = c * kChunkRows, i1 = std::min(n, (c + 1) * kChunkRows);
      const std::int32_t q0 = row[i0], np = row[i1] - q0;
      const std::int32_t* __restrict ci = pair_row + q0;
      const std::int32_t* __restrict cj = col + q0;

      // The pair loop below runs over every listed pair: with a skin of a few per cent, picking out
      // the pairs inside the cutoff cost more than it saved. First each pair's i values, from its row.
      expand_rows<9>({x, y, z, vx, vy, vz, wx, wy, wz}, ci, np, n,
                     {b.xi, b.yi, b.zi, b.vix, b.viy, b.viz, b.wix, b.wiy, b.wiz});

      // The pair noise's random numbers (§1.5), before the pair loop which projects them: one Philox4x32
      // call per pair, batched and vectorised, for the uniform numbers; the Gaussian ones
      // (two calls) drawn per pair into g0 .. g6; the amplitude with the sign seen from i in sgn.
      const bool gaussian = noise_.gaussian();
      if constexpr (Noise) {
        // The counter word of a pair (lower tag << 32 | higher tag) and the sign seen from i, both
        // kept in the list since its build.
        const std::uint64_t* __restrict ctr = noise_key + q0;
        const std::uint8_t* __restrict flip = noise_flip + q0;
        for (std::int32_t m = 0; m < np; ++m) b.sgn[m] = noise_law.signed_scale(flip[m]);  // vectorised
        if (gaussian) {
          for (std::int32_t m = 0; m < np; ++m) {
            double g[8];
            noise_.unit8(step, static_cast<std::uint32_t>(ctr[m] >> 32), static_cast<std::uint32_t>(ctr[m]), g);
            b.g0[m] = g[0], b.g1[m] = g[1], b.g2[m] = g[2], b.g3[m] = g[3], b.g4[m] = g[4], b.g5[m] = g[5],
            b.g6[m] = g[6];
          }
        } else {
          noise_.words128_batch(step, ctr, np, b.w0, b.w1);
        }
      }

      // The pair loop (vectorised): geometry (minimum image, its shift s), normal, relative surface
      // velocity, the lubrication terms and their noise for every pair; per pair the force on i and
      // the torques on i and j. Instantiated once per source of the noise's unit-variance numbers
      // g0 .. g6 (get_g), so that each loop vectorises.
      const auto pair_loop = [&](auto get_g) __attribute__((always_inline)) {
#pragma GCC ivdep                                // the scratch arrays never overlap
        for (std::int32_t m = 0; m < np; ++m) {  // vectorised
          const std::int32_t j = cj[m];
          double dx = x[j] - b.xi[m], dy = y[j] - b.yi[m], dz = z[j] - b.zi[m];
          const double s = box.minimum_image_select(dx, dy, dz);
          const double r2 = dx * dx + dy * dy + dz * dz;
          if constexpr (Stress) b.dx[m] = dx, b.dy[m] = dy, b.dz[m] = dz;  // for the virials
          const double r = std::sqrt(r2), inv_r = 1.0 / r;
          const double vix = b.vix[m], viy = b.viy[m], viz = b.viz[m], wix = b.wix[m], wiy = b.wiy[m], wiz = b.wiz[m];
          const double nx = dx * inv_r, ny = dy * inv_r, nz = dz * inv_r;
          // Relative velocity of j's surface point with respect to i's, image jump included (§1, §4).
          const double dvx = vx[j] - vix + s * jump, dvy = vy[j] - viy, dvz = vz[j] - viz;
          const double sx = wix + wx[j], sy = wiy + wy[j], sz = wiz + wz[j];
          const double vn = dvx * nx + dvy * ny + dvz * nz;
          // du = dv - a (w_i + w_j) x n; its tangential part
          const double utx = dvx - a * (sy * nz - sz * ny) - vn * nx;
          const double uty = dvy - a * (sz * nx - sx * nz) - vn * ny;
          const double utz = dvz - a * (sx * ny - sy * nx) - vn * nz;
          const double overlap = 2 * a - r;
          b.nx[m] = nx, b.ny[m] = ny, b.nz[m] = nz, b.overlap[m] = overlap;
          if constexpr (Friction) b.utx[m] = utx, b.uty[m] = uty, b.utz[m] = utz;
          if constexpr (Contact) b.vn[m] = vn;
          if constexpr (Rep) b.reach[m] = rep_law.reach(overlap);
          double fx = 0, fy = 0, fz = 0, tix = 0, tiy = 0, tiz = 0, tjx = 0, tjy = 0, tjz = 0;
          if constexpr (Lub) {  // lubrication (§1.1) and its noise (§1.5)
            const Vec3 n{nx, ny, nz};
            LubricationResistance c = lub_law.resistance(r2, overlap);
            c.squeeze = exact_rule.takes(c.squeeze, overlap) ? 0.0 : c.squeeze;  // and so its noise
            const LubricationForce l =
                lub_law.force(c, overlap, vn, {utx, uty, utz}, n, {wix - wx[j], wiy - wy[j], wiz - wz[j]});
            fx = l.f.x, fy = l.f.y, fz = l.f.z;
            tix = l.ti.x, tiy = l.ti.y, tiz = l.ti.z;
            tjx = l.tj.x, tjy = l.tj.y, tjz = l.tj.z;
            if constexpr (Stress) b.lfx[m] = fx, b.lfy[m] = fy, b.lfz[m] = fz;
            if constexpr (Noise) {
              double g[7];
              get_g(m, g);
              const PairNoise k = noise_law.force(g, b.sgn[m], c, contact_law.dashpot(overlap), n);
              fx += k.b.x, fy += k.b.y, fz += k.b.z;
              tix = (tix + k.nb.x) + k.q.x, tiy = (tiy + k.nb.y) + k.q.y, tiz = (tiz + k.nb.z) + k.q.z;
              tjx = (tjx + k.nb.x) - k.q.x, tjy = (tjy + k.nb.y) - k.q.y, tjz = (tjz + k.nb.z) - k.q.z;
              if constexpr (Stress) b.bx[m] = k.b.x, b.by[m] = k.b.y, b.bz[m] = k.b.z;
            }
          }
          b.fx[m] = fx, b.fy[m] = fy, b.fz[m] = fz;
          b.tix[m] = tix, b.tiy[m] = tiy, b.tiz[m] = tiz;
          b.tjx[m] = tjx, b.tjy[m] = tjy, b.tjz[m] = tjz;
        }
      };
      if constexpr (!Noise) {
        pair_loop([](std::int32_t, double*) {});
      } else if (gaussian) {
        pair_loop([&](std::int32_t m, double* g) __attribute__((always_inline)) {
          g[0] = b.g0[m], g[1] = b.g1[m], g[2] = b.g2[m], g[3] = b.g3[m], g[4] = b.g4[m], g[5] = b.g5[m],
          g[6] = b.g6[m];
        });
      } else {
        pair_loop([&](std::int32_t m, double* g) __attribute__((always_inline)) {
          const std::uint64_t w0 = b.w0[m], w1 = b.w1[m];
          for (int k = 0; k < 4; ++k) g[k] = ThermalNoise::uniform16(w0, k);
          for (int k = 0; k < 3; ++k) g[4 + k] = ThermalNoise::uniform16(w1, k);
        });
      }

      // Contacts (overlap > 0, a few per cent of the pairs): picked out, then a scalar loop.
      if constexpr (Contact) {
        const std::int32_t nc = indices_of_positive(b.overlap, np, b.cm);
        part.contacts = nc;
        if constexpr (Friction)
          for (std::int32_t k = 0; k < np; ++k) b.touch[k] = 0;
        for (std::int32_t t = 0; t < nc; ++t) {
          const std::int32_t m = b.cm[t], q = q0 + m;
          const Vec3 n{b.nx[m], b.ny[m], b.nz[m]};
          const double overlap = b.overlap[m];
          const ContactNormal normal = contact_law.normal(overlap, b.vn[m]);  // §1.2; friction §1.3
          const Vec3 fc = normal.along_n * n;
          Vec3 f = fc;
          if (overlap > part.max_overlap) {
            part.max_overlap = overlap;
            part.worst_i = tag[ci[m]];
            part.worst_j = tag[cj[m]];
          }
          if constexpr (Stress) add_virial(part.virial.term[CONTACT], b.dx[m], b.dy[m], b.dz[m], fc.x, fc.y, fc.z);
          if constexpr (Friction) {
            b.touch[m] = 1;
            Vec3 spring{hxs[q], hys[q], hzs[q]};
            const FrictionForce ft = friction_law.advance(spring, {b.utx[m], b.uty[m], b.utz[m]}, spring_dt, n, normal);
            hxs[q] = spring.x, hys[q] = spring.y, hzs[q] = spring.z;
            f = f + ft.f;
            b.tix[m] = ft.torque.x + b.tix[m], b.tiy[m] = ft.torque.y + b.tiy[m], b.tiz[m] = ft.torque.z + b.tiz[m];
            b.tjx[m] = ft.torque.x + b.tjx[m], b.tjy[m] = ft.torque.y + b.tjy[m], b.tjz[m] = ft.torque.z + b.tjz[m];
            if constexpr (Stress)
              add_virial(part.virial.term[FRICTION], b.dx[m], b.dy[m], b.dz[m], ft.f.x, ft.f.y, ft.f.z);
          }
          b.fx[m] = f.x + b.fx[m], b.fy[m] = f.y + b.fy[m], b.fz[m] = f.z + b.fz[m];
        }
        if constexpr (Friction) {  // springs die when the contact opens (a few pairs per step)
          std::uint8_t* __restrict held = list.spring.data() + q0;
          for (std::int32_t k8 = 0; k8 < np; k8 += 8) {
            const std::int32_t k_end = std::min(np, k8 + 8);
            if (k_end - k8 == 8) {  // eight 0/1 flags at a time: almost always no spring dies
              std::uint64_t h, t;
              std::memcpy(&h, held + k8, 8), std::memcpy(&t, b.touch + k8, 8);
              std::memcpy(held + k8, &t, 8);
              if ((h & ~t) == 0) continue;
              std::memcpy(held + k8, &h, 8);  // the per-flag loop below decides
            }
            for (std::int32_t k = k8; k < k_end; ++k) {
              if (held[k] > b.touch[k]) hxs[q0 + k] = hys[q0 + k] = hzs[q0 + k] = 0.0;
              held[k] = b.touch[k];
            }
          }
        }
      }

      // The repulsion (§1.6) on the pairs inside its range, picked out like the contacts (the
      // exponential stays out of the vector loop): a central force, no torque.
      if constexpr (Rep) {
        const std::int32_t nr = indices_of_positive(b.reach, np, b.cm);
        for (std::int32_t t = 0; t < nr; ++t) {
          const std::int32_t m = b.cm[t];
          const double f = rep_law.along_n(b.overlap[m]);
          const double fx = f * b.nx[m], fy = f * b.ny[m], fz = f * b.nz[m];
          if constexpr (Stress) add_virial(part.virial.term[REPULSION], b.dx[m], b.dy[m], b.dz[m], fx, fy, fz);
          b.fx[m] = fx + b.fx[m], b.fy[m] = fy + b.fy[m], b.fz[m] = fz + b.fz[m];
        }
      }

      // Sums in ascending pair order: per row for i; for j straight into received when j's first
      // giver is one of this thread's rows (then this thread's pairs are the first of j's sum), else
      // into the pair's record in list.given, which the gather adds after them. Pairs across the z
      // boundary (i > j) form j's second sum, in the after-sums, likewise.
      for (std::int32_t m = 0; m < np; ++m) {
        const std::int32_t j = cj[m];
        double* r = nullptr;
        if (j > ci[m]) {
          if (giver_lo[j] >= row_lo) r = received + 6 * std::size_t(j);  // j's first giver is this thread's
        } else if (after_lo[j] >= row_lo) {
          r = after + 6 * std::size_t(after_slot[j]);
        }
        if (r) {
          r[0] -= b.fx[m], r[1] -= b.fy[m], r[2] -= b.fz[m];
          r[3] += b.tjx[m], r[4] += b.tjy[m], r[5] += b.tjz[m];
        } else {
          const std::int32_t q = q0 + m;
          double* g = given + 6 * std::size_t(q);
          g[0] = -b.fx[m], g[1] = -b.fy[m], g[2] = -b.fz[m];
          g[3] = b.tjx[m], g[4] = b.tjy[m], g[5] = b.tjz[m];
        }
      }
      // Each row's own sum, then what the row received from rows before it: all of it is in
      // received when every such giver is one of this thread's rows (the j sums of this chunk are
      // done), else i waits for the gather. So does i when rows after it give to it too (the top
      // layer's rows to the bottom layer's particles, across the z boundary): the gather adds their
      // sum after the first.
      constexpr std::uint64_t kExponent = 0x7ff0000000000000ULL;
      std::uint64_t fewest_missing = kExponent;  // exponent bits a row's sum lacks; 0 for Inf or NaN
      for (std::int64_t i = i0; i < i1; ++i) {
        double Fx = 0, Fy = 0, Fz = 0, Tx = 0, Ty = 0, Tz = 0;
        for (std::int32_t m = row[i] - q0; m < row[i + 1] - q0; ++m) {
          Fx += b.fx[m], Fy += b.fy[m], Fz += b.fz[m];
          Tx += b.tix[m], Ty += b.tiy[m], Tz += b.tiz[m];
        }
        const std::int32_t first_giver = giver_lo[i];  // n if none
        bool wait = after_lo[i] < n;
        if (first_giver < n) {
          if (first_giver >= row_lo) {
            double* r = received + 6 * std::size_t(i);
            Fx += r[0], Fy += r[1], Fz += r[2], Tx += r[3], Ty += r[4], Tz += r[5];
            r[0] = r[1] = r[2] = r[3] = r[4] = r[5] = 0.0;
          } else {
            wait = true;
          }
        }
        if (wait) pending[npending++] = static_cast<std::int32_t>(i);
        p.fx[i] = Fx, p.fy[i] = Fy, p.fz[i] = Fz;
        p.tx[i] = Tx, p.ty[i] = Ty, p.tz[i] = Tz;
        const std::uint64_t missing = ~std::bit_cast<std::uint64_t>(Fx + Fy + Fz + Tx + Ty + Tz) & kExponent;
        fewest_missing = std::min(fewest_missing, missing);  // no branch
      }
      if (fewest_missing == 0) part.finite = false;  // a sum had all exponent bits set: Inf or NaN
      if constexpr (Stress && Lub) {
        // Lubrication and Brownian virials in kLanes fixed lanes (pair m in lane m % kLanes), the
        // lanes then summed in order: the same sum for any thread count. GNU vector types, because
        // GCC leaves the lane loop written with scalars scalar; each lane does the same IEEE
        // operations as a scalar loop, so every instruction set gives the same bits.
        typedef double Lanes __attribute__((vector_size(kLanes * sizeof(double))));
        Lanes acc[12] = {};  // [term * 6 + component]
        const auto sym =
            [](Lanes * s, Lanes dx, Lanes dy, Lanes dz, Lanes fx, Lanes fy, Lanes fz) __attribute__((always_inline)) {
          s[XX] += dx * fx, s[YY] += dy * fy, s[ZZ] += dz * fz;
          s[XY] += 0.5 * (dx * fy + dy * fx);
          s[XZ] += 0.5 * (dx * fz + dz * fx);
          s[YZ] += 0.5 * (dy * fz + dz * fy);
        };
        const auto load = [](const double* v) __attribute__((always_inline)) {
          Lanes x;
          std::memcpy(&x, v, sizeof(x));
          return x;
        };
        const std::int32_t nfull = np - np % kLanes;
        for (std::int32_t m0 = 0; m0 < nfull; m0 += kLanes) {
          const Lanes dx = load(b.dx + m0), dy = load(b.dy + m0), dz = load(b.dz + m0);
          sym(acc, dx, dy, dz, load(b.lfx + m0), load(b.lfy + m0), load(b.lfz + m0));
          if constexpr (Noise) sym(acc + 6, dx, dy, dz, load(b.bx + m0), load(b.by + m0), load(b.bz + m0));
        }
        if (nfull < np) {  // the last pairs in lanes 0 .. np - nfull - 1, the others adding 0
          Lanes d[9] = {};
          const double* src[9] = {b.dx, b.dy, b.dz, b.lfx, b.lfy, b.lfz, b.bx, b.by, b.bz};
          for (int a = 0; a < (Noise ? 9 : 6); ++a)
            for (std::int32_t m = nfull; m < np; ++m) d[a][m - nfull] = src[a][m];
          sym(acc, d[0], d[1], d[2], d[3], d[4], d[5]);
          if constexpr (Noise) sym(acc + 6, d[0], d[1], d[2], d[6], d[7], d[8]);
        }
        for (int l = 0; l < kLanes; ++l)
          for (int comp = 0; comp < 6; ++comp) {
            part.virial.term[LUBRICATION][comp] += acc[comp][l];
            if constexpr (Noise) part.virial.term[BROWNIAN][comp] += acc[6 + comp][l];
          }
      }
      if constexpr (Stress) {
        // LAMMPS reports xz = sum dx F_z (validation.unsymmetrised_xz): the symmetric xz plus half
        // of dx F_z - dz F_x. Normal forces lie along dr and add nothing, so what is not
        // lubrication or noise is friction.
        if (ph.unsymmetrised_xz) {
          double total = 0, lub = 0, brown = 0;
          for (std::int32_t m = 0; m < np; ++m) {
            total += 0.5 * (b.dx[m] * b.fz[m] - b.dz[m] * b.fx[m]);
            if constexpr (Lub) lub += 0.5 * (b.dx[m] * b.lfz[m] - b.dz[m] * b.lfx[m]);
            if constexpr (Noise) brown += 0.5 * (b.dx[m] * b.bz[m] - b.dz[m] * b.bx[m]);
          }
          part.virial.term[LUBRICATION][XZ] += lub;
          part.virial.term[BROWNIAN][XZ] += brown;
          part.virial.term[FRICTION][XZ] += total - lub - brown;
        }
        if (pair_virial)  // a trajectory frame's per-particle stresses: b.f is the pair's whole force on i
          for (std::int32_t m = 0; m < np; ++m) {
            thicken::Stress v{};
            add_virial(v, b.dx[m], b.dy[m], b.dz[m], b.fx[m], b.fy[m], b.fz[m]);
            for (int comp = 0; comp < 6; ++comp) pair_virial[6 * std::size_t(q0 + m) + comp] = v[comp];
          }
      }
      chunks_[c] = part;
    }
    if (go)  // the prologue's time too: the split balances the two together
      pass_split_.done(t, nt, row[std::min(n, c_end * kChunkRows)] - row[std::min(n, c_begin * kChunkRows)],
                       omp_get_wtime() - t_start + prologue_s);
    pending_count_[t] = npending;
    // Every row sum, received sum and shared-j buffer is written, and pass_bounds_ is complete (its
    // tail entries hold n): the gather can start without leaving the region.
    barrier_.arrive_and_wait(nt);
    gather_own(p, list, t);
  }
  if (passed_) pass_split_.learn();
  have_pair_virials_ = passed_ && pair_virial != nullptr;
  if (have_pair_virials_) want_pair_virials_ = false;
  pass_bounds_.resize(team + 1);
  pass_bounds_[team] = static_cast<std::int32_t>(n);
}

void PairForces::prepare_gather(std::int64_t n, std::int32_t after_count, int nthreads) {
  if (static_cast<int>(received_.size()) < nthreads)
    received_.resize(nthreads), after_.resize(nthreads), pending_.resize(nthreads);
  for (auto& r : received_)
    if (r.size() != 6 * static_cast<std::size_t>(n)) r.assign(6 * n, 0.0);
  for (auto& r : after_)  // zero between passes, like received_; slots change at rebuilds only
    if (r.size() != 6 * static_cast<std::size_t>(after_count)) r.assign(6 * static_cast<std::size_t>(after_count), 0.0);
  for (auto& q : pending_) q.resize(n);
  pending_count_.assign(nthreads, 0);
  if (pass_bounds_.empty()) pass_bounds_ = {0, static_cast<std::int32_t>(n)};
}

void PairForces::gather_own(Particles& p, const PairList& list, int t) {
  const std::int32_t* trow = list.trow.data();
  const std::int32_t* tpair = list.tpair.data();
  const std::int32_t* giver_lo = list.giver_lo.data();
  const std::int32_t* giver_hi = list.giver_hi.data();
  const std::int32_t* after_lo = list.after_lo.data();
  const auto n = static_cast<std::int32_t>(p.size());
  const auto thread_of = [&](std::int32_t row) {
    std::size_t owner = 0;
    while (row >= pass_bounds_[owner + 1]) ++owner;
    return owner;
  };
  // One of j's two sums: the thread whose rows hold its first giver summed its pairs into sum;
  // pairs from later threads' rows (pair numbers from first_later on, within [q_lo, q_hi)) are
  // added from their records, still in ascending order.
  const auto add_sum = [&](std::int32_t j, double* sum, bool records, std::int32_t first_later, std::int32_t q_lo,
                           std::int32_t q_hi) {
    double F[6];
    for (int c = 0; c < 6; ++c) F[c] = sum[c], sum[c] = 0.0;
    if (records) {
      const std::int32_t from = std::max(first_later, q_lo);
      for (std::int32_t e = trow[j]; e < trow[j + 1]; ++e) {
        const std::int32_t q = tpair[e];
        if (q < from || q >= q_hi) continue;
        const double* g = list.given.data() + 6 * std::size_t(q);
        for (int c = 0; c < 6; ++c) F[c] += g[c];
      }
    }
    p.fx[j] += F[0], p.fy[j] += F[1], p.fz[j] += F[2];
    p.tx[j] += F[3], p.ty[j] += F[4], p.tz[j] += F[5];
  };
  const auto add = [&](std::int32_t j) {
    // The pairs from rows before j, unless the pass added them (all in the rows of j's thread).
    // Pairs are numbered in row order: those of the owner's rows, below row[later], went into
    // received; every later thread's pair to j has its record (j's first giver is not its row).
    const std::int32_t lo = giver_lo[j];
    if (lo < pass_bounds_[t]) {
      const std::size_t owner = thread_of(lo);
      const std::int32_t later = pass_bounds_[owner + 1];  // first row after the owner's
      add_sum(j, received_[owner].data() + 6 * std::size_t(j), giver_hi[j] >= later, list.row[later], 0, list.row[j]);
    }
    // Then the pairs from rows after j (across the z boundary), their sum apart.
    const std::int32_t after = after_lo[j];
    if (after < n) {
      const std::size_t owner = thread_of(after);
      const std::int32_t later = pass_bounds_[owner + 1];
      add_sum(j, after_[owner].data() + 6 * std::size_t(list.after_slot[j]), later < n, list.row[later],
              list.row[j + 1], list.row[n]);
    }
  };
  if (t < static_cast<int>(pending_count_.size()))
    for (std::int64_t k = 0; k < pending_count_[t]; ++k) add(pending_[t][k]);
}

void PairForces::gather(Particles& p, const PairList& list) {
  const auto n = static_cast<std::int64_t>(p.size());
  const bool parallel = n >= kParallelMinParticles;
  const int nthreads = parallel ? omp_get_max_threads() : 1;
#pragma omp parallel num_threads(nthreads) if (parallel)
  gather_own(p, list, omp_get_thread_num());
}

PairForceResult PairForces::compute(Particles& p, const Box& box, PairList& list, std::uint64_t step, double spring_dt,
                                    bool want_stress, bool noise, PassPrologue* prologue) {
  passed_ = true;
  const bool c = phys_.contact, f = phys_.friction, l = phys_.lubrication, ln = phys_.lubrication_noise && noise;
  const bool rep = phys_.repulsion;
  // Six flags -> 64 instantiations, selected by a switch on the bit pattern.
  const int code = (rep ? 32 : 0) | (c ? 16 : 0) | (f ? 8 : 0) | (l ? 4 : 0) | (ln ? 2 : 0) | (want_stress ? 1 : 0);
  switch (code) {
#define THICKEN_CASE(k)                                                                                        \
  case k:                                                                                                      \
    pass<bool((k)&16), bool((k)&8), bool((k)&4), bool((k)&2), bool((k)&1), bool((k)&32)>(p, box, list, step,   \
                                                                                         spring_dt, prologue); \
    break;
// clang-format off
#define THICKEN_CASES8(k)                                                                                    \
  THICKEN_CASE(k) THICKEN_CASE(k + 1) THICKEN_CASE(k + 2) THICKEN_CASE(k + 3) THICKEN_CASE(k + 4)            \
  THICKEN_CASE(k + 5) THICKEN_CASE(k + 6) THICKEN_CASE(k + 7)
    // One case per combination, eight to a line.
    THICKEN_CASES8(0) THICKEN_CASES8(8) THICKEN_CASES8(16) THICKEN_CASES8(24)
    THICKEN_CASES8(32) THICKEN_CASES8(40) THICKEN_CASES8(48) THICKEN_CASES8(56)
    // clang-format on
#undef THICKEN_CASES8
#undef THICKEN_CASE
  }
  PairForceResult out;
  if (!passed_) {
    out.computed = false;
    return out;
  }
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
