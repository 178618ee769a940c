#include "lagat/search/planner.hpp"

#include <spdlog/spdlog.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <chrono>
#include <climits>
#include <thread>

#include "lagat/mapf/solution.hpp"
#include "lagat/search/improver.hpp"
#include "lagat/search/shortcut.hpp"
#include "lagat/search/unguided_rival.hpp"
#include "lagat/util/error.hpp"
#include "lagat/util/heap.hpp"

namespace lagat {

namespace {

uint64_t mix_seed(uint64_t seed, uint64_t k) {
  uint64_t z = seed + 0x9e3779b97f4a7c15ULL * (k + 1);
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

int hardware_threads() { return std::max(1u, std::thread::hardware_concurrency()); }

// The run's threads (cfg.threads, 0: the hardware's).
int run_threads(const SearchConfig& cfg) {
  return cfg.threads > 0 ? cfg.threads : hardware_threads();
}

}  // namespace

Planner::Planner(const Instance& ins, const DistTable& dist, const SearchConfig& cfg, uint64_t seed,
                 PlannerHooks hooks)
    : ins_(ins), dist_(dist), cfg_(cfg), seed_(seed), hooks_(hooks), rng_(mix_seed(seed, 1000003)) {
  cfg_.pibt_num = resolved_pibt_num(cfg_, ins);
  cfg_.anytime = resolved_anytime(cfg_, ins);
  if (cfg_.soc_polish_share < 0)
    cfg_.soc_polish_share = cfg_.anytime == AnytimeMode::kRefine ? 1 : 0.2;
  if (cfg_.refiner_perturb < 0) cfg_.refiner_perturb = cfg_.anytime == AnytimeMode::kRefine ? 1 : 0;
  if (cfg_.refiner_restart_ms < 0)
    cfg_.refiner_restart_ms = cfg_.anytime == AnytimeMode::kRefine ? 2000 : 0;
  if (cfg_.refiner_race_starts < 0)
    cfg_.refiner_race_starts = refine_only() && helper_count() >= 2 ? 4 : 0;
  if (cfg_.depth == 0 && cfg_.refiner_seed_rule == SeedRule::kLearned) choose_seed_prior();
  rows_.resize(ins.num_agents());
  for (int i = 0; i < ins.num_agents(); ++i) rows_[i] = dist.table(i).data();
}

Planner::~Planner() = default;

void Planner::choose_seed_prior() {
  const std::string fp = map_fingerprint(*ins_.grid);
  cfg_.refiner_seed_prior = nullptr;
  for (const auto& prior : cfg_.refiner_seed_priors)
    if (prior && prior->map_fingerprint == fp) {
      cfg_.refiner_seed_prior = prior;
      result_.selector = prior->source;
      return;
    }
  if (cfg_.refiner_seed_prior_named && !cfg_.refiner_seed_priors.empty())
    check_seed_prior_map(*cfg_.refiner_seed_priors.front(), *ins_.grid);  // throws
  cfg_.refiner_seed_rule = SeedRule::kTournament;                         // no prior for this map
}

// After the first solution, so that opening the model does not delay it.
void Planner::start_seed_signals() {
  const std::shared_ptr<const SeedPrior>& prior = cfg_.refiner_seed_prior;
  if (!prior || !prior->uses_model() || !cfg_.refiner_seed_signals_source ||
      cfg_.refiner_seed_signals)
    return;
  cfg_.refiner_seed_signals = cfg_.refiner_seed_signals_source(ins_, prior.get());
  if (cfg_.refiner_seed_signals)
    result_.selector_signals = "magat:" + cfg_.refiner_seed_signals->source();
}

int Planner::edge_cost(const Config& a, const Config& b) const {
  int c = 0;
  const int n = static_cast<int>(a.size());
  for (int i = 0; i < n; ++i) c += (a[i] != ins_.goals[i] || b[i] != ins_.goals[i]);
  return c;
}

int Planner::heuristic(const Config& q) const {
  int h = 0;
  const int n = static_cast<int>(q.size());
  for (int i = 0; i < n; ++i) h += rows_[i][q[i]];
  return h;
}

HNode* Planner::create_node(Config&& q, HNode* parent) {
  const int g = parent == nullptr ? 0 : parent->g() + edge_cost(parent->config(), q);
  const int h = heuristic(q);
  ExploredTable::Entry& entry = explored_.add(std::move(q));
  nodes_.push_back(std::make_unique<HNode>(entry.first, parent, g, h, dist_, rng_));
  HNode* node = nodes_.back().get();
  node->id_ = nodes_dropped_ + static_cast<long long>(nodes_.size()) - 1;
  entry.second = node;
  return node;
}

void Planner::ensure_guidance(HNode* h) {
  if (h->guidance_done) return;
  // Lock-step with the rival, counted in preference calls: call k + 1 waits until the
  // rival has started k iterations. When it has finished first, this one successor
  // is generated unguided and its solution is merged at the next iteration.
  // (A rival races only a search with a preference.)
  if (rival_ != nullptr && !rival_->wait_for(result_.guided_nodes)) return;
  h->guidance_done = true;
  if (hooks_.preference == nullptr) return;
  h->guidance = hooks_.preference->guide(*h);
  if (h->guidance != nullptr)
    guidance_bytes_ += 4.0 * h->guidance->scores.size() + h->guidance->deferred.size() + 64;
  ++result_.guided_nodes;
}

bool Planner::generate(HNode* h, const LNode& constraint, Config* out) {
  ensure_guidance(h);
  const StepPreference pref{h->guidance.get(), &h->unguided};
  const int k_max = static_cast<int>(pibts_.size());
  const int n = ins_.num_agents();
  auto sample = [&](int k) {
    Config& q = samples_[k];
    q.assign(n, kNoVertex);
    for (int d = 0; d < constraint.depth(); ++d) q[constraint.who[d]] = constraint.where[d];
    const bool ok = pibts_[k]->step(h->config(), q, h->order(), pref);
    sample_f_[k] = ok ? edge_cost(h->config(), q) + heuristic(q) : INT_MAX;
  };
  // Once helpers run they own the spare cores; samples then run on this thread.
  const int threads = run_threads(cfg_);
  const bool parallel =
      cfg_.multi_thread && k_max > 1 && threads > 1 && (improver_ == nullptr || threads > 2);
  if (parallel) {
    tbb::parallel_for(0, k_max, sample);
  } else {
    for (int k = 0; k < k_max; ++k) sample(k);
  }
  int best = -1;
  for (int k = 0; k < k_max; ++k)
    if (sample_f_[k] < INT_MAX && (best < 0 || sample_f_[k] < sample_f_[best])) best = k;
  if (best < 0) return false;
  *out = samples_[best];
  return true;
}

void Planner::rewire(HNode* from, HNode* to) {
  from->add_neighbor(to);
  std::deque<HNode*> queue{from};
  while (!queue.empty()) {
    HNode* a = queue.front();
    queue.pop_front();
    for (HNode* b : a->neighbors_) {
      const int g = a->g_ + edge_cost(a->config(), b->config());
      if (g >= b->g_) continue;
      b->g_ = g;
      b->parent_ = a;
      queue.push_back(b);
      if (goal_ != nullptr && b->f() < goal_->f()) open_.push_front(b);
    }
  }
}

HNode* Planner::merge_path(const Solution& plan, bool open_new_nodes) {
  if (plan.empty()) return nullptr;
  HNode* from = explored_.find(plan[0]);
  if (from == nullptr) return nullptr;
  for (size_t t = 1; t < plan.size(); ++t) {
    HNode* to = explored_.find(plan[t]);
    if (to != nullptr) {
      if (to != from) rewire(from, to);
    } else {
      to = create_node(Config(plan[t]), from);
      if (open_new_nodes) open_.push_front(to);
    }
    from = to;
  }
  return from;
}

void Planner::merge_solution(const Solution& plan) {
  if (merge_path(plan, true) != nullptr) ++result_.improvements_applied;
}

void Planner::merge_improvements() {
  std::vector<Solution> sols;
  if (!improver_->take(&sols)) return;
  for (const Solution& s : sols) {
    consider(s);
    merge_solution(s);
  }
  publish_if_better();
}

void Planner::consider(const Solution& plan) {
  if (cfg_.objective != Objective::kSoc || plan.empty() || plan.front() != ins_.starts) return;
  const int c = sum_of_costs(plan);
  if (c < best_soc_cost_) {
    best_soc_cost_ = c;
    best_soc_ = plan;
    best_soc_loss_ = sum_of_loss(plan);
  }
}

void Planner::shortcut_best() {
  if (!cfg_.shortcut || goal_ == nullptr) return;
  const Solution plan = backtrack(goal_);
  const Solution shorter = shortcut(*ins_.grid, plan, cfg_.shortcut_window);
  if (shorter.size() < plan.size()) merge_solution(shorter);
}

void Planner::publish_if_better() {
  if (improver_ == nullptr || goal_ == nullptr || goal_->g() >= published_cost_) return;
  shortcut_best();
  if (cfg_.depth == 0) spdlog::debug("search: cost {} -> {}", published_cost_, goal_->g());
  published_cost_ = goal_->g();
  Solution plan = backtrack(goal_);
  consider(plan);
  improver_->publish(plan, published_cost_);
}

void Planner::start_improver(const Deadline& deadline) {
  if (!cfg_.refiner || !cfg_.multi_thread) return;
  const int threads = helper_count();
  auto recursive = [this](const Config& start, const Deadline& d, uint64_t seed,
                          const std::atomic<bool>* cancel) {
    Instance sub = ins_;
    sub.starts = start;
    SearchConfig c = cfg_;
    c.depth = cfg_.depth + 1;
    c.refiner = false;
    c.multi_thread = false;
    if (cfg_.recursive_pibt_num > 0) c.pibt_num = cfg_.recursive_pibt_num;
    PlannerHooks hk;
    hk.cancel = cancel;
    std::unique_ptr<SearchGuide> guide;
    if (hooks_.recursive_guide) {
      guide = hooks_.recursive_guide(sub, dist_);
      hk.preference = guide->preference;
      hk.node_hook = guide->node_hook;
      c.unguided_rival = false;  // the helper's one thread: no rival beside it
    }
    Solution plan = Planner(sub, dist_, c, seed, hk).solve(d).solution;
    release_free_heap();  // the call's graph, freed: else its pages stay in this thread's arena
    return plan;
  };
  start_seed_signals();
  improver_ =
      std::make_unique<Improver>(ins_, dist_, cfg_, mix_seed(seed_, 77), recursive, refine_only());
  published_cost_ = goal_->g();
  Solution plan = backtrack(goal_);
  consider(plan);
  improver_->start(plan, deadline, threads);
}

void Planner::update_checkpoints(double now_ms) {
  if (cfg_.checkpoints_duration_ms <= 0) return;
  while (now_ms >= checkpoint_next_ms_) {
    // The best loss known: the graph's, or that of the lowest-SoC plan when lower (with
    // refine_only the graph stops at the first solution).
    const int graph = goal_ != nullptr ? goal_->f() : INT_MAX;
    const int best = std::min(graph, best_soc_loss_);
    result_.checkpoints.push_back(best == INT_MAX ? -1 : best);
    if (cfg_.objective == Objective::kSoc)
      result_.checkpoints_soc.push_back(best_soc_cost_ == INT_MAX ? -1 : best_soc_cost_);
    checkpoint_next_ms_ = result_.checkpoints.size() * cfg_.checkpoints_duration_ms;
  }
}

// The first solution is at `goal`: record it, stop the rival, start the helpers.
// Returns true when the search should stop here (cfg.star off).
bool Planner::on_first_solution(FirstSolutionFrom from, HNode* goal, const Deadline& deadline) {
  stop_rival();
  goal_ = goal;
  result_.record_first_solution(from, deadline.elapsed_ms(), goal->g(),
                                static_cast<long long>(nodes_.size()));
  if (cfg_.depth == 0)
    spdlog::debug("search: first solution (from: {}), cost {} at {:.0f} ms", to_string(from),
                  goal->g(), result_.time_initial_ms);
  shortcut_best();
  if (!cfg_.star) return true;
  start_improver(deadline);
  return false;
}

// Stops the rival (if racing), records its counts and returns its solution.
Solution Planner::stop_rival() {
  if (rival_ == nullptr) return {};
  rival_->stop();
  result_.rival_iterations = rival_->result().iterations;
  result_.rival_nodes = rival_->result().high_level_nodes;
  Solution plan = rival_->result().solution;
  rival_.reset();
  release_free_heap();  // the rival's graph
  return plan;
}

// The rival has finished: add its solution to the graph as the first one. Its
// nodes do not go on OPEN, so the guided search goes on from its own frontier
// (reaching one of them later rewires it, as any known configuration).
// False when it found none (it ran out of time, or OPEN: then there is none).
bool Planner::adopt_rival_solution(const Deadline& deadline) {
  const Solution plan = stop_rival();
  const size_t before = nodes_.size();
  HNode* goal = merge_path(plan, false);
  if (goal == nullptr) return false;
  result_.rival_nodes_merged = static_cast<long long>(nodes_.size() - before);
  return on_first_solution(FirstSolutionFrom::kRival, goal, deadline);
}

// A warm start (set_initial_solution): the given plan is the first solution, added to
// the graph like the rival's. Returns true when the search should stop here (star off).
bool Planner::adopt_initial_solution(const Deadline& deadline) {
  if (initial_.empty()) return false;
  HNode* goal = merge_path(initial_, false);
  if (goal == nullptr || goal->h() != 0)
    throw Error("initial solution: it does not lead from the instance's starts to its goals");
  consider(initial_);
  return on_first_solution(FirstSolutionFrom::kInitial, goal, deadline);
}

Solution Planner::backtrack(const HNode* h) const {
  Solution plan;
  for (; h != nullptr; h = h->parent()) plan.push_back(h->config());
  std::reverse(plan.begin(), plan.end());
  return plan;
}

void Planner::reopen(HNode* node) {
  node->reset_constraints();
  open_.push_front(node);
}

HNode* Planner::pick_node() {
  if (goal_ != nullptr && cfg_.random_insert_prob2 > 0 &&
      std::uniform_real_distribution<double>(0, 1)(rng_) < cfg_.random_insert_prob2) {
    if (cfg_.random_insert_init_node) return root_;
    return open_[std::uniform_int_distribution<size_t>(0, open_.size() - 1)(rng_)];
  }
  return open_.front();
}

SearchResult Planner::solve(const Deadline& deadline) {
  // Resolved here, so the helpers' recursive calls inherit the run's budget.
  cfg_.graph_memory_mb = resolved_graph_memory_mb(cfg_, deadline.limit_ms());
  if (cfg_.graph_memory_mb > 0) graph_budget_bytes_ = cfg_.graph_memory_mb * 1e6;
  start_search(deadline);
  const bool stopped_early = adopt_initial_solution(deadline) || search_loop(deadline);
  if (cfg_.depth == 0) spdlog::debug("search: loop ended at {:.0f} ms", deadline.elapsed_ms());
  stop_rival();  // still racing: the deadline (or a cancel) came first
  Solution helper_best = stop_helpers(deadline);
  finish_result(deadline, stopped_early, std::move(helper_best));
  return result_;
}

// The root on OPEN, scatter's paths, the PIBT samplers and the unguided rival.
void Planner::start_search(const Deadline& deadline) {
  update_checkpoints(deadline.elapsed_ms());
  root_ = create_node(Config(ins_.starts), nullptr);
  open_.push_front(root_);
  if (cfg_.scatter && hooks_.scatter != nullptr) {
    scatter_ = hooks_.scatter;
  } else if (cfg_.scatter && !deadline.expired()) {
    auto scatter = std::make_shared<Scatter>(ins_, dist_, cfg_.scatter_margin, mix_seed(seed_, 3));
    scatter->build(deadline.sub(deadline.remaining_ms() / 2));
    scatter_ = std::move(scatter);
    if (cfg_.depth == 0)
      spdlog::debug("search: scatter done at {:.0f} ms, {} collisions", deadline.elapsed_ms(),
                    scatter_->collisions());
  }
  if (cfg_.depth == 0)
    spdlog::debug("search: {} PIBT samples per expansion, objective {}", cfg_.pibt_num,
                  to_string(cfg_.objective));
  for (int k = 0; k < cfg_.pibt_num; ++k) {
    pibts_.push_back(
        std::make_unique<Pibt>(ins_, dist_, mix_seed(seed_, k), cfg_.swap, scatter_.get()));
    if (k > 0) pibts_.back()->set_sample_temperature(cfg_.guided_sample_temperature);
  }
  samples_.assign(cfg_.pibt_num, Config());
  sample_f_.assign(cfg_.pibt_num, INT_MAX);
  if (cfg_.unguided_rival && hooks_.preference != nullptr && initial_.empty() &&
      !deadline.expired()) {
    rival_ = std::make_unique<UnguidedRival>(ins_, dist_, seed_, cfg_.rival_scatter, scatter_);
    rival_->start(deadline);
  }
}

// LaCAM*'s loop until OPEN is empty (exhausted: returns false) or it stops early
// (deadline, cancel, or a first solution with star off: returns true).
bool Planner::search_loop(const Deadline& deadline) {
  LNode constraint;
  Config q;
  double last_ms = deadline.elapsed_ms();
  while (!open_.empty()) {
    if (goal_ != nullptr && improver_ != nullptr && refine_only()) {
      wait_for_helpers(deadline);
      return true;
    }
    const double now_ms = deadline.elapsed_ms();
    longest_iteration_ms_ = std::max(longest_iteration_ms_, now_ms - last_ms);
    last_ms = now_ms;
    if (now_ms >= deadline.limit_ms() ||
        (hooks_.cancel != nullptr && hooks_.cancel->load(std::memory_order_relaxed)))
      return true;
    if (rival_ != nullptr && rival_->finished()) {
      if (adopt_rival_solution(deadline)) return true;
      if (goal_ != nullptr) continue;  // adopted: take the next node
    }
    ++result_.iterations;
    if (hooks_.progress != nullptr)
      hooks_.progress->store(result_.iterations, std::memory_order_release);
    update_checkpoints(now_ms);
    if (improver_ != nullptr && improver_->has_results()) merge_improvements();
    HNode* h = pick_node();
    const bool front = h == open_.front();
    if (goal_ != nullptr && h->f() >= goal_->f()) {
      if (front) open_.pop_front();
      continue;
    }
    if (goal_ == nullptr && h->h() == 0) {  // every agent at its goal
      if (on_first_solution(FirstSolutionFrom::kSearch, h, deadline)) return true;
      continue;
    }
    expand(h, front, &constraint, &q);
    if (graph_bytes() >= graph_budget_bytes_ && !on_graph_full()) return true;
  }
  return false;
}

// The graph holds cfg.graph_memory_mb. Before the first solution it grows on (a plan
// first); after it, the top search starts a fresh graph from its best plan, and a
// recursive call stops (returning false) with the solution it has.
bool Planner::on_graph_full() {
  if (goal_ == nullptr) return cfg_.depth == 0;
  if (cfg_.depth > 0) return false;
  restart_graph();
  return true;
}

// A fresh graph: the start, and the best plan's configurations (not on OPEN), so the
// search goes on from the start as after a warm start. Rewiring has only the new graph
// to work with; the helpers go on undisturbed.
void Planner::restart_graph() {
  const Solution best = backtrack(goal_);
  open_.clear();
  goal_ = root_ = nullptr;  // merge_path's rewiring below must not read the dropped goal
  nodes_dropped_ += static_cast<long long>(nodes_.size());
  nodes_.clear();
  nodes_.shrink_to_fit();
  guidance_bytes_ = 0;
  explored_ = ExploredTable();
  release_free_heap();
  root_ = create_node(Config(ins_.starts), nullptr);
  open_.push_front(root_);
  goal_ = merge_path(best, false);
  // A budget the best plan nearly fills would restart at every step: keep room for
  // three plans' worth of search.
  graph_budget_bytes_ = std::max(graph_budget_bytes_, 4 * graph_bytes());
  ++result_.graph_restarts;
  if (cfg_.depth == 0)
    spdlog::debug("search: graph restarted ({} nodes dropped so far), cost {}", nodes_dropped_,
                  goal_->g());
}

// h's next low-level constraint, its successor configuration, and the successor
// rewired into the graph (known) or created and pushed on OPEN (new).
void Planner::expand(HNode* h, bool front, LNode* constraint, Config* q) {
  if (!h->next_constraint(constraint, *ins_.grid, rng_, &result_.low_level_nodes)) {
    if (front) open_.pop_front();
    return;
  }
  if (!generate(h, *constraint, q)) return;
  if (HNode* known = explored_.find(*q)) {
    rewire(h, known);
    publish_if_better();
    open_.push_front(std::uniform_real_distribution<double>(0, 1)(rng_) >= cfg_.random_insert_prob1
                         ? known
                         : root_);
  } else {
    HNode* node = create_node(std::move(*q), h);
    open_.push_front(node);
    if (hooks_.node_hook != nullptr) hooks_.node_hook->on_new_node(*this, *node);
  }
}

// The graph's estimated size: its nodes, and the guidance kept with them.
double Planner::graph_bytes() const {
  return static_cast<double>(nodes_.size()) * graph_node_bytes(ins_.num_agents()) + guidance_bytes_;
}

bool Planner::refine_only() const { return cfg_.anytime == AnytimeMode::kRefine; }

int Planner::helper_count() const {
  if (cfg_.refiner_num > 0) return cfg_.refiner_num;
  return refine_only() ? run_threads(cfg_) : std::max(1, run_threads(cfg_) - 1);
}

// refine_only: the helpers own every thread; this one keeps the best plan they hand
// over until the deadline (with kSoc without merging it into the graph, which would
// grow it by every new configuration of every plan).
void Planner::wait_for_helpers(const Deadline& deadline) {
  // A plan at the SoC lower bound cannot be beaten: stop there (small instances).
  const int soc_lb = sum_of_costs_lower_bound(ins_, dist_);
  while (!deadline.expired() && !(cfg_.objective == Objective::kSoc && best_soc_cost_ <= soc_lb) &&
         (hooks_.cancel == nullptr || !hooks_.cancel->load(std::memory_order_relaxed))) {
    update_checkpoints(deadline.elapsed_ms());
    if (!improver_->has_results()) {
      const double ms = std::clamp(deadline.remaining_ms(), 0.0, 2.0);
      std::this_thread::sleep_for(std::chrono::duration<double, std::milli>(ms));
      continue;
    }
    if (cfg_.objective != Objective::kSoc) {
      merge_improvements();
      continue;
    }
    std::vector<Solution> sols;
    improver_->take(&sols);
    for (const Solution& s : sols) consider(s);
  }
}

// Joins the helpers. Returns the answer when it is not the graph's best path: with
// kLoss a helper's last word that beats the graph, with kSoc the lowest-SoC complete
// solution seen (empty: the graph's).
Solution Planner::stop_helpers(const Deadline& deadline) {
  Solution helper_best;
  if (improver_ == nullptr) return helper_best;
  improver_->stop();
  if (cfg_.depth == 0) spdlog::debug("search: helpers joined at {:.0f} ms", deadline.elapsed_ms());
  // No more merging (it would cost time past the deadline): keep the best
  // complete solution handed over since the last merge, if it beats the graph.
  std::vector<Solution> late;
  improver_->take(&late);
  if (cfg_.objective == Objective::kSoc) {
    if (goal_ != nullptr) consider(backtrack(goal_));
    for (const Solution& s : late) consider(s);
    helper_best = std::move(best_soc_);
  } else {
    int best = goal_ != nullptr ? goal_->g() : INT_MAX;
    for (Solution& s : late)
      if (!s.empty() && s.front() == ins_.starts && sum_of_loss(s) < best) {
        best = sum_of_loss(s);
        helper_best = std::move(s);
      }
  }
  result_.refine_steps = improver_->refine_steps();
  result_.recursive_calls = improver_->recursive_calls();
  result_.refine_conflicts = improver_->shared_conflicts();
  result_.refine_restarts = improver_->refine_restarts();
  return helper_best;
}

void Planner::finish_result(const Deadline& deadline, bool stopped_early, Solution helper_best) {
  result_.exhausted = !stopped_early && open_.empty();
  update_checkpoints(deadline.elapsed_ms());
  result_.high_level_nodes = nodes_dropped_ + static_cast<long long>(nodes_.size());
  result_.low_level_nodes +=
      result_.high_level_nodes;  // every node starts with an empty constraint
  if (!helper_best.empty()) {
    result_.cost = sum_of_loss(helper_best);
    result_.solution = std::move(helper_best);
  } else if (goal_ != nullptr) {
    result_.solution = backtrack(goal_);
    result_.cost = goal_->g();
  }
  result_.elapsed_ms = deadline.elapsed_ms();
  if (cfg_.depth == 0)
    spdlog::debug(
        "search: done at {:.0f} ms: {} iterations (longest {:.1f} ms), {} nodes, {} refine steps, "
        "{} recursive calls, {} merged",
        result_.elapsed_ms, result_.iterations, longest_iteration_ms_, result_.high_level_nodes,
        result_.refine_steps, result_.recursive_calls, result_.improvements_applied);
}

namespace {
bool crowded(const SearchConfig& cfg, const Instance& ins) {
  const int free_cells = ins.grid->num_vertices();
  return free_cells > 0 && ins.num_agents() >= cfg.crowded_density * free_cells;
}
}  // namespace

double graph_node_bytes(int agents) { return 12.0 * agents + 640.0; }

double resolved_graph_memory_mb(const SearchConfig& cfg, double limit_ms) {
  if (cfg.graph_memory_mb >= 0) return cfg.graph_memory_mb;
  return std::max(16.0, 2.0 * limit_ms / 1000.0);
}

int resolved_pibt_num(const SearchConfig& cfg, const Instance& ins) {
  if (cfg.pibt_num > 0) return cfg.pibt_num;
  const bool narrow = ins.grid->corridor_share() >= cfg.narrow_share;
  return crowded(cfg, ins) || narrow ? 1 : 10;
}

AnytimeMode resolved_anytime(const SearchConfig& cfg, const Instance& ins) {
  if (run_threads(cfg) == 1) return AnytimeMode::kRefine;  // one thread: no search beside
  if (cfg.anytime != AnytimeMode::kAuto) return cfg.anytime;
  return crowded(cfg, ins) ? AnytimeMode::kSearch : AnytimeMode::kRefine;
}

SearchResult solve_lacam(const Instance& ins, const SearchConfig& cfg, uint64_t seed,
                         const Deadline& deadline, PlannerHooks hooks) {
  const DistTable dist(ins);
  Planner planner(ins, dist, cfg, seed, hooks);
  return planner.solve(deadline);
}

}  // namespace lagat
