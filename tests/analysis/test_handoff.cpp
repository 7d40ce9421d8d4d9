// The bounded hand-off and the analysis thread on top of it.
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <future>
#include <stdexcept>
#include <thread>

#include "analysis/analysis_thread.hpp"
#include "analysis/handoff.hpp"
#include "fixtures.hpp"

namespace thicken::analysis {
namespace {

using namespace std::chrono_literals;

TEST(Handoff, ProcessesEverythingInOrder) {
  Handoff<int, int> h(3, [](int& x) { return 2 * x; });
  for (int i = 0; i < 1000; ++i) h.push(int(i));
  h.join();
  const std::vector<int> r = h.take_results();
  ASSERT_EQ(r.size(), 1000u);
  for (int i = 0; i < 1000; ++i) EXPECT_EQ(r[i], 2 * i);
  EXPECT_EQ(h.stats().processed, 1000);
  EXPECT_EQ(h.stats().pushed, 1000);
  EXPECT_LE(h.stats().max_depth, 3u);
}

// With the worker held inside its first item, capacity 2 admits two more; the fourth push blocks
// until the worker is released, and that one wait is counted and timed.
TEST(Handoff, BlocksOnlyWhenFullAndCountsTheWait) {
  std::promise<void> release;
  std::shared_future<void> go = release.get_future().share();
  std::atomic<int> started{0};
  Handoff<int, int> h(2, [&](int& x) {
    ++started;
    go.wait();
    return x;
  });
  h.push(1);
  while (started.load() == 0) std::this_thread::sleep_for(1ms);
  h.push(2);
  h.push(3);
  EXPECT_EQ(h.stats().waits, 0);
  std::atomic<bool> done{false};
  std::thread producer([&] {
    h.push(4);
    done = true;
  });
  std::this_thread::sleep_for(100ms);
  EXPECT_FALSE(done.load());
  release.set_value();
  producer.join();
  EXPECT_TRUE(done.load());
  h.join();
  const HandoffStats st = h.stats();
  EXPECT_EQ(st.waits, 1);
  EXPECT_GE(st.wait_seconds, 0.08);
  EXPECT_EQ(st.processed, 4);
  EXPECT_EQ(h.take_results(), (std::vector<int>{1, 2, 3, 4}));
}

TEST(Handoff, WorkerErrorReachesTheProducer) {
  Handoff<int, int> h(1, [](int& x) {
    if (x == 3) throw std::runtime_error("bad snapshot 3");
    return x;
  });
  bool threw_on_push = false;
  try {
    for (int i = 0; i < 5000; ++i) {  // ends at the first rethrow, long before 5 s
      h.push(int(i));
      std::this_thread::sleep_for(1ms);
    }
  } catch (const std::runtime_error& e) {
    threw_on_push = true;
    EXPECT_STREQ(e.what(), "bad snapshot 3");
  }
  EXPECT_TRUE(threw_on_push);
  EXPECT_THROW(h.join(), std::runtime_error);
  EXPECT_EQ(h.take_results().size(), 3u);
}

TEST(AnalysisThread, SameResultsAsAnalyzerAndRecyclesSnapshots) {
  AnalysisOptions o;
  o.k = {2, 4, 6};
  Analyzer direct(o);
  AnalysisThread at(o, 2);
  std::vector<SampleResult> expect;
  for (int i = 0; i < 6; ++i) {
    Snapshot s = at.spare();
    const Snapshot src = testing::random_config(600, 6.0, 40 + i, false, 0.7 * i);
    s.L[0] = src.L[0], s.L[1] = src.L[1], s.L[2] = src.L[2];
    s.le_offset = src.le_offset;
    s.x = src.x, s.y = src.y, s.z = src.z;
    s.strain = 0.1 * i;
    expect.push_back(direct.analyze(s));
    at.push(std::move(s));
  }
  at.join();
  const std::vector<SampleResult> got = at.take_results();
  ASSERT_EQ(got.size(), expect.size());
  for (std::size_t i = 0; i < got.size(); ++i) {
    EXPECT_DOUBLE_EQ(got[i].strain, expect[i].strain);
    EXPECT_EQ(got[i].n_contacts, expect[i].n_contacts);
    for (std::size_t q = 0; q < 3; ++q) {
      EXPECT_EQ(got[i].kneighbour[q].n_kparticles, expect[i].kneighbour[q].n_kparticles);
      EXPECT_EQ(got[i].kneighbour[q].cluster_sizes, expect[i].kneighbour[q].cluster_sizes);
      EXPECT_EQ(got[i].kneighbour[q].S, expect[i].kneighbour[q].S);
    }
  }
  EXPECT_EQ(at.stats().processed, 6);
  EXPECT_TRUE(at.spare().x.capacity() > 0);  // a processed snapshot came back
}

}  // namespace
}  // namespace thicken::analysis
