#pragma once
// The expert's search options (lacam3's switches and numeric options, docs/search.md)
// registered once for every front end: expert and solve (--mode lagat and lacam-star)
// take the same names. Header-only (CLI11); lagat_cli.
#include <CLI/CLI.hpp>
#include <filesystem>
#include <initializer_list>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "lagat/cli/validators.hpp"
#include "lagat/cli/vocabulary.hpp"
#include "lagat/guidance/seed_signal_source.hpp"
#include "lagat/search/search_flags.hpp"
#include "lagat/selector/seed_prior_file.hpp"
#include "lagat/util/error.hpp"

namespace lagat {

class SearchOptionFlags {
 public:
  SearchOptionFlags() = default;
  SearchOptionFlags(const SearchOptionFlags&) = delete;  // the app holds references into it
  SearchOptionFlags& operator=(const SearchOptionFlags&) = delete;

  // Registers the options on `app`; a non-empty `group` is their heading in --help.
  void add(CLI::App& app, const std::string& group = "") {
    auto& s = flags_;
    auto& c = s.values;
    add_switch(app, "--no-all", s.no_all,
               "vanilla LaCAM: every option below off (options given still apply)");
    add_switch(app, "--no-star", s.no_star, "stop at the first solution (no anytime LaCAM*)");
    add_switch(app, "--no-swap", s.no_swap, "no swap operation in PIBT");
    add_switch(app, "--no-multi-thread", s.no_multi_thread,
               "single thread (also disables refinement)");
    add_option(app, "--search-threads", c.threads, "threads",
               "threads of the search and its helpers together (0: the hardware's); with 1 "
               "that thread refines after the first solution")
        ->check(nonnegative());
    add_option(app, "--pibt-num", c.pibt_num, "pibt_num",
               "PIBT samples per expansion (Monte-Carlo generation); 0: 10, or 1 when the "
               "agents fill at least --crowded-density of the free cells or the map is "
               "narrow (--narrow-share)")
        ->check(CLI::Range(0, 1000));
    add_option(app, "--crowded-density", c.crowded_density, "crowded_density",
               "--pibt-num 0: agents per free cell from which plain PIBT is used")
        ->check(CLI::Range(0.0, 1e9));
    add_option(app, "--narrow-share", c.narrow_share, "narrow_share",
               "--pibt-num 0: share of free cells with at most 2 free neighbours from which "
               "plain PIBT is used (above 1: never)")
        ->check(CLI::Range(0.0, 1e9));
    add_switch(app, "--no-scatter", s.no_scatter,
               "no space-utilisation optimisation (solve --mode lagat: none for the agents left "
               "on cost-to-go)");
    add_option(app, "--scatter-margin", c.scatter_margin, "scatter_margin",
               "SUO path length margin");
    add_switch(app, "--no-refiner", s.no_refiner,
               "no refinement after the first solution (LNS and recursive LaCAM* helpers; the "
               "LaCAM* search goes on alone)");
    add_option(app, "--refiner-num", c.refiner_num, "refiner_num",
               "helper threads (0: spare hardware threads)")
        ->check(nonnegative());
    add_choice(app, "--anytime", "anytime", c.anytime, parse_anytime_mode,
               {AnytimeMode::kAuto, AnytimeMode::kRefine, AnytimeMode::kSearch},
               "after the first solution: refine (every thread refines it by LNS; the graph "
               "stops growing), search (lacam3's: the graph search goes on beside LNS and "
               "recursive LaCAM* helpers), auto (search on crowded instances, --crowded-density, "
               "else refine)");
    add_switch(app, "--refiner-independent", s.refiner_independent,
               "several helpers, each its own copy, never adopting each other's plans (a "
               "portfolio: the answer is the best any found)");
    add_switch(app, "--refiner-share", s.refiner_share,
               "several helpers refine one shared plan (optimistic commits) instead of each "
               "its own copy, adopting the best posted");
    add_option(app, "--refiner-group-size", c.refiner_group_size, "refiner_group_size",
               "LNS: most agents replanned in one step")
        ->check(positive());
    add_option(app, "--refiner-min-group-size", c.refiner_min_group_size, "refiner_min_group_size",
               "LNS: fewest agents replanned in one step (capped at --refiner-group-size)")
        ->check(positive());
    add_choice(app, "--refiner-neighborhood", "refiner_neighborhood", c.refiner_neighborhood,
               parse_neighborhood,
               {Neighborhood::kAdaptive, Neighborhood::kBandit, Neighborhood::kRandom,
                Neighborhood::kAgentWalk, Neighborhood::kMapArea},
               "LNS destroy heuristic: adaptive (weights follow the gain, MAPF-LNS), bandit "
               "(Thompson sampling, BALANCE), or one of random, agent-walk, map-area");
    add_choice(app, "--refiner-size-rule", "refiner_size_rule", c.refiner_size_rule,
               parse_group_size_rule, {GroupSizeRule::kUniform, GroupSizeRule::kBandit},
               "LNS group size: uniform in 1..--refiner-group-size, or bandit (a power of two "
               "picked by Thompson sampling per heuristic, BALANCE)");
    add_choice(app, "--refiner-seed-rule", "refiner_seed_rule", c.refiner_seed_rule,
               parse_seed_rule,
               {SeedRule::kTournament, SeedRule::kThompson, SeedRule::kLearned, SeedRule::kTabu},
               "agent-walk's first agent: the most delayed of 8 sampled (tournament), a "
               "Thompson draw among the --refiner-seed-top-k most delayed (ADDRESS), that "
               "draw with --seed-prior's learned prior (learned), or the most delayed not yet "
               "a seed in this sweep (tabu, MAPF-LNS)");
    add_choice(app, "--refiner-walk", "refiner_walk", c.refiner_walk, parse_walk_rule,
               {WalkRule::kMembers, WalkRule::kSeed},
               "agent-walk's random walks: from points of any member's path (members), or "
               "from the seed's start and points of its path (seed, MAPF-LNS)");
    add_choice(app, "--refiner-order", "refiner_order", c.refiner_order, parse_replan_order,
               {ReplanOrder::kRandom, ReplanOrder::kSeedFirst},
               "LNS: the order a group is replanned in: random (MAPF-LNS), or an agent-walk "
               "group's seed first (seed-first)");
    add_option(app, "--refiner-seed-top-k", c.refiner_seed_top_k, "refiner_seed_top_k",
               "--refiner-seed-rule thompson, learned: candidate seeds")
        ->check(positive());
    // Grouped and listed in given_names() as the switches are.
    switches_.push_back(
        app.add_option("--seed-prior", seed_prior_path_,
                       "the learned seed prior for agent-walk's seed: a selector.json of `train "
                       "selector` (trained on the instances' map), or a folder whose "
                       "*/selector.json are tried by map (e.g. models/; a map with none: the "
                       "tournament rule); implies --refiner-seed-rule learned")
            ->check(CLI::ExistingPath));
    add_option(app, "--refiner-restart-ms", c.refiner_restart_ms, "refiner_restart_ms",
               "--anytime refine: a helper whose trajectory has not improved for this long "
               "starts again from a fresh LaCAM* plan and keeps its own trajectories from then "
               "on (0: never; -1: 2000 with --anytime refine, 0 when the graph search runs "
               "beside)")
        ->check(CLI::Range(-1.0, 1e9));
    add_option(app, "--refiner-restart-budget-ms", c.refiner_restart_budget_ms,
               "refiner_restart_budget_ms",
               "--refiner-restart-ms: the fresh plan's LaCAM* budget (-1: min(600, 2% of the "
               "limit) / the helpers)")
        ->check(CLI::Range(-1.0, 1e9));
    add_option(app, "--refiner-adopt-after-ms", c.refiner_adopt_after_ms, "refiner_adopt_after_ms",
               "several helpers, each its own copy: a helper adopts another's better plan only "
               "once its own has not improved for this long (0: at once)")
        ->check(nonnegative());
    add_option(app, "--refiner-race-starts", c.refiner_race_starts, "refiner_race_starts",
               "--anytime refine: each helper races its first plan and this many minus one "
               "fresh LaCAM* plans by successive halving, then refines the winner (0, 1: no race; "
               "-1: 4 with --anytime refine and two or more helpers, else 0)")
        ->check(CLI::Range(-1, 1000000));
    add_option(app, "--refiner-race-share", c.refiner_race_share, "refiner_race_share",
               "--refiner-race-starts: share of the limit the race takes (its rounds take equal "
               "shares)")
        ->check(CLI::Range(0.0, 1.0));
    add_option(app, "--refiner-fresh-plans-at-once", c.refiner_fresh_plans_at_once,
               "refiner_fresh_plans_at_once",
               "restarts and the race: helpers that may search a fresh LaCAM* plan at once, each "
               "holding its graph (0, the default: any number; a helper finding none free "
               "refines on)")
        ->check(nonnegative());
    add_option(app, "--refiner-perturb", c.refiner_perturb, "refiner_perturb",
               "LNS: share of steps that first block one point (a wait) of a member's old path, "
               "so the group cannot come back unchanged (-1: 1 with --anytime refine, 0 "
               "when the graph search runs beside)")
        ->check(CLI::Range(-1.0, 1.0));
    add_option(app, "--refiner-perturb-after", c.refiner_perturb_after, "refiner_perturb_after",
               "LNS: perturb only once this many of a helper's steps in a row lowered "
               "nothing (0: from the first step)")
        ->check(nonnegative());
    add_option(app, "--refiner-stall-group-size", c.refiner_stall_group_size,
               "refiner_stall_group_size",
               "LNS: after --refiner-stall-steps of a helper's steps in a row lowered nothing, "
               "groups of --refiner-group-size up to this many agents until one lowers the "
               "cost (0: off)")
        ->check(nonnegative());
    add_option(app, "--refiner-stall-steps", c.refiner_stall_steps, "refiner_stall_steps",
               "LNS: steps without gain before --refiner-stall-group-size's larger groups")
        ->check(positive());
    add_option(app, "--refiner-orders", c.refiner_orders, "refiner_orders",
               "LNS: replans of each group, each in a new random order, the best kept")
        ->check(positive());
    add_option(app, "--refiner-temperature", c.refiner_temperature, "refiner_temperature",
               "LNS on the SoC: simulated annealing's starting temperature (a step worse by d "
               "is kept with probability exp(-d/T); T falls linearly to 0 at the deadline; "
               "0: never worse)")
        ->check(nonnegative());
    add_option(app, "--refiner-sipp-max-nodes", c.refiner_sipp_max_nodes, "refiner_sipp_max_nodes",
               "LNS: SIPP label budget per agent")
        ->check(positive());
    auto* objective =
        app.add_option_function<std::string>(
               "--objective", [&c](const std::string& v) { c.objective = parse_objective(v); },
               "what picks the answer: soc (sum of costs; the helpers end with SoC refinement) "
               "or loss (lacam3's sum_of_loss; solve's solver name gets -loss); the search "
               "itself always minimises loss")
            ->check(CLI::IsMember({"soc", "loss"}))
            ->default_str(to_string(c.objective));
    options_.emplace_back(objective, "objective");
    add_option(app, "--soc-polish-share", c.soc_polish_share, "soc_polish_share",
               "with --objective soc: share of the time limit (at its end) the helpers spend on "
               "SoC refinement (-1: all of it with --anytime refine, 0.2 with search)")
        ->check(CLI::Range(-1.0, 1.0));
    add_option(app, "--recursive-rate", c.recursive_rate, "recursive_rate",
               "share of helper jobs that are recursive LaCAM*")
        ->check(CLI::Range(0.0, 1.0));
    add_option(app, "--recursive-pibt-num", c.recursive_pibt_num, "recursive_pibt_num",
               "PIBT samples in recursive calls (0: --pibt-num)")
        ->check(CLI::Range(0, 1000));
    add_switch(
        app, "--no-recursive-adaptive", s.no_recursive_adaptive,
        "keep the recursive share at --recursive-rate (no adaptation to what each job removes)");
    add_option(app, "--recursive-rate-max", c.recursive_rate_max, "recursive_rate_max",
               "adaptive recursive share: highest")
        ->check(CLI::Range(0.0, 1.0));
    add_option(app, "--recursive-time-limit", c.recursive_time_limit_ms, "recursive_time_limit_ms",
               "ms per recursive call");
    add_option(app, "--recursive-time-share", c.recursive_time_share, "recursive_time_share",
               "a recursive call gets at most this share of the time limit")
        ->check(CLI::Range(0.0, 1.0));
    add_option(app, "--graph-memory-mb", c.graph_memory_mb, "graph_memory_mb",
               "search graph's memory budget in MB (0: none; -1: 2 per second of the time "
               "limit, at least 16); reached after the first solution, the search starts a "
               "fresh graph from its best plan and a recursive call stops with what it has")
        ->check(CLI::Range(-1.0, 1e9));
    add_option(app, "--random-insert-prob1", c.random_insert_prob1, "random_insert_prob1",
               "push the start node on re-discovery")
        ->check(CLI::Range(0.0, 1.0));
    add_option(app, "--random-insert-prob2", c.random_insert_prob2, "random_insert_prob2",
               "expand a random node after a solution")
        ->check(CLI::Range(0.0, 1.0));
    add_switch(app, "--random-insert-init-node", s.random_insert_init_node,
               "reinsert the start node instead");
    add_option(app, "--shortcut-window", c.shortcut_window, "shortcut_window",
               "shortcuts of the best solution merged into the graph: steps looked ahead")
        ->check(positive());
    add_option(app, "--checkpoints-duration", c.checkpoints_duration_ms, "checkpoints_duration_ms",
               "ms between cost checkpoints");
    if (group.empty()) return;
    for (const auto& [option, field] : options_) option->group(group);
    for (CLI::Option* option : switches_) option->group(group);
  }

  // solve's former names of --no-refiner (--no-lns) and --pibt-num (--samples), hidden,
  // each with a warning.
  void add_old_names(CLI::App& app) {
    add_old_switch(app, "--no-lns", "--no-refiner", flags_.no_refiner, true);
    add_old_name(app, "--samples", "--pibt-num", flags_.values.pibt_num)
        ->check(CLI::Range(1, 64))
        ->each([this](const std::string&) { old_names_given_.insert("pibt_num"); });
  }

  // After parsing: the names of those on the command line (empty: none given).
  std::vector<std::string> given_names() const {
    std::vector<std::string> names;
    if (old_names_given_.count("pibt_num") > 0) names.emplace_back("--pibt-num");
    for (const auto& [option, field] : options_)
      if (option->count() > 0) names.push_back(option->get_name());
    for (const CLI::Option* option : switches_)
      if (option->count() > 0) names.push_back(option->get_name());
    return names;
  }

  // After parsing: the SearchConfig the command line asks for (SearchConfig{} where
  // nothing was given).
  SearchConfig config() const {
    SearchFlags s = flags_;
    for (const auto& [option, field] : options_)
      if (option->count() > 0) s.given.insert(field);
    s.given.insert(old_names_given_.begin(), old_names_given_.end());
    SearchConfig c = to_search_config(s);
    if (!seed_prior_path_.empty()) {
      c.refiner_seed_priors = load_seed_priors(seed_prior_path_);
      c.refiner_seed_prior_named = !std::filesystem::is_directory(seed_prior_path_);
      if (s.given.count("refiner_seed_rule") == 0) c.refiner_seed_rule = SeedRule::kLearned;
      for (const auto& prior : c.refiner_seed_priors)
        if (prior->uses_model()) {
          c.refiner_seed_signals_source = model_signal_source("refinement");
          break;
        }
    }
    if (c.refiner_seed_rule == SeedRule::kLearned && c.refiner_seed_priors.empty())
      throw Error("--refiner-seed-rule learned needs --seed-prior FILE or a folder holding one");
    return c;
  }

 private:
  template <class T>
  CLI::Option* add_option(CLI::App& app, const std::string& name, T& value,
                          const std::string& field, const std::string& help) {
    CLI::Option* o = app.add_option(name, value, help)->capture_default_str();
    options_.emplace_back(o, field);
    return o;
  }
  // An enum option named by to_string, parsed back by `parse`.
  template <class E>
  void add_choice(CLI::App& app, const std::string& name, const std::string& field, E& value,
                  E (*parse)(const std::string&), std::initializer_list<E> all,
                  const std::string& help) {
    std::vector<std::string> names;
    for (E e : all) names.emplace_back(to_string(e));
    CLI::Option* o = app.add_option_function<std::string>(
                            name, [&value, parse](const std::string& v) { value = parse(v); }, help)
                         ->check(CLI::IsMember(names))
                         ->default_str(to_string(value));
    options_.emplace_back(o, field);
  }
  void add_switch(CLI::App& app, const std::string& name, bool& value, const std::string& help) {
    switches_.push_back(app.add_flag(name, value, help));
  }

  SearchFlags flags_;  // CLI11 holds references into it: never copied
  std::vector<std::pair<CLI::Option*, std::string>> options_;  // option, SearchConfig field
  std::vector<CLI::Option*> switches_;
  std::set<std::string> old_names_given_;  // fields set through add_old_names()
  std::string seed_prior_path_;
};

}  // namespace lagat
