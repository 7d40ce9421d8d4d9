// The pass's spinning barrier: no thread leaves a round before every thread has arrived, with as
// many threads as cores, with more (the waiters then sleep), and when one thread comes late.
#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <thread>
#include <vector>

#include "engine/spin_barrier.hpp"

using thicken::SpinBarrier;

namespace {

// Each thread writes its round number, meets the others, and checks that every thread wrote it;
// a second meeting keeps the next round's writes away from this round's reads.
int rounds_seen_wrong(int nthreads, int rounds, int late_thread = -1) {
  SpinBarrier barrier;
  std::vector<std::atomic<int>> slot(nthreads);
  for (auto& s : slot) s.store(-1);
  std::atomic<int> wrong{0};
  std::vector<std::thread> team;
  for (int t = 0; t < nthreads; ++t)
    team.emplace_back([&, t] {
      for (int r = 0; r < rounds; ++r) {
        // Late by far more than the spinning phase: the others fall asleep and must be woken.
        if (t == late_thread && r % 4 == 0) std::this_thread::sleep_for(std::chrono::milliseconds(3));
        slot[t].store(r, std::memory_order_relaxed);
        barrier.arrive_and_wait(nthreads);
        for (int u = 0; u < nthreads; ++u)
          if (slot[u].load(std::memory_order_relaxed) != r) wrong.fetch_add(1);
        barrier.arrive_and_wait(nthreads);
      }
    });
  for (auto& th : team) th.join();
  return wrong.load();
}

}  // namespace

TEST(SpinBarrier, NoThreadLeavesARoundBeforeAllArrived) { EXPECT_EQ(rounds_seen_wrong(2, 20000), 0); }

TEST(SpinBarrier, HoldsWithMoreThreadsThanCores) {
  const int n = 2 * static_cast<int>(std::max(1u, std::thread::hardware_concurrency())) + 1;
  EXPECT_EQ(rounds_seen_wrong(n, 300), 0);
}

TEST(SpinBarrier, WakesThreadsThatFellAsleepWaitingForALateOne) {
  EXPECT_EQ(rounds_seen_wrong(3, 40, /*late_thread=*/1), 0);
}
