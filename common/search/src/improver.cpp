#include "lagat/search/improver.hpp"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <memory>
#include <random>

#include "lagat/mapf/solution.hpp"
#ifdef LAGAT_HAVE_REFINE
#include "lagat/refine/lns.hpp"
#include "lagat/refine/refiner.hpp"
#endif

namespace lagat {

bool refiner_available() {
#ifdef LAGAT_HAVE_REFINE
  return true;
#else
  return false;
#endif
}

Improver::Improver(const Instance& ins, const DistTable& dist, const SearchConfig& cfg,
                   uint64_t seed, RecursiveCall recursive)
    : ins_(ins), dist_(dist), cfg_(cfg), seed_(seed), recursive_(std::move(recursive)) {}

Improver::~Improver() { stop(); }

void Improver::start(const Solution& best, const Deadline& deadline, int threads) {
  publish(best, sum_of_loss(best));
  for (int k = 0; k < threads; ++k) threads_.emplace_back(&Improver::run, this, k, deadline);
}

void Improver::publish(const Solution& best, int loss) {
  std::lock_guard<std::mutex> lock(mu_);
  if (best_.empty() || loss < best_loss_) {
    best_ = best;
    best_loss_ = loss;
    ++best_version_;
  }
}

bool Improver::take(std::vector<Solution>* out) {
  std::lock_guard<std::mutex> lock(mu_);
  pending_ = false;
  if (results_.empty()) return false;
  for (auto& s : results_) out->push_back(std::move(s));
  results_.clear();
  return true;
}

void Improver::post(Solution sol) {
  std::lock_guard<std::mutex> lock(mu_);
  results_.push_back(std::move(sol));
  pending_ = true;
}

void Improver::stop() {
  stop_ = true;
  for (auto& t : threads_) t.join();
  threads_.clear();
}

double recursive_share(const SearchConfig& cfg, const HelperYield& y) {
  if (!cfg.recursive_adaptive || y.recursive_ms <= 0 || y.refine_ms <= 0) return cfg.recursive_rate;
  // Loss removed per ms; the +1 keeps a kind that has removed nothing yet in play.
  const double rec = (y.recursive_gain + 1) / y.recursive_ms;
  const double ref = (y.refine_gain + 1) / y.refine_ms;
  const double hi = std::max(cfg.recursive_rate, cfg.recursive_rate_max);
  return std::clamp(rec / (rec + ref), cfg.recursive_rate, hi);
}

void Improver::run(int worker, Deadline deadline) {
  std::mt19937_64 rng(seed_ * 0x9e3779b97f4a7c15ULL + 7919ULL * (worker + 1));
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const bool can_recurse = cfg_.depth < 1 && cfg_.recursive_rate > 0 && recursive_;
  const bool can_refine = refiner_available();
  if (!can_recurse && !can_refine) return;
  Solution local;  // the best solution this helper knows (stale while `unposted`)
  // The helper works on the loss (as lacam3's) until, with cfg_.objective = kSoc,
  // the last soc_polish_share of the time: then it refines the SoC of the best
  // solution by LNS only (recursive calls search on the loss).
  Objective objective = Objective::kLoss;
  const double polish_from_ms = cfg_.objective == Objective::kSoc && can_refine
                                    ? deadline.limit_ms() * (1 - cfg_.soc_polish_share)
                                    : Deadline::kNoLimit;
  const double recursive_limit_ms =
      std::min(cfg_.recursive_time_limit_ms, cfg_.recursive_time_share * deadline.limit_ms());
  int local_cost = 0;         // in `objective`
  uint64_t seen_version = 0;  // of best_
  bool have_local = false;
  bool unposted = false;  // `local` is better than what the search was told
  double last_post_ms = deadline.elapsed_ms();
  const double started_ms = last_post_ms;
  double recursive_ms = 0;  // time spent in recursive calls
  HelperYield yield;        // what each kind of job has removed so far
#ifdef LAGAT_HAVE_REFINE
  RefinerConfig rc;
  rc.max_group_size = cfg_.refiner_group_size;
  rc.sipp_max_nodes = cfg_.refiner_sipp_max_nodes;
  std::unique_ptr<LnsSession> session;  // paths + collision table, kept across steps
  const StopCondition stop{&deadline, &stop_};
#endif
  auto post_local = [&] {
    post(local);
    unposted = false;
    last_post_ms = deadline.elapsed_ms();
  };
  while (!stop_ && !deadline.expired()) {
    if (objective == Objective::kLoss && have_local && deadline.elapsed_ms() >= polish_from_ms) {
#ifdef LAGAT_HAVE_REFINE
      if (unposted) {
        local = session->solution();
        post_local();
      }
      rc.objective = Objective::kSoc;
      session.reset();
#endif
      objective = Objective::kSoc;
      local_cost = solution_cost(local, objective);
      seen_version = 0;  // look at the search's best again, by SoC
    }
    {
      std::lock_guard<std::mutex> lock(mu_);
      if (best_version_ != seen_version) {
        seen_version = best_version_;
        const int c = objective == Objective::kLoss ? best_loss_ : solution_cost(best_, objective);
        if (!have_local || c < local_cost) {
          have_local = true;
          local = best_;
          local_cost = c;
          unposted = false;
#ifdef LAGAT_HAVE_REFINE
          if (session) session->reset(local);
#endif
        }
      }
    }
    // lacam3 draws "recursive call or refinement" per job, but a recursive call
    // runs up to its full limit while an LNS step takes milliseconds: here
    // recursive_rate is the share of this helper's time, drawn at random.
    const double busy_ms = deadline.elapsed_ms() - started_ms;
    const double share = recursive_share(cfg_, yield);
    const bool recurse = can_recurse && objective == Objective::kLoss && local.size() > 3 &&
                         (!can_refine || (recursive_ms <= share * busy_ms && unit(rng) < share));
    if (recurse) {
      const double t0 = deadline.elapsed_ms();
      if (unposted) {  // the search must know the start configuration
#ifdef LAGAT_HAVE_REFINE
        local = session->solution();
#endif
        post_local();
      }
      std::uniform_int_distribution<size_t> pick(1, local.size() - 2);
      const size_t at = pick(rng);
      Solution sol = recursive_(local[at], deadline.sub(recursive_limit_ms), rng(), &stop_);
      ++recursive_calls_;
      const double ms = deadline.elapsed_ms() - t0;
      recursive_ms += ms;
      yield.recursive_ms += ms;
      if (sol.empty()) continue;
      // The plan the search can now build at least: our prefix, then the call's plan.
      Solution joined(local.begin(), local.begin() + at);
      joined.insert(joined.end(), sol.begin(), sol.end());
      const int joined_loss = sum_of_loss(joined);  // recursive calls run in the loss phase only
      post(std::move(sol));
      if (joined_loss < local_cost) {  // go on from it at once (the search will merge it too)
        yield.recursive_gain += local_cost - joined_loss;
        local = std::move(joined);
        local_cost = joined_loss;
#ifdef LAGAT_HAVE_REFINE
        if (session) session->reset(local);
#endif
      }
      continue;
    }
#ifdef LAGAT_HAVE_REFINE
    // rc.objective is the phase's objective (a new session starts at the switch).
    if (!session) session = std::make_unique<LnsSession>(ins_, dist_, local, rc);
    const double t0 = deadline.elapsed_ms();
    const LnsStepResult res = session->step(rng, stop);
    ++refine_steps_;
    yield.refine_ms += deadline.elapsed_ms() - t0;
    if (res.accepted && res.cost_after < local_cost) {
      yield.refine_gain += local_cost - res.cost_after;
      local_cost = res.cost_after;
      unposted = true;
    }
    // Hand improvements over at most every 100 ms: merging costs the search time.
    if (unposted && deadline.elapsed_ms() - last_post_ms >= 100) {
      local = session->solution();
      post_local();
    }
#endif
  }
#ifdef LAGAT_HAVE_REFINE
  if (unposted && session) local = session->solution();
#endif
  if (unposted) post(local);
  if (cfg_.depth == 0)
    spdlog::debug(
        "helper {}: recursive {:.0f} loss in {:.0f} ms, refine {:.0f} in {:.0f} ms, share {:.2f}",
        worker, yield.recursive_gain, yield.recursive_ms, yield.refine_gain, yield.refine_ms,
        recursive_share(cfg_, yield));
}

}  // namespace lagat
