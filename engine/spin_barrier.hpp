#pragma once
// A barrier for the threads of one parallel region that spins before it sleeps. GOMP's barrier
// makes a futex call every time, even when nobody sleeps (and even for a team of one); on the
// project's VMs a system call costs about 1.1 us, a round of this barrier between two cores 0.3 us
// (`bench_engine --benchmark_filter=Barrier`). The force pass meets twice per step: about 2 us of
// a 2-thread step of some 120 us at N = 1688. After kSpins rounds a waiter sleeps
// (std::atomic::wait), so a team with more threads than cores still makes progress; the last
// arrival wakes sleepers only if there are any.
#include <atomic>
#include <cstdint>

#if defined(__x86_64__) || defined(__i386__)
#include <immintrin.h>
#endif

namespace thicken {

// One round of a spin-wait: tells the core that this thread only polls (on x86, `pause`).
inline void spin_pause() {
#if defined(__x86_64__) || defined(__i386__)
  _mm_pause();
#endif
}

class SpinBarrier {
 public:
  SpinBarrier() = default;
  // A copy is a fresh barrier: only threads inside one region share one, never across copies.
  SpinBarrier(const SpinBarrier&) {}
  SpinBarrier& operator=(const SpinBarrier&) { return *this; }

  // Every thread of a team of nthreads calls it; none returns before all have arrived.
  void arrive_and_wait(int nthreads) {
    if (nthreads <= 1) return;
    const std::uint32_t gen = generation_.load(std::memory_order_acquire);
    if (arrived_.fetch_add(1, std::memory_order_acq_rel) + 1 == static_cast<std::uint32_t>(nthreads)) {
      arrived_.store(0, std::memory_order_relaxed);  // before the release below: the next round starts at 0
      generation_.fetch_add(1, std::memory_order_seq_cst);
      if (sleepers_.load(std::memory_order_seq_cst) > 0) generation_.notify_all();
      return;
    }
    for (int k = 0; k < kSpins; ++k) {
      if (generation_.load(std::memory_order_acquire) != gen) return;
      spin_pause();
    }
    // Either this thread sees the new generation or the last arrival sees it sleeping (both seq_cst).
    sleepers_.fetch_add(1, std::memory_order_seq_cst);
    while (generation_.load(std::memory_order_seq_cst) == gen) generation_.wait(gen, std::memory_order_seq_cst);
    sleepers_.fetch_sub(1, std::memory_order_relaxed);
  }

 private:
  static constexpr int kSpins = 1 << 14;  // some 0.3 ms of pause instructions, far above a step's imbalance
  alignas(64) std::atomic<std::uint32_t> arrived_{0};
  alignas(64) std::atomic<std::uint32_t> generation_{0};
  alignas(64) std::atomic<std::uint32_t> sleepers_{0};
};

}  // namespace thicken
