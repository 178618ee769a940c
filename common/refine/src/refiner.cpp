#include "lagat/refine/refiner.hpp"

#include <cassert>
#include <climits>
#include <condition_variable>
#include <mutex>
#include <thread>
#include <vector>

#include "lagat/mapf/solution.hpp"
#include "lagat/refine/lns.hpp"
#include "lagat/util/error.hpp"
#include "lagat/util/seed.hpp"

namespace lagat {

namespace {

[[maybe_unused]] bool is_valid(const Instance& ins, const Solution& sol) {
  return !find_violation(ins, sol);
}

}  // namespace

Solution refine_once(const Instance& ins, const DistTable& dist, const Solution& sol,
                     std::mt19937_64& rng, const Deadline& deadline, const RefinerConfig& cfg) {
  if (sol.empty() || deadline.expired()) return sol;
  LnsSession session(ins, dist, sol, cfg);
  const StopCondition stop{&deadline, nullptr};
  if (!session.step(rng, stop).accepted) return sol;
  Solution out = session.solution();
  assert(is_valid(ins, out));
  return out;
}

Solution refine_until(const Instance& ins, const DistTable& dist, Solution sol,
                      const Deadline& deadline, const RefinerConfig& cfg, uint64_t seed,
                      long long max_iterations) {
  if (sol.empty()) return sol;
  LnsSession session(ins, dist, sol, cfg);
  std::mt19937_64 rng(seed);
  const StopCondition stop{&deadline, nullptr};
  bool changed = false;
  for (long long k = 0; (max_iterations < 0 || k < max_iterations) && !deadline.expired(); ++k)
    changed |= session.step(rng, stop).accepted;
  if (!changed) return sol;
  Solution out = session.solution();
  assert(is_valid(ins, out));
  return out;
}

struct IterativeRefiner::Impl {
  const Instance& ins;
  const DistTable& dist;
  RefinerConfig cfg;
  uint64_t seed;

  mutable std::mutex mutex;  // guards best
  Solution best;
  std::atomic<int> best_cost{INT_MAX};
  std::atomic<uint64_t> version{0};  // bumped on every change of best
  std::atomic<bool> stop_flag{false};
  std::atomic<long long> iterations{0};
  std::atomic<int> live_threads{0};
  std::vector<std::thread> threads;
  uint64_t starts = 0;  // start() calls so far, so restarts draw fresh seeds

  Impl(const Instance& i, const DistTable& d, const RefinerConfig& c, uint64_t s)
      : ins(i), dist(d), cfg(c), seed(s) {}

  // Installs `sol` as best when strictly better; the caller holds no lock.
  bool publish(Solution sol, int cost) {
    std::lock_guard<std::mutex> lock(mutex);
    if (cost >= best_cost.load()) return false;
    best = std::move(sol);
    best_cost.store(cost);
    version.fetch_add(1);
    return true;
  }

  void run(uint64_t thread_seed, Deadline deadline) {
    struct Leave {
      std::atomic<int>& live;
      ~Leave() { live.fetch_sub(1); }
    } leave{live_threads};
    std::mt19937_64 rng(thread_seed);
    const StopCondition stop{&deadline, &stop_flag};
    uint64_t seen_version;
    Solution start;
    {
      std::lock_guard<std::mutex> lock(mutex);
      start = best;
      seen_version = version.load();
    }
    LnsSession session(ins, dist, start, cfg);
    while (!stop.reached()) {
      if (version.load() != seen_version && best_cost.load() < session.cost()) {
        std::lock_guard<std::mutex> lock(mutex);
        seen_version = version.load();
        session.reset(best);
      }
      const LnsStepResult res = session.step(rng, stop);
      iterations.fetch_add(1, std::memory_order_relaxed);
      if (res.accepted && res.cost_after < best_cost.load()) {
        Solution sol = session.solution();
        assert(is_valid(ins, sol));
        if (publish(std::move(sol), res.cost_after)) seen_version = version.load();
      }
    }
  }
};

IterativeRefiner::IterativeRefiner(const Instance& ins, const DistTable& dist,
                                   const RefinerConfig& cfg, uint64_t seed)
    : impl_(std::make_unique<Impl>(ins, dist, cfg, seed)) {}

IterativeRefiner::~IterativeRefiner() { stop(); }

void IterativeRefiner::offer(const Solution& sol) {
  if (sol.empty()) return;
  const int cost = solution_cost(sol, impl_->cfg.objective);
  if (cost >= impl_->best_cost.load()) return;
  if (auto v = find_violation(impl_->ins, sol))
    throw Error("IterativeRefiner::offer: invalid solution: " + v->describe());
  impl_->publish(sol, cost);
}

void IterativeRefiner::start(const Deadline& deadline) {
  if (!impl_->threads.empty()) throw Error("IterativeRefiner::start: already running");
  if (impl_->best_cost.load() == INT_MAX)
    throw Error("IterativeRefiner::start: no solution offered yet");
  impl_->stop_flag.store(false);
  const uint64_t round = impl_->starts++;
  for (int k = 0; k < impl_->cfg.num_refiners; ++k) {
    const uint64_t thread_seed = splitmix64(impl_->seed ^ splitmix64(round * 1024 + k + 1));
    impl_->live_threads.fetch_add(1);
    impl_->threads.emplace_back(&Impl::run, impl_.get(), thread_seed, deadline);
  }
}

void IterativeRefiner::stop() {
  impl_->stop_flag.store(true);
  for (auto& t : impl_->threads) t.join();
  impl_->threads.clear();
}

Solution IterativeRefiner::best() const {
  std::lock_guard<std::mutex> lock(impl_->mutex);
  return impl_->best;
}

int IterativeRefiner::best_cost() const { return impl_->best_cost.load(); }

long long IterativeRefiner::iterations() const { return impl_->iterations.load(); }

bool IterativeRefiner::running() const { return impl_->live_threads.load() > 0; }

}  // namespace lagat
