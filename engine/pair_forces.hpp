#pragma once
// One pass over the pair list computing every enabled pair term (model.md §1.1-§1.3, §1.5, §1.6), then a
// fixed-order gather per particle: deterministic for any thread count, no atomics.
#include <cstdint>
#include <vector>

#include "engine/huge_page_vector.hpp"
#include "engine/lees_edwards.hpp"
#include "engine/pair_list.hpp"
#include "engine/parallel.hpp"
#include "engine/particles.hpp"
#include "engine/physics.hpp"
#include "engine/spin_barrier.hpp"
#include "engine/stress.hpp"
#include "engine/thermal_noise.hpp"
#include "engine/work_split.hpp"

namespace thicken {

struct PairForceResult {
  StressByTerm virial;                      // sum over pairs of sym(dr (x) F_i) per term (not divided by V)
  std::int64_t contacts = 0;                // pairs with r < d
  double max_overlap = 0.0;                 // max (d - r) over contacts
  std::int32_t worst_i = -1, worst_j = -1;  // tags of the most overlapping pair
  bool finite = true;                       // false if any force came out NaN or Inf
  bool computed = true;                     // false when the prologue stopped the pass (p.f untouched)
};

// Work that the pass's parallel region runs on each thread before the pass, on the chunks that
// thread then computes, so that the lines it writes stay in that core's cache and the step needs
// one fork instead of two: the integrator's step, in Simulation's fused Verlet step. After every
// thread has run it, go() decides whether the pass follows (the same answer on every thread: it
// must read only what all threads' run() wrote, in a fixed order).
class PassPrologue {
 public:
  virtual ~PassPrologue() = default;
  virtual void run(int t, std::int64_t c_begin, std::int64_t c_end) = 0;  // thread t, its chunks
  virtual bool go() const = 0;
};

class PairForces {
 public:
  PairForces(const Physics& phys, std::uint64_t seed)
      : phys_(phys), noise_(seed, NoiseConsumer::pair, phys.gaussian_noise) {}

  // Forces and torques of all pair terms into p.f*, p.t*. spring_dt is the time over which the
  // tangential springs are advanced (dt in a step, 0 for the initial evaluation). With want_stress
  // the virial is accumulated per term; otherwise that work is compiled out. noise = false leaves the
  // pairwise Brownian forces out even when the scene has them (the overdamped midpoint corrector).
  PairForceResult compute(Particles& p, const Box& box, PairList& list, std::uint64_t step, double spring_dt,
                          bool want_stress, bool noise = true, PassPrologue* prologue = nullptr);

  // Adds to each particle the last pass left pending what it received as the second member of its
  // pairs, summed in ascending pair order: the fixed-order half of the force pass. A particle is
  // pending when one of its givers is an earlier thread's row, or a row after its own (the top
  // layer's pairs across the z boundary, with any thread count): the thread of its first giver
  // summed its pairs into received_, and pairs from later threads' rows are added here from their
  // records in list.given. The same sum for any thread count. (The pass runs this itself; on its
  // own it serves the benchmark.)
  void gather(Particles& p, const PairList& list);

  // Per-pair virials for per-particle stresses (trajectory frames; off the hot path): the next pass
  // that computes stress also stores, per listed pair q, sym(dr (x) F_i) of all its pair terms in
  // pair_virials()[6q .. 6q+5] (xx yy zz xy xz yz). Valid until the next pass.
  void request_pair_virials() { want_pair_virials_ = true; }
  bool has_pair_virials() const { return have_pair_virials_; }
  const std::vector<double>& pair_virials() const { return pair_virials_; }

 private:
  struct ChunkPartial {
    StressByTerm virial;
    std::int64_t contacts;
    double max_overlap;
    std::int32_t worst_i, worst_j;
    bool finite;
  };
  // Per-thread buffers of the pass over one chunk, indexed by the chunk's listed pair m
  // (every pair in cutoff plus skin: those beyond the cutoff get zero coefficients).
  struct Scratch {
    static constexpr int kDoubles = 44;
    struct View {
      std::int32_t* cm;                                          // pair m of contact t
      std::uint8_t* touch;                                       // pair m is in contact (its spring survives)
      double *dx, *dy, *dz;                                      // minimum image (stored only for the virials)
      double *xi, *yi, *zi;                                      // position of pair m's first particle
      double *nx, *ny, *nz, *overlap, *utx, *uty, *utz, *vn;     // vn: normal relative velocity (dashpot)
      double* reach;                                             // > 0 inside the repulsion's range
      double *fx, *fy, *fz, *tix, *tiy, *tiz, *tjx, *tjy, *tjz;  // force on i, torques on i and j
      double *lfx, *lfy, *lfz, *bx, *by, *bz;                    // lubrication and noise forces (stress)
      double *vix, *viy, *viz, *wix, *wiy, *wiz;                 // velocity and spin of pair m's first particle
      double *sgn, *g0, *g1, *g2, *g3, *g4, *g5, *g6;
      std::uint64_t *w0, *w1;  // the raw Philox words of pair m
    };
    std::vector<double> d;
    std::vector<std::int32_t> idx;
    std::vector<std::uint8_t> flags;
    std::vector<std::uint64_t> words;
    std::size_t cap = 0;
    // The vector loops (expand_rows, the contact pick) store whole vectors of up to 8 doubles past
    // the last pair: the arrays need room for c rounded up to a multiple of 8, kept with a margin.
    static constexpr std::size_t kVectorTail = 16;
    void reserve(std::size_t c) {
      if (c + kVectorTail <= cap && !d.empty()) return;  // allocated even for no pairs: the contact pick stores vectors
      cap = c + 64;
      d.assign(kDoubles * cap, 0.0);
      idx.assign(cap, 0);
      flags.assign(cap, 0);
      words.assign(2 * cap, 0);
    }
    View view() {
      View v;
      v.cm = idx.data();
      v.touch = flags.data();
      v.w0 = words.data(), v.w1 = v.w0 + cap;
      double** slots[] = {&v.dx,  &v.dy,  &v.dz,  &v.xi,  &v.yi,  &v.zi,  &v.nx,  &v.ny,  &v.nz,  &v.overlap, &v.utx,
                          &v.uty, &v.utz, &v.fx,  &v.fy,  &v.fz,  &v.tix, &v.tiy, &v.tiz, &v.tjx, &v.tjy,     &v.tjz,
                          &v.lfx, &v.lfy, &v.lfz, &v.bx,  &v.by,  &v.bz,  &v.sgn, &v.g0,  &v.g1,  &v.g2,      &v.g3,
                          &v.g4,  &v.g5,  &v.g6,  &v.vix, &v.viy, &v.viz, &v.wix, &v.wiy, &v.wiz, &v.vn,      &v.reach};
      static_assert(sizeof(slots) / sizeof(slots[0]) == kDoubles);
      double* base = d.data();
      for (double** s : slots) *s = base, base += cap;
      return v;
    }
  };

  // The gather's arrays (before its region) and thread t's part of it, its own pending rows (inside
  // the region: their forces stay in the core that summed their rows and will advance them).
  void prepare_gather(std::int64_t n, std::int32_t after_count, int nthreads);
  void gather_own(Particles& p, const PairList& list, int t);

  template <bool Contact, bool Friction, bool Lub, bool LubNoise, bool Stress, bool Rep>
  void pass(Particles& p, const Box& box, PairList& list, std::uint64_t step, double spring_dt, PassPrologue* prologue);

  Physics phys_;
  ThermalNoise noise_;
  std::vector<ChunkPartial> chunks_;
  std::vector<Scratch> scratch_;           // one per OpenMP thread
  LoopSplit pass_split_;                   // which chunks each thread runs in the pass
  std::vector<std::int32_t> pass_bounds_;  // first row of each thread in the last pass, then n
  // Per thread, 6 x n partial sums into the particles whose first giver is one of its rows; zero
  // between passes. One array each, so that the threads never write the same cache line.
  std::vector<HugePageVector<double>> received_;
  // Per thread, 6 x list.after_count partial sums of the pairs from rows after their particle
  // (across the z boundary) whose first such giver is one of its rows; zero between passes.
  std::vector<HugePageVector<double>> after_;
  std::vector<HugePageVector<std::int32_t>> pending_;  // per thread, its rows left for the gather
  std::vector<std::int64_t> pending_count_;
  SpinBarrier barrier_;  // the pass region's two meeting points (after the prologue, before the gather)
  bool passed_ = true;   // whether the last pass ran (its prologue can stop it)
  bool want_pair_virials_ = false, have_pair_virials_ = false;
  std::vector<double> pair_virials_;
};

}  // namespace thicken
