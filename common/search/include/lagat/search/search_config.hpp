#pragma once
// Switches of the LaCAM* search, one per lacam3 enhancement (defaults = lacam3's
// defaults). Passed by value to every planner: no global flags.
#include <functional>
#include <memory>
#include <vector>

#include "lagat/mapf/solution.hpp"
#include "lagat/refine/refiner.hpp"

namespace lagat {

// What runs after the first solution (lagat's addition). kRefine: every thread refines it
// by LNS and the LaCAM* graph search stops expanding (its memory stays that of the first
// solution's graph). kSearch: lacam3's way, the graph search goes on beside helpers (LNS
// and recursive LaCAM*) whose plans it merges. kAuto: kSearch on crowded instances (the
// agents fill at least crowded_density of the free cells), where recursive LaCAM*
// shortens a first plan of makespan ~1600 far faster than LNS, else kRefine
// (docs/search.md, docs/peers.md).
enum class AnytimeMode { kAuto, kRefine, kSearch };

struct SearchConfig {
  bool star = true;          // LaCAM*: keep searching after the first solution (anytime)
  bool swap = true;          // lacam3's swap operation inside PIBT
  bool multi_thread = true;  // Monte-Carlo samples in parallel (TBB) and helper threads
  // Threads for the whole run, search and helpers together (0: the hardware's). With one,
  // that thread refines after the first solution (as AnytimeMode::kRefine).
  int threads = 0;
  // Monte-Carlo configuration generation: PIBT samples per expansion. 0 = auto:
  // lacam3's 10, but plain PIBT (1) when the agents fill at least
  // crowded_density of the free cells, or when at least narrow_share of the free
  // cells are corridor cells (Grid::corridor_share): there the lowest-f of ten
  // samples is greedy and makes longer plans (docs/search.md; lagat's addition).
  int pibt_num = 0;
  double crowded_density = 0.6;
  double narrow_share = 0.5;
  // With a PreferenceProvider: samples 1..pibt_num-1 draw guided agents' candidate
  // orders from the model's probabilities at this temperature (Pibt::
  // set_sample_temperature); sample 0 stays the model's sorted order. 0: all sorted.
  double guided_sample_temperature = 0;
  bool scatter = true;      // space-utilisation optimisation (SUO)
  int scatter_margin = 10;  // SUO allows paths up to dist + margin
  bool refiner = true;      // anytime improvement helpers (LNS refinement + recursive LaCAM*)
  int refiner_num = 0;      // helper threads; 0 = one per spare thread (kRefine: every thread)
  AnytimeMode anytime = AnytimeMode::kAuto;
  // With kRefine and two or more helpers in the SoC phase: true, they refine one
  // SharedIncumbent (shared_incumbent.hpp); false, each its own copy, adopting the best
  // any helper posts (every 100 ms), which measured better (docs/peers.md).
  bool refiner_share = false;
  // Refinement with several helpers, each its own copy: they never adopt each other's
  // plans, so each stays in its own part of the search space (a portfolio; the answer
  // is the best any found). Off: a helper adopts a better plan another posted.
  bool refiner_independent = false;
  // LNS: agents replanned together (at most), and SIPP's label budget per replanned
  // agent; the defaults are RefinerConfig's (8, MAPF-LNS's; 1e6).
  int refiner_group_size = RefinerConfig{}.max_group_size;
  int refiner_min_group_size = RefinerConfig{}.min_group_size;  // capped at the largest
  long long refiner_sipp_max_nodes = RefinerConfig{}.sipp_max_nodes;
  // LNS group choice (RefinerConfig's: neighborhood.hpp): destroy heuristic, group size
  // rule, and agent-walk's seed rule with its top-K.
  Neighborhood refiner_neighborhood = RefinerConfig{}.neighborhood;
  GroupSizeRule refiner_size_rule = RefinerConfig{}.group_size_rule;
  SeedRule refiner_seed_rule = RefinerConfig{}.seed_rule;
  int refiner_seed_top_k = RefinerConfig{}.seed_top_k;
  WalkRule refiner_walk = RefinerConfig{}.walk_rule;
  ReplanOrder refiner_order = RefinerConfig{}.replan_order;
  // --refiner-seed-rule learned: the learned seed priors at hand (--seed-prior); the
  // planner gives the refinement the one trained on the instance's map
  // (refiner_seed_prior). None trained on it: an error when the prior was named
  // (refiner_seed_prior_named), else the refinement uses the tournament rule.
  std::vector<std::shared_ptr<const SeedPrior>> refiner_seed_priors;
  bool refiner_seed_prior_named = false;
  std::shared_ptr<const SeedPrior> refiner_seed_prior;
  // For a prior that uses MAGAT*'s features (SeedPrior::uses_model): starts the model
  // beside the refinement on an instance (ModelSignalWorker, lagat/guidance) and returns
  // the board its signals are read from; unset: those features stay unknown (the
  // prior's training means). The planner puts the instance's board in
  // refiner_seed_signals.
  std::function<std::shared_ptr<SeedSignalBoard>(const Instance&, const SeedPrior*)>
      refiner_seed_signals_source;
  std::shared_ptr<SeedSignalBoard> refiner_seed_signals;
  // LNS on the SoC with simulated annealing: the starting temperature (in SoC units;
  // LnsSession::set_temperature), falling linearly to 0 at the deadline; 0: greedy.
  double refiner_temperature = 0;
  // LNS: replans of each group in new random orders, the best kept (RefinerConfig's).
  int refiner_orders = RefinerConfig{}.replan_orders;
  // LNS: share of steps forced off a point of a member's old path
  // (RefinerConfig::perturb_share). -1 (the default): every step when the helpers
  // refine alone (AnytimeMode::kRefine), none when the graph search runs beside them, as
  // measured (docs/refine.md, "Perturbed steps"); RefinerConfig's 0 keeps LnsSession's
  // steps plain.
  double refiner_perturb = -1;
  // ... only once this many of a helper's steps in a row lowered nothing (RefinerConfig's).
  int refiner_perturb_after = RefinerConfig{}.perturb_after;
  // LNS: after this many of a helper's steps in a row without gain, groups of
  // refiner_group_size..refiner_stall_group_size until a gain (RefinerConfig's; 0: off).
  int refiner_stall_group_size = RefinerConfig{}.stall_group_size;
  int refiner_stall_steps = RefinerConfig{}.stall_steps;
  // With --anytime refine: a helper whose own trajectory has not improved for this
  // long (ms; 0: never) starts again from a fresh LaCAM* plan of the instance (a
  // recursive call from the starts), keeping the best plan it has seen, and from then
  // on keeps its own trajectories (no adopting). -1 (the default): 2000 when the
  // helpers refine alone (AnytimeMode::kRefine), 0 when the graph search runs beside.
  double refiner_restart_ms = -1;
  // ... the fresh plan's budget (ms): LaCAM* from the starts for this long (no solution in
  // it: the trajectory goes on); -1: min(600, 2% of the time limit) / the helpers.
  double refiner_restart_budget_ms = -1;
  // Several helpers, each its own copy (SoC phase): a helper adopts a better plan another
  // posted only once its own trajectory has not improved for this long (ms); 0: at once.
  double refiner_adopt_after_ms = 0;
  // With --anytime refine: the start race. Each helper's first plan and
  // refiner_race_starts - 1 fresh LaCAM* plans (recursive calls from the starts, each with
  // refiner_restart_budget_ms's budget) are refined by successive halving: every round
  // refines each candidate left for an equal share of refiner_race_share of the limit,
  // then keeps the better half, until one is left, which the helper goes on refining.
  // 0 or 1: no race (the helper refines its first plan). -1 (the default): 4 when two
  // or more helpers refine alone (AnytimeMode::kRefine), else 0, as measured
  // (docs/refine.md, "The start race"; one helper is level with it).
  int refiner_race_starts = -1;
  double refiner_race_share = 0.2;
  // Restarts and the race: how many helpers may search a fresh plan at once (0, the
  // default: any). A helper that finds them all taken refines on and asks again at its
  // next step. Each holds a LaCAM* graph while it searches (tens of MB on the 64-agent
  // paper maps at 30 s); 1 keeps the peak to one graph but measured 0-3% worse in SoC
  // than 0 (three paired calls), and with freed graphs handed back (util/heap.hpp) 0
  // stays within 2x lacam3's peak (docs/peers.md, "Memory").
  int refiner_fresh_plans_at_once = 0;
  double recursive_rate = 0.2;            // share of helper time spent in recursive LaCAM* calls
  double recursive_time_limit_ms = 1000;  // budget of one recursive call, at most ...
  // ... this share of the whole time limit (lagat's addition: a recursive call runs
  // anytime to its budget, so at a 1 s limit one call took the helper's whole second)
  double recursive_time_share = 0.1;
  // PIBT samples per expansion in recursive calls (0: the top search's). Plain PIBT (1)
  // gives far shorter plans than the lowest-f of ten on crowded maps
  // (dense-warehouse), the reverse elsewhere; recursive calls with it add that
  // alternative to the graph (lagat's addition).
  int recursive_pibt_num = 1;
  // Adaptive share (lagat's addition): once both kinds of helper job have run, the
  // recursive share follows the loss each removed per ms, within
  // [recursive_rate, recursive_rate_max].
  bool recursive_adaptive = true;
  double recursive_rate_max = 0.9;
  // Memory budget of the search graph in MB (0: none; -1: 2 MB per second of the time
  // limit, at least 16), estimated at 12 bytes per agent and 640 of bookkeeping per
  // node, plus the guidance kept with its nodes. Reached after the first solution, the
  // top search starts a fresh graph holding only its best plan, and a recursive call
  // (with the run's budget) stops with what it has; before it, the graph grows as it
  // must (lagat's addition: on crowded instances the anytime graph grew by 2 KB per
  // node to 1.4 GB in 30 s).
  double graph_memory_mb = -1;
  double random_insert_prob1 = 0.001;    // on re-discovery, push the start node instead
  double random_insert_prob2 = 0.01;     // after a solution, expand a random OPEN node
  bool random_insert_init_node = false;  // ... the start node instead of a random one
  // What picks the answer (lagat's addition; lacam3: loss). The search graph works on
  // sum_of_loss, LaCAM*'s (Markovian) edge cost; with kSoc the helpers spend the last
  // soc_polish_share of the time limit refining the best solution's sum of costs (LNS
  // with the SoC objective), the rest on the loss, and the planner returns the complete
  // solution of lowest SoC it has seen (docs/search.md). -1: all of it with kRefine, the
  // last 0.2 with kSearch.
  Objective objective = Objective::kSoc;
  double soc_polish_share = -1;
  bool shortcut = true;  // merge shortcuts of the best solution into the graph (lagat's addition)
  int shortcut_window = 32;               // ... looking this many steps ahead
  double checkpoints_duration_ms = 5000;  // cost snapshot interval (result.txt checkpoints)
  int depth = 0;                          // recursion depth (recursive calls use depth + 1)
  // With a PreferenceProvider (LaGAT): unguided LaCAM races the guided search to the first
  // solution on a thread of its own, so misguidance cannot delay it much beyond unguided
  // LaCAM's (unguided_rival.hpp; lagat's addition, off in the paper's Algorithm 2).
  bool unguided_rival = false;
  bool rival_scatter = false;  // ... with space-utilisation hints (UnguidedRival::config)

  // Vanilla LaCAM (lacam3 --no-all): no anytime part, no enhancements.
  static SearchConfig vanilla() {
    SearchConfig c;
    c.star = c.swap = c.multi_thread = c.scatter = c.refiner = c.shortcut = false;
    c.pibt_num = 1;
    c.recursive_rate = 0;
    c.recursive_adaptive = false;
    c.random_insert_prob1 = c.random_insert_prob2 = 0;
    return c;
  }
};

}  // namespace lagat
