#include "fetrans/core/parallel.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <mutex>
#include <numeric>
#include <set>
#include <vector>

namespace fetrans {
namespace {

TEST(Parallel, VisitsEveryIndexOnce) {
  for (int threads : {1, 2}) {
    std::vector<int> hits(1001, 0);
    parallel_for(0, 1001, threads, [&](Index i) { hits[i] += 1; });
    EXPECT_EQ(std::accumulate(hits.begin(), hits.end(), 0), 1001) << threads << " threads";
    for (int h : hits) ASSERT_EQ(h, 1);
  }
}

TEST(Parallel, RethrowsTheExceptionFromInsideTheLoop) {
  for (int threads : {1, 2}) {
    std::atomic<int> calls{0};
    try {
      parallel_for(0, 100, threads, [&](Index i) {
        ++calls;
        if (i == 10) throw NumericalError(4, "W", "became non-finite");
      });
      FAIL() << "no exception";
    } catch (const NumericalError& e) {
      EXPECT_STREQ(e.what(), "epoch 4: W: became non-finite");
      EXPECT_EQ(e.epoch().value(), 4);
    }
    // With one thread the loop stops at the failure.
    if (threads == 1) {
      EXPECT_EQ(calls.load(), 11);
    }
  }
}

TEST(Parallel, ThreadRequests) {
  EXPECT_EQ(resolve_threads(1), 1);
  EXPECT_GE(resolve_threads(0), 1);
  if (has_openmp()) {
    EXPECT_EQ(resolve_threads(3), 3);
  } else {
    EXPECT_EQ(resolve_threads(3), 1);
  }
  try {
    resolve_threads(-1);
    FAIL() << "no exception";
  } catch (const InvalidArgument& e) {
    EXPECT_STREQ(e.what(), "threads (-1) must be 0 (all available) or a positive count");
  }
}

TEST(Parallel, UsesTwoThreadsWhenAsked) {
  if (!has_openmp()) GTEST_SKIP() << "built without OpenMP";
  std::set<int> seen;
  std::mutex m;
  parallel_for(0, 64, 2, [&](Index) {
    std::lock_guard<std::mutex> lock(m);
    seen.insert(omp_get_thread_num());
  });
  EXPECT_EQ(seen.size(), 2u);
}

}  // namespace
}  // namespace fetrans
