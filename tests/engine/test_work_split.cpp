// The per-thread splits of the parallel loops: contiguous, complete, proportional to measured speeds.
#include <gtest/gtest.h>

#include "engine/work_split.hpp"

using namespace thicken;

TEST(WorkSplit, EqualSharesUntilMeasured) {
  const WorkSplit s;
  EXPECT_EQ(s.start(0, 3, 900), 0);
  EXPECT_EQ(s.start(1, 3, 900), 300);
  EXPECT_EQ(s.start(2, 3, 900), 600);
  EXPECT_EQ(s.start(3, 3, 900), 900);
}

TEST(WorkSplit, SharesFollowMeasuredSpeedsAndConverge) {
  // Thread 0 runs at 0.8 of thread 1's speed: after a few passes its share is 0.8 / 1.8.
  WorkSplit s;
  const std::int64_t total = 1000000;
  for (int pass = 0; pass < 60; ++pass) {
    const std::int64_t mid = s.start(1, 2, total);
    ASSERT_GT(mid, 0);
    ASSERT_LT(mid, total);
    s.record(2, {mid, total - mid}, {mid / 0.8, double(total - mid)});
  }
  EXPECT_NEAR(double(s.start(1, 2, total)) / total, 0.8 / 1.8, 1e-3);
  // Equal times: balanced.
  const std::int64_t mid = s.start(1, 2, total);
  EXPECT_NEAR((mid / 0.8) / double(total - mid), 1.0, 3e-3);
}

TEST(WorkSplit, AThreadWithoutWorkKeepsAUsableSpeed) {
  WorkSplit s;
  s.record(2, {0, 100}, {0.0, 1.0});
  ASSERT_EQ(s.speeds().size(), 2u);
  EXPECT_GT(s.speeds()[0], 0.0);  // the mean of the measured ones, not zero (it would get no work forever)
  EXPECT_EQ(s.start(1, 2, 100), 50);
}

TEST(LoopSplit, RangesBalanceUnevenChunkCostsAtMeasuredSpeeds) {
  // 100 chunks whose cost grows linearly (chunk c costs c + 1), as the received pairs of the
  // half list's gather do; thread 1 runs twice as fast as thread 0. Simulated timings: each thread's
  // time is its range's cost over its speed. After a few loops the times agree within one chunk's cost.
  const std::int64_t nchunks = 100;
  const auto before = [](std::int64_t c) { return c * (c + 1) / 2; };  // cost of chunks [0, c)
  const double speed[2] = {1.0, 2.0};
  LoopSplit s;
  double time[2] = {0, 0};
  for (int loop = 0; loop < 40; ++loop) {
    s.plan(2, nchunks, before);
    std::int64_t covered = 0;
    for (int t = 0; t < 2; ++t) {
      const auto [b, e] = s.range(t, 2, nchunks);
      ASSERT_EQ(b, covered);  // contiguous, in order
      covered = e;
      const std::int64_t work = before(e) - before(b);
      time[t] = work / speed[t];
      s.done(t, 2, work, time[t]);
    }
    ASSERT_EQ(covered, nchunks);  // complete
    s.learn();
  }
  EXPECT_NEAR(time[0], time[1], double(nchunks) / speed[0]);
  EXPECT_GT(time[0], 0.3 * before(nchunks) / 3.0);  // neither thread idle: each near a third of the total
}

TEST(LoopSplit, AnotherThreadCountGetsAnEvenSplitAndIsNotLearned) {
  LoopSplit s;
  s.plan(2, 10, [](std::int64_t c) { return c; });
  EXPECT_EQ(s.range(0, 3, 10), std::make_pair(std::int64_t(0), std::int64_t(3)));
  EXPECT_EQ(s.range(2, 3, 10), std::make_pair(std::int64_t(6), std::int64_t(10)));
  s.done(0, 3, 5, 1.0);  // ignored: not the planned count
  s.learn();
  s.plan(2, 10, [](std::int64_t c) { return c; });  // still the even split of two equal speeds
  EXPECT_EQ(s.range(0, 2, 10), std::make_pair(std::int64_t(0), std::int64_t(5)));
}
