#include "lagat/util/job_pool.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <mutex>
#include <set>
#include <stdexcept>
#include <thread>
#include <vector>

namespace lagat {
namespace {

TEST(JobPool, RunsEveryIndexOnceWithOneTaskPerWorker) {
  for (int jobs : {1, 3, 50}) {
    std::vector<std::atomic<int>> runs(37);
    std::atomic<int> tasks{0};
    std::mutex mu;
    std::set<std::thread::id> threads;
    run_job_pool(runs.size(), jobs, [&] {
      ++tasks;
      return [&](size_t k) {
        ++runs[k];
        std::lock_guard<std::mutex> lock(mu);
        threads.insert(std::this_thread::get_id());
      };
    });
    for (size_t k = 0; k < runs.size(); ++k)
      EXPECT_EQ(runs[k], 1) << "index " << k << ", jobs " << jobs;
    EXPECT_EQ(tasks, std::min<int>(jobs, 37)) << "jobs " << jobs;
    EXPECT_LE(threads.size(), static_cast<size_t>(std::min(jobs, 37)));
  }
}

TEST(JobPool, NothingToDoStillReturns) {
  int calls = 0;
  run_job_pool(0, 4, [&] { return [&](size_t) { ++calls; }; });
  EXPECT_EQ(calls, 0);
}

TEST(JobPool, RethrowsTheFirstExceptionAfterAllWorkersStop) {
  std::atomic<int> done{0};
  EXPECT_THROW(run_job_pool(100, 2,
                            [&] {
                              return [&](size_t k) {
                                if (k == 5) throw std::runtime_error("task 5 failed");
                                ++done;
                              };
                            }),
               std::runtime_error);
  EXPECT_LT(done, 100);
}

}  // namespace
}  // namespace lagat
