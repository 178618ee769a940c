#pragma once
// LaCAM* (Okumura 2023a/b, lacam3 2024): depth-first search over
// configurations; each high-level node lazily generates successors through a
// breadth-first tree of low-level constraints and PIBT (Monte-Carlo: the best
// of several PIBT samples); the explored table (explored_table.hpp) is keyed by
// configuration;
// re-discovering a configuration rewires parents Dijkstra-style, and the search
// keeps going after the first solution (anytime, converging to optimal), helped
// by LNS refinement and recursive LaCAM* calls (see improver.hpp).
// Complete: an exhausted OPEN without a solution means there is none.
#include <atomic>
#include <climits>
#include <cstdint>
#include <deque>
#include <functional>
#include <memory>
#include <random>
#include <vector>

#include "lagat/mapf/config.hpp"
#include "lagat/mapf/dist_table.hpp"
#include "lagat/mapf/instance.hpp"
#include "lagat/search/explored_table.hpp"
#include "lagat/search/hnode.hpp"
#include "lagat/search/pibt.hpp"
#include "lagat/search/preference.hpp"
#include "lagat/search/scatter.hpp"
#include "lagat/search/search_config.hpp"
#include "lagat/search/search_result.hpp"
#include "lagat/util/deadline.hpp"

namespace lagat {

class Planner;

// Called after each new high-level node is created (e.g. LaGAT's deadlock
// detection): may walk node.parent() ancestors, grow their `unguided` sets and
// planner.reopen() them.
class NodeHook {
 public:
  virtual ~NodeHook() = default;
  virtual void on_new_node(Planner& planner, HNode& node) = 0;
};

// What guides one search (its preference and node hook) and owns them.
struct SearchGuide {
  virtual ~SearchGuide() = default;
  PreferenceProvider* preference = nullptr;
  NodeHook* node_hook = nullptr;
};

// Makes the guide of one recursive LaCAM* call of the helpers on `sub` (the
// instance from an intermediate configuration: the same goals, so `dist` serves
// it). Called on a helper's thread, once per call: it must be thread-safe.
using RecursiveGuideFactory =
    std::function<std::unique_ptr<SearchGuide>(const Instance& sub, const DistTable& dist)>;

struct PlannerHooks {
  PreferenceProvider* preference = nullptr;  // nullptr: cost-to-go for everyone
  NodeHook* node_hook = nullptr;
  const std::atomic<bool>* cancel = nullptr;   // stops the search when set
  std::atomic<long long>* progress = nullptr;  // set to the iteration count as each starts
  // Guides the helpers' recursive calls (empty: unguided, as lacam3's).
  RecursiveGuideFactory recursive_guide;
  // Space-utilisation paths already built for these starts, used instead of building
  // them when cfg.scatter is on (the unguided rival shares its guided planner's: on
  // ost003d with 800 agents they take seconds). nullptr: built by the planner.
  std::shared_ptr<const Scatter> scatter;
};

class Planner {
 public:
  // Searches from ins.starts (any collision-free configuration, e.g. DAgger's
  // current one) to ins.goals. `dist` must hold ins.goals' cost-to-go and
  // outlive the planner; it may be shared between planners with equal goals.
  Planner(const Instance& ins, const DistTable& dist, const SearchConfig& cfg, uint64_t seed,
          PlannerHooks hooks = {});
  ~Planner();
  Planner(const Planner&) = delete;
  Planner& operator=(const Planner&) = delete;

  // Runs until the deadline (anytime), the first solution (cfg.star off), or
  // until OPEN is exhausted. Call once.
  SearchResult solve(const Deadline& deadline);

  // A warm start: `plan`, a valid solution of the instance (find_violation finds
  // nothing; e.g. an earlier run's result.txt), becomes the first solution before
  // the search starts, as the rival's would: its configurations join the graph (not
  // OPEN), the helpers start refining it, and no rival is started. Call before solve().
  void set_initial_solution(Solution plan) { initial_ = std::move(plan); }

  // For hooks: forget `node`'s low-level constraints and put it on top of OPEN.
  void reopen(HNode* node);
  const Instance& instance() const { return ins_; }
  const DistTable& dist() const { return dist_; }
  const SearchConfig& config() const { return cfg_; }
  const HNode* goal_node() const { return goal_; }

 private:
  void choose_seed_prior();   // cfg_.refiner_seed_prior: the one trained on this map
  void start_seed_signals();  // cfg_.refiner_seed_signals: MAGAT* for the prior's model features
  void start_search(const Deadline& deadline);
  bool search_loop(const Deadline& deadline);
  void expand(HNode* h, bool front, LNode* constraint, Config* q);
  Solution stop_helpers(const Deadline& deadline);
  void finish_result(const Deadline& deadline, bool stopped_early, Solution helper_best);
  HNode* create_node(Config&& q, HNode* parent);
  bool generate(HNode* h, const LNode& constraint, Config* out);
  void ensure_guidance(HNode* h);
  void rewire(HNode* from, HNode* to);
  void merge_solution(const Solution& plan);
  void merge_improvements();
  void consider(const Solution& plan);
  void publish_if_better();
  void shortcut_best();
  void start_improver(const Deadline& deadline);
  bool refine_only() const;  // cfg.anytime (resolved) is kRefine
  // The LNS helpers the improver runs: cfg.refiner_num, else every thread when they refine
  // alone and all but the search's one otherwise (at least 1).
  int helper_count() const;
  void wait_for_helpers(const Deadline& deadline);
  void update_checkpoints(double now_ms);
  bool on_first_solution(FirstSolutionFrom from, HNode* goal, const Deadline& deadline);
  bool adopt_rival_solution(const Deadline& deadline);
  bool adopt_initial_solution(const Deadline& deadline);
  Solution stop_rival();
  HNode* merge_path(const Solution& plan, bool open_new_nodes);
  Solution backtrack(const HNode* h) const;
  int edge_cost(const Config& a, const Config& b) const;
  int heuristic(const Config& q) const;
  HNode* pick_node();
  bool on_graph_full();
  void restart_graph();
  double graph_bytes() const;

  const Instance& ins_;
  const DistTable& dist_;
  SearchConfig cfg_;
  uint64_t seed_;
  PlannerHooks hooks_;
  std::mt19937_64 rng_;
  std::vector<const int*> rows_;
  std::shared_ptr<const Scatter> scatter_;
  std::vector<std::unique_ptr<Pibt>> pibts_;
  std::vector<Config> samples_;
  std::vector<int> sample_f_;
  ExploredTable explored_;
  std::vector<std::unique_ptr<HNode>> nodes_;
  std::deque<HNode*> open_;
  HNode* root_ = nullptr;
  double graph_budget_bytes_ = 1e300;  // cfg.graph_memory_mb (none: 1e300)
  double guidance_bytes_ = 0;          // guidance kept with the graph's nodes
  long long nodes_dropped_ = 0;        // nodes of the graphs restart_graph() dropped
  HNode* goal_ = nullptr;
  int published_cost_ = -1;  // sum_of_loss of the graph's best, as last told the helpers
  // With cfg.objective = kSoc: the complete solution of lowest SoC seen (graph or helpers).
  Solution best_soc_;
  int best_soc_cost_ = INT_MAX;
  int best_soc_loss_ = INT_MAX;  // its sum_of_loss
  std::unique_ptr<class Improver> improver_;
  std::unique_ptr<class UnguidedRival> rival_;  // cfg.unguided_rival with a preference
  Solution initial_;                            // set_initial_solution's plan (empty: none)
  double longest_iteration_ms_ = 0;             // for the debug log
  SearchResult result_;
  double checkpoint_next_ms_ = 0;
};

// Estimated bytes of one search-graph node with `agents` agents (configuration,
// priorities, order, explored-table entry, constraints; measured 2.1 KB with 128).
double graph_node_bytes(int agents);

// The graph's memory budget in MB that cfg.graph_memory_mb means at a time limit of
// `limit_ms` (resolves -1 = auto: 2 MB per second of the limit, at least 16; 0: none).
double resolved_graph_memory_mb(const SearchConfig& cfg, double limit_ms);

// PIBT samples per expansion that cfg.pibt_num means on `ins` (resolves 0 = auto).
int resolved_pibt_num(const SearchConfig& cfg, const Instance& ins);
// cfg.anytime for `ins`: kRefine with one thread, kAuto as SearchConfig says, else as given.
AnytimeMode resolved_anytime(const SearchConfig& cfg, const Instance& ins);

// One call: plans from ins.starts with a fresh distance table.
SearchResult solve_lacam(const Instance& ins, const SearchConfig& cfg, uint64_t seed,
                         const Deadline& deadline, PlannerHooks hooks = {});

}  // namespace lagat
