// The per-thread split of the pair pass: contiguous, complete, proportional to measured speeds.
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
