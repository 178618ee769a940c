#include "lagat/search/improver.hpp"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <climits>
#include <memory>
#include <random>

#include "lagat/mapf/solution.hpp"
#include "lagat/refine/lns.hpp"
#include "lagat/refine/refiner.hpp"
#include "lagat/refine/shared_incumbent.hpp"

namespace lagat {

FreshPlanSlot::FreshPlanSlot(std::atomic<int>* running, int at_once) {
  int n = running->load();
  while (at_once <= 0 || n < at_once) {
    if (running->compare_exchange_weak(n, n + 1)) {
      running_ = running;
      return;
    }
  }
}

FreshPlanSlot& FreshPlanSlot::operator=(FreshPlanSlot&& other) noexcept {
  std::swap(running_, other.running_);
  return *this;
}

FreshPlanSlot::~FreshPlanSlot() {
  if (running_ != nullptr) running_->fetch_sub(1);
}

Improver::Improver(const Instance& ins, const DistTable& dist, const SearchConfig& cfg,
                   uint64_t seed, RecursiveCall recursive, bool refine_only)
    : ins_(ins),
      dist_(dist),
      cfg_(cfg),
      seed_(seed),
      recursive_(std::move(recursive)),
      refine_only_(refine_only) {}

Improver::~Improver() { stop(); }

void Improver::start(const Solution& best, const Deadline& deadline, int threads) {
  publish(best, sum_of_loss(best));
  helpers_ = threads;
  for (int k = 0; k < threads; ++k) threads_.emplace_back(&Improver::run, this, k, deadline);
}

void Improver::publish(const Solution& best, int loss) {
  std::lock_guard<std::mutex> lock(mu_);
  if (best_.empty() || loss < best_loss_) {
    best_ = best;
    best_loss_ = loss;
    ++best_version_;
  }
  offer_soc(best);
}

// The SoC phase's shared incumbent: the lowest-SoC complete plan published or posted.
void Improver::offer_soc(const Solution& plan) {
  if (cfg_.objective != Objective::kSoc || plan.empty() || plan.front() != ins_.starts) return;
  const int c = sum_of_costs(plan);
  if (soc_best_.empty() || c < soc_best_cost_) {
    soc_best_ = plan;
    soc_best_cost_ = c;
    ++soc_best_version_;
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
  offer_soc(sol);
  results_.push_back(std::move(sol));
  pending_ = true;
}

SharedIncumbent* Improver::join_shared(const Solution& plan) {
  std::lock_guard<std::mutex> lock(mu_);
  if (shared_ == nullptr) {
    const bool theirs = !soc_best_.empty() && soc_best_cost_ < sum_of_costs(plan);
    shared_ = std::make_unique<SharedIncumbent>(theirs ? soc_best_ : plan, Objective::kSoc);
  }
  return shared_.get();
}

long long Improver::shared_conflicts() const {
  std::lock_guard<std::mutex> lock(mu_);
  return shared_ != nullptr ? shared_->conflicts() : 0;
}

void Improver::stop() {
  stop_ = true;
  for (auto& t : threads_) t.join();
  threads_.clear();
}

std::vector<int> race_round_sizes(int starts) {
  std::vector<int> sizes;
  for (int n = starts; n > 1; n = (n + 1) / 2) sizes.push_back(n);
  return sizes;
}

double recursive_share(const SearchConfig& cfg, const HelperYield& y) {
  if (!cfg.recursive_adaptive || y.recursive_ms <= 0 || y.refine_ms <= 0) return cfg.recursive_rate;
  // Loss removed per ms; the +1 keeps a kind that has removed nothing yet in play.
  const double rec = (y.recursive_gain + 1) / y.recursive_ms;
  const double ref = (y.refine_gain + 1) / y.refine_ms;
  const double hi = std::max(cfg.recursive_rate, cfg.recursive_rate_max);
  return std::clamp(rec / (rec + ref), cfg.recursive_rate, hi);
}

// One helper thread: the best solution it knows (`local`, ahead of what the search
// was told while `unposted`), its LNS session and the split between the two kinds
// of job. The helper works on the loss (as lacam3's) until, with cfg.objective =
// kSoc, the last soc_polish_share of the time: then it refines the SoC of the best
// solution by LNS only (recursive calls search on the loss).
class Improver::Helper {
 public:
  Helper(Improver& owner, int worker, const Deadline& deadline)
      : o_(owner),
        worker_(worker),
        deadline_(deadline),
        rng_(owner.seed_ * 0x9e3779b97f4a7c15ULL + 7919ULL * (worker + 1)),
        can_recurse_(owner.cfg_.depth < 1 && owner.cfg_.recursive_rate > 0 && owner.recursive_),
        polish_from_ms_(owner.cfg_.objective == Objective::kSoc
                            ? deadline.limit_ms() * (1 - owner.cfg_.soc_polish_share)
                            : Deadline::kNoLimit),
        recursive_limit_ms_(std::min(owner.cfg_.recursive_time_limit_ms,
                                     owner.cfg_.recursive_time_share * deadline.limit_ms())),
        stop_{&deadline, &owner.stop_} {
    rc_.max_group_size = owner.cfg_.refiner_group_size;
    rc_.min_group_size = owner.cfg_.refiner_min_group_size;
    rc_.sipp_max_nodes = owner.cfg_.refiner_sipp_max_nodes;
    rc_.neighborhood = owner.cfg_.refiner_neighborhood;
    rc_.group_size_rule = owner.cfg_.refiner_size_rule;
    rc_.seed_rule = owner.cfg_.refiner_seed_rule;
    rc_.seed_top_k = owner.cfg_.refiner_seed_top_k;
    rc_.walk_rule = owner.cfg_.refiner_walk;
    rc_.replan_order = owner.cfg_.refiner_order;
    rc_.seed_prior = owner.cfg_.refiner_seed_prior;
    rc_.seed_signals = owner.cfg_.refiner_seed_signals;
    rc_.replan_orders = owner.cfg_.refiner_orders;
    rc_.perturb_share = owner.cfg_.refiner_perturb;
    rc_.perturb_after = owner.cfg_.refiner_perturb_after;
    rc_.stall_group_size = owner.cfg_.refiner_stall_group_size;
    rc_.stall_steps = owner.cfg_.refiner_stall_steps;
    last_post_ms_ = started_ms_ = basin_started_ms_ = basin_gain_ms_ = deadline.elapsed_ms();
  }

  void run() {
    while (!o_.stop_ && !deadline_.expired()) {
      adopt_search_best();
      if (objective_ == Objective::kLoss && have_local_ &&
          deadline_.elapsed_ms() >= polish_from_ms_) {
        start_polish();
        continue;  // adopt the shared SoC incumbent first
      }
      if (recurse_now())
        recursive_job();
      else
        refine_job();
    }
    if (unposted_) post_local();
    if (o_.cfg_.depth == 0)
      spdlog::debug(
          "helper {}: recursive {:.0f} loss in {:.0f} ms, refine {:.0f} in {:.0f} ms, share {:.2f}",
          worker_, yield_.recursive_gain, yield_.recursive_ms, yield_.refine_gain, yield_.refine_ms,
          recursive_share(o_.cfg_, yield_));
  }

 private:
  // The SoC phase: hand over what the loss phase found, then LNS on the SoC.
  // With refine_only and several helpers they refine one SharedIncumbent together.
  void start_polish() {
    if (unposted_) post_local();
    rc_.objective = Objective::kSoc;
    session_.reset();
    objective_ = Objective::kSoc;
    local_cost_ = solution_cost(local_, objective_);
    seen_version_ = 0;  // look at the shared SoC incumbent
    if (o_.refine_only_ && o_.helpers_ > 1 && o_.cfg_.refiner_share) {
      shared_ = o_.join_shared(local_);
      local_ = shared_->snapshot(&shared_seen_);
      local_cost_ = solution_cost(local_, objective_);
    }
  }

  // Takes the search's best solution when it is better than the helper's own; in the
  // SoC phase the best any helper has posted (helpers refine one shared incumbent).
  void adopt_search_best() {
    if (shared_ != nullptr) return;  // the shared incumbent is the best there is
    if (keeps_own_trajectory()) return;
    std::lock_guard<std::mutex> lock(o_.mu_);
    if (objective_ == Objective::kSoc) {
      if (o_.soc_best_version_ == seen_version_) return;
      seen_version_ = o_.soc_best_version_;
      if (have_local_ && o_.soc_best_cost_ >= local_cost_) return;
      adopt(o_.soc_best_, o_.soc_best_cost_);
      return;
    }
    if (o_.best_version_ == seen_version_) return;
    seen_version_ = o_.best_version_;
    const int c =
        objective_ == Objective::kLoss ? o_.best_loss_ : solution_cost(o_.best_, objective_);
    if (have_local_ && c >= local_cost_) return;
    adopt(o_.best_, c);
  }

  // In the SoC phase a helper goes on with its own plan rather than adopt another's
  // better one: always with refiner_independent or once it has restarted (its fresh
  // trajectories are draws of their own), and with refiner_adopt_after_ms while its
  // trajectory improved less than that long ago.
  bool keeps_own_trajectory() const {
    if (!have_local_ || objective_ != Objective::kSoc) return false;
    if (o_.cfg_.refiner_independent || restarted_ || racing()) return true;
    const double ms = o_.cfg_.refiner_adopt_after_ms;
    return ms > 0 && deadline_.elapsed_ms() - trajectory_improved_ms_ < ms;
  }

  void adopt(const Solution& plan, int cost) {
    have_local_ = true;
    local_ = plan;
    local_cost_ = cost;
    unposted_ = false;
    trajectory_cost_ = INT_MAX;  // a new trajectory, from this plan
    trajectory_improved_ms_ = deadline_.elapsed_ms();
    if (session_) session_->reset(local_);
  }

  // lacam3 draws "recursive call or refinement" per job, but a recursive call
  // runs up to its full limit while an LNS step takes milliseconds: here
  // recursive_rate is the share of this helper's time, drawn at random.
  bool recurse_now() {
    if (!can_recurse_ || objective_ != Objective::kLoss || local_.size() <= 3) return false;
    const double busy_ms = deadline_.elapsed_ms() - started_ms_;
    const double share = recursive_share(o_.cfg_, yield_);
    return recursive_ms_ <= share * busy_ms && unit_(rng_) < share;
  }

  // A recursive LaCAM* from a random intermediate configuration of `local_`.
  void recursive_job() {
    const double t0 = deadline_.elapsed_ms();
    if (unposted_) post_local();  // the search must know the start configuration
    std::uniform_int_distribution<size_t> pick(1, local_.size() - 2);
    const size_t at = pick(rng_);
    Solution sol = o_.recursive_(local_[at], deadline_.sub(recursive_limit_ms_), rng_(), &o_.stop_);
    ++o_.recursive_calls_;
    const double ms = deadline_.elapsed_ms() - t0;
    recursive_ms_ += ms;
    yield_.recursive_ms += ms;
    if (sol.empty()) return;
    // The plan the search can now build at least: our prefix, then the call's plan.
    Solution joined(local_.begin(), local_.begin() + at);
    joined.insert(joined.end(), sol.begin(), sol.end());
    const int joined_loss = sum_of_loss(joined);  // recursive calls run in the loss phase only
    o_.post(std::move(sol));
    if (joined_loss < local_cost_) {  // go on from it at once (the search will merge it too)
      yield_.recursive_gain += local_cost_ - joined_loss;
      local_ = std::move(joined);
      local_cost_ = joined_loss;
      if (session_) session_->reset(local_);
    }
  }

  // One LNS step (rc_.objective is the phase's: a new session starts at the switch).
  void refine_job() {
    if (!session_) session_ = std::make_unique<LnsSession>(o_.ins_, o_.dist_, local_, rc_);
    const double t0 = deadline_.elapsed_ms();
    if (shared_ != nullptr) shared_->sync(session_.get(), &shared_seen_);
    set_temperature();
    if (race_turn_over() && next_race_turn()) return;
    if (restart_due() && restart()) return;
    LnsStepResult res = session_->step(rng_, stop_);
    ++o_.refine_steps_;
    if (shared_ != nullptr && res.accepted) {
      if (!shared_->commit(session_.get(), shared_seen_)) res.accepted = false;
      res.cost_after = shared_->cost();
    }
    yield_.refine_ms += deadline_.elapsed_ms() - t0;
    if (res.accepted && res.cost_after < trajectory_cost_) {
      trajectory_cost_ = res.cost_after;
      trajectory_improved_ms_ = basin_gain_ms_ = deadline_.elapsed_ms();
    }
    if (res.accepted && res.cost_after < local_cost_) {
      yield_.refine_gain += local_cost_ - res.cost_after;
      local_cost_ = res.cost_after;
      unposted_ = true;
      if (best_kept_in_local()) local_ = session_->solution();  // the session may move off it
    }
    // Hand improvements over at most every 100 ms: merging costs the search time.
    if (unposted_ && deadline_.elapsed_ms() - last_post_ms_ >= 100) post_local();
  }

  // Restarts (refine_only, SoC phase, own session): the trajectory has not improved
  // for refiner_restart_ms, and there is time for a new one to get somewhere: twice
  // that, and as long as the present basin took to its last gain (a plan still going
  // down late in the limit, as on the dense 128-agent maps, is not given up). A helper
  // whose restart found no plan in its budget does not try again: where a first solution
  // takes longer than that (den520d with 800 agents: seconds), every try is lost time.
  bool restart_due() const {
    const double ms = o_.cfg_.refiner_restart_ms;
    if (ms <= 0 || restart_failed_ || !fresh_plans_allowed() || racing()) return false;
    const double now = deadline_.elapsed_ms();
    const double converged_in = basin_gain_ms_ - basin_started_ms_;
    return now - trajectory_improved_ms_ >= ms &&
           deadline_.remaining_ms() >= std::max(2 * ms, converged_in);
  }

  // Restarts and the start race draw fresh plans: refine_only, the SoC phase, the
  // helper's own session.
  bool fresh_plans_allowed() const {
    return o_.refine_only_ && objective_ == Objective::kSoc && shared_ == nullptr && o_.recursive_;
  }

  // A fresh plan of the instance: a recursive LaCAM* call from the starts with the
  // restart budget; empty when it finds none in it. The caller holds a FreshPlanSlot.
  Solution fresh_plan() {
    const double b = o_.cfg_.refiner_restart_budget_ms;
    // The default: 600 ms (at most 2% of the limit) shared by the helpers.
    const double budget =
        b >= 0 ? b : std::min(600.0, 0.02 * deadline_.limit_ms()) / std::max(1, o_.helpers_);
    ++o_.recursive_calls_;
    return o_.recursive_(o_.ins_.starts, deadline_.sub(budget), rng_(), &o_.stop_);
  }

  // A place among the helpers searching a fresh plan; not held when they are all taken:
  // the caller refines on and asks again at its next step.
  FreshPlanSlot fresh_plan_slot() {
    return FreshPlanSlot(&o_.fresh_plans_running_, o_.cfg_.refiner_fresh_plans_at_once);
  }

  // A fresh plan of the instance, refined from now on; the best plan seen stays in local_.
  // False (nothing done) when the fresh-plan slot is taken.
  bool restart() {
    const FreshPlanSlot slot = fresh_plan_slot();
    if (!slot.held()) return false;
    if (unposted_) post_local();
    Solution fresh = fresh_plan();
    trajectory_improved_ms_ = deadline_.elapsed_ms();
    if (fresh.empty()) {
      restart_failed_ = true;
      return true;
    }
    basin_started_ms_ = basin_gain_ms_ = trajectory_improved_ms_;
    ++o_.refine_restarts_;
    restarted_ = true;
    session_->reset(fresh);
    trajectory_cost_ = session_->cost();
    take_if_best();
    return true;
  }

  // The start race (refiner_race_starts > 1): successive halving over the helper's first
  // plan and fresh ones. A round gives each candidate left an equal turn of
  // refiner_race_share of the limit / the rounds; at its end the better half (rounded up)
  // go on to the next. race_ holds each candidate's plan as its last turn left it.
  bool racing() const { return race_on_; }
  bool race_turn_over() {
    if (race_done_ || o_.cfg_.refiner_race_starts < 2) return false;
    if (!fresh_plans_allowed()) return false;
    const double now = deadline_.elapsed_ms();
    if (!race_on_) {  // the first turn: the plan the helper has now
      race_on_ = true;
      race_turn_from_ms_ = now;
      race_round_size_ = o_.cfg_.refiner_race_starts;
      race_rounds_ = static_cast<int>(race_round_sizes(race_round_size_).size());
      return false;
    }
    const double turn_ms =
        o_.cfg_.refiner_race_share * deadline_.limit_ms() / (race_rounds_ * race_round_size_);
    return now - race_turn_from_ms_ >= turn_ms;
  }

  // The next candidate's turn; false (nothing done) when it is a fresh plan and the
  // fresh-plan slot is taken: the present candidate's turn goes on.
  bool next_race_turn() {
    FreshPlanSlot slot;
    if (race_turn_draws_fresh_plan()) {
      slot = fresh_plan_slot();
      if (!slot.held()) return false;
    }
    RaceEntry done{session_->solution(), session_->cost()};
    if (race_at_ < race_.size())
      race_[race_at_] = std::move(done);
    else
      race_.push_back(std::move(done));
    ++race_at_;
    if (race_at_ == static_cast<size_t>(race_round_size_)) {  // the round is over
      std::stable_sort(race_.begin(), race_.end(), RaceEntry::lower_cost);
      race_round_size_ = (race_round_size_ + 1) / 2;
      race_.resize(race_round_size_);
      race_at_ = 0;
      if (race_round_size_ == 1) {
        end_race();
        return true;
      }
    }
    if (race_at_ < race_.size()) {
      session_->reset(race_[race_at_].plan);
    } else {  // the first round draws its candidates as it goes
      Solution fresh = fresh_plan();
      if (fresh.empty()) {  // no plan in the budget: race what there is
        end_race();
        return true;
      }
      session_->reset(fresh);
    }
    take_if_best();
    race_turn_from_ms_ = deadline_.elapsed_ms();
    return true;
  }

  // Whether the next turn is a new candidate's (the first round draws them as it goes).
  bool race_turn_draws_fresh_plan() const {
    const size_t next = race_at_ + 1;
    return next < static_cast<size_t>(race_round_size_) && next >= race_.size();
  }

  // The race's best plan becomes the helper's trajectory (adopting goes on from here).
  void end_race() {
    session_->reset(std::min_element(race_.begin(), race_.end(), RaceEntry::lower_cost)->plan);
    race_.clear();
    race_on_ = false;
    race_done_ = true;
    take_if_best();  // from now on local_ is the session's plan, taken when posted
    trajectory_cost_ = session_->cost();
    trajectory_improved_ms_ = basin_started_ms_ = basin_gain_ms_ = deadline_.elapsed_ms();
  }

  // The session's plan, just reset (a restart, a race turn), when it is better than the
  // best the helper has.
  void take_if_best() {
    if (session_->cost() >= local_cost_) return;
    local_ = session_->solution();
    local_cost_ = session_->cost();
    unposted_ = true;
  }

  // Annealing (SoC phase, own session): sets this step's temperature, T0 falling
  // linearly from the phase's start to 0 at the deadline.
  bool annealing() const {
    return o_.cfg_.refiner_temperature > 0 && objective_ == Objective::kSoc && shared_ == nullptr;
  }
  void set_temperature() {
    if (!annealing()) return;
    const double t0 = o_.cfg_.refiner_temperature;
    const double from = std::max(started_ms_, polish_from_ms_);
    const double span = deadline_.limit_ms() - from;
    const double left = span > 0 ? (deadline_.limit_ms() - deadline_.elapsed_ms()) / span : 0;
    session_->set_temperature(t0 * std::clamp(left, 0.0, 1.0));
  }

  // Annealing and restarts move the session off the best plan it found, so the best is
  // copied into local_ as it is found; otherwise local_ is the session's plan, taken
  // when posted.
  bool best_kept_in_local() const { return annealing() || restarted_ || racing(); }

  // Posts the helper's solution (the session's paths when it is ahead of `local_`;
  // annealing keeps its best in `local_` as it finds it).
  void post_local() {
    if (shared_ != nullptr)
      local_ = shared_->solution();
    else if (session_ && !best_kept_in_local())
      local_ = session_->solution();
    o_.post(local_);
    unposted_ = false;
    last_post_ms_ = deadline_.elapsed_ms();
  }

  Improver& o_;
  const int worker_;
  const Deadline& deadline_;
  std::mt19937_64 rng_;
  std::uniform_real_distribution<double> unit_{0.0, 1.0};
  const bool can_recurse_;
  const double polish_from_ms_;
  const double recursive_limit_ms_;
  const StopCondition stop_;
  RefinerConfig rc_;
  std::unique_ptr<LnsSession> session_;  // paths + collision table, kept across steps
  SharedIncumbent* shared_ = nullptr;    // refine_only with several helpers: the plan
  uint64_t shared_seen_ = 0;             // ... version the session is synced to
  Objective objective_ = Objective::kLoss;
  Solution local_;
  int local_cost_ = 0;         // in objective_
  uint64_t seen_version_ = 0;  // of the owner's best_
  bool have_local_ = false;
  bool unposted_ = false;
  double last_post_ms_ = 0, started_ms_ = 0;
  double recursive_ms_ = 0;  // time spent in recursive calls
  HelperYield yield_;        // what each kind of job has removed so far
  // The session's own trajectory since its last (re)start: its best cost and when it
  // last improved (restarts); restarted_: local_ holds the best, not the session.
  int trajectory_cost_ = INT_MAX;
  double trajectory_improved_ms_ = 0;
  // The basin (the plan refined since the helper began or last restarted): when it
  // began and when it last lowered the trajectory's cost.
  double basin_started_ms_ = 0, basin_gain_ms_ = 0;
  bool restarted_ = false;
  bool restart_failed_ = false;  // a restart found no plan in its budget: no more
  // The start race: the candidates' plans and costs, the one whose turn it is, the
  // round's size, the rounds and when the turn began.
  struct RaceEntry {
    Solution plan;
    int cost = 0;
    static bool lower_cost(const RaceEntry& a, const RaceEntry& b) { return a.cost < b.cost; }
  };
  std::vector<RaceEntry> race_;
  size_t race_at_ = 0;
  int race_round_size_ = 0, race_rounds_ = 0;
  double race_turn_from_ms_ = 0;
  bool race_on_ = false, race_done_ = false;
};

void Improver::run(int worker, Deadline deadline) { Helper(*this, worker, deadline).run(); }

}  // namespace lagat
