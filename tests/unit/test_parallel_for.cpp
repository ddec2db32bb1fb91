// runtime/parallel_for.h: every index exactly once whatever the thread count, and an
// exception in the work reaches the caller after all threads have joined.
#include <gtest/gtest.h>

#include <atomic>
#include <stdexcept>
#include <vector>

#include "runtime/parallel_for.h"

namespace sinew {
namespace {

TEST(ParallelFor, EveryIndexRunsExactlyOnce) {
  for (unsigned threads : {0u, 1u, 2u, 7u}) {
    std::vector<std::atomic<int>> hits(101);
    parallel_for(hits.size(), threads, [&](size_t i) { ++hits[i]; });
    for (size_t i = 0; i < hits.size(); ++i) EXPECT_EQ(hits[i].load(), 1) << i << " " << threads;
  }
  int calls = 0;
  parallel_for(0, 4, [&](size_t) { ++calls; });
  EXPECT_EQ(calls, 0);
}

TEST(ParallelFor, AnExceptionReachesTheCaller) {
  std::atomic<int> done{0};
  EXPECT_THROW(parallel_for(20, 2,
                            [&](size_t i) {
                              if (i == 3) throw std::runtime_error("index 3");
                              ++done;
                            }),
               std::runtime_error);
  EXPECT_EQ(done.load(), 19);  // the other indices still ran
}

}  // namespace
}  // namespace sinew
