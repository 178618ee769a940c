#pragma once
// The instance-level parallelism of the batch stages (expert --jobs, solve
// --jobs): indices 0..count-1 handed out one at a time to `jobs` workers, the
// calling thread being one of them. Each worker calls make_task() once (so it
// can own per-worker state, e.g. solve's model) and then task(k) for every
// index it takes. The first exception a task throws is rethrown after all
// workers stopped (the others finish the index they hold, then stop taking).
#include <algorithm>
#include <atomic>
#include <cstddef>
#include <exception>
#include <mutex>
#include <thread>
#include <vector>

namespace lagat {

template <class MakeTask>
void run_job_pool(size_t count, int jobs, MakeTask make_task) {
  std::atomic<size_t> next{0};
  std::atomic<bool> failed{false};
  std::exception_ptr first;
  std::mutex mu;
  auto worker = [&] {
    try {
      auto task = make_task();
      for (size_t k = next++; k < count && !failed; k = next++) task(k);
    } catch (...) {
      std::lock_guard<std::mutex> lock(mu);
      if (!first) first = std::current_exception();
      failed = true;
    }
  };
  const size_t n =
      std::max<size_t>(1, std::min<size_t>(static_cast<size_t>(std::max(jobs, 1)), count));
  std::vector<std::thread> threads;
  for (size_t w = 1; w < n; ++w) threads.emplace_back(worker);
  worker();
  for (auto& t : threads) t.join();
  if (first) std::rethrow_exception(first);
}

}  // namespace lagat
