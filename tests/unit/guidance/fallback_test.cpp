// LaGAT with a weak model: the unguided rival (unguided LaCAM racing the guided
// search to the first solution, on by default) bounds how long misguidance can
// delay the first solution. The bound is counted, not timed: with the rival the
// first solution comes after at most R + 1 model calls, R being the rival's
// iterations on the same instance with the same seed when it runs alone; without
// it (the paper's Algorithm 2 alone) the same weak model needs more than that on
// the cases below.
#include <gtest/gtest.h>

#include <atomic>
#include <tuple>

#include "guidance_cases.hpp"
#include "lagat/gen/agents.hpp"
#include "lagat/gen/layouts.hpp"
#include "lagat/guidance/deadlock_detector.hpp"
#include "lagat/guidance/guided_preference.hpp"
#include "lagat/guidance/solve_runner.hpp"
#include "lagat/inference/policy.hpp"
#include "lagat/mapf/solution.hpp"
#include "lagat/search/planner.hpp"
#include "lagat/search/unguided_rival.hpp"

namespace lagat {
namespace {

// Forwards to `inner` and raises `stop` once `budget` calls have been made, so
// a search without the rival can be stopped at the bound (deterministically).
class CallBudget : public ActionModel {
 public:
  CallBudget(const ActionModel& inner, long long budget, std::atomic<bool>* stop)
      : inner_(inner), budget_(budget), stop_(stop) {}
  const ObsSpec& observation_spec() const override { return inner_.observation_spec(); }
  std::vector<ActionScores> action_probabilities(int n, const float* obs,
                                                 const CommGraph& g) const override {
    if (++calls_ >= budget_) stop_->store(true);
    return inner_.action_probabilities(n, obs, g);
  }
  long long calls() const { return calls_; }

 private:
  const ActionModel& inner_;
  long long budget_;
  std::atomic<bool>* stop_;
  mutable long long calls_ = 0;
};

struct FirstSolution {
  SearchResult search;
  long long model_calls = 0;
};

// LaGAT's search exactly as `solve --mode lagat` configures it (search_config_for),
// stopped at its first solution, or once `budget` model calls have been made.
FirstSolution lagat_first_solution(const Instance& ins, const ActionModel& model, bool fallback,
                                   uint64_t seed, long long budget) {
  SolveOptions o;
  o.fallback = fallback;
  SearchConfig cfg = search_config_for(o);
  cfg.star = false;  // stop at the first solution
  const DistTable dist(ins);
  std::atomic<bool> stop{false};
  const CallBudget counted(model, budget, &stop);
  GuidedPreference pref(counted, ins, dist);
  DeadlockDetector detector(*ins.grid, ins.goals, o.dd_depth);
  PlannerHooks hooks;
  hooks.preference = &pref;
  hooks.node_hook = &detector;
  hooks.cancel = &stop;
  Planner planner(ins, dist, cfg, seed, hooks);
  FirstSolution r;
  r.search = planner.solve(Deadline());
  r.model_calls = counted.calls();
  if (r.search.solved()) {
    EXPECT_FALSE(find_violation(ins, r.search.solution));
  }
  return r;
}

// R: the rival's iterations, run on its own (unguided LaCAM, same seed), configured as
// solve's lagat configures it.
long long rival_iterations(const Instance& ins, uint64_t seed) {
  const SearchResult v =
      solve_lacam(ins, UnguidedRival::config(search_config_for(SolveOptions{}).rival_scatter), seed,
                  Deadline());
  EXPECT_TRUE(v.solved());
  return v.iterations;
}

// The weak models: an always-"stay" model and MAGAT* with random weights (Eigen).
struct WeakModels {
  test::StayModel stay;
  ModelMetadata meta = metadata_for(ModelConfig{}, ObsSpec{});
  Policy random_policy{make_eigen_backend(meta, random_model_weights(meta, 4)), meta};
  PolicyActionModel<Policy> random{
      std::shared_ptr<const Policy>(&random_policy, [](const Policy*) {})};
};

// Whether each weak model, without the rival, needs more than R + 1 model calls.
struct Exceeds {
  bool stay = true;
  bool random = true;
};

// On `ins`: with the rival the first solution needs at most R + 1 model calls
// (R = the rival's iterations alone); without it, more than R + 1 where `exceeds` says.
void expect_bounded_by_the_rival(const Instance& ins, uint64_t seed, const char* name,
                                 Exceeds exceeds = {}) {
  WeakModels models;
  const long long r = rival_iterations(ins, seed);
  const long long bound = r + 1;
  const std::tuple<const char*, const ActionModel*, bool> cases[] = {
      {"stay", &models.stay, exceeds.stay}, {"random weights", &models.random, exceeds.random}};
  for (const auto& [model_name, model, off_exceeds] : cases) {
    SCOPED_TRACE(std::string(name) + ", " + model_name + " model, the rival alone " +
                 std::to_string(r) + " iterations");
    const FirstSolution on = lagat_first_solution(ins, *model, true, seed, bound + 1);
    ASSERT_TRUE(on.search.solved());
    EXPECT_LE(on.search.guided_nodes_initial, bound);
    EXPECT_LE(on.model_calls, bound);

    const FirstSolution off = lagat_first_solution(ins, *model, false, seed, bound + 1);
    EXPECT_EQ(off.search.rival_iterations, 0);
    if (!off_exceeds) {
      // Algorithm 2 copes here on its own; the bound holds either way.
      ASSERT_TRUE(off.search.solved());
      EXPECT_LE(off.model_calls, bound);
      continue;
    }
    EXPECT_FALSE(off.search.solved())
        << "without the rival the first solution came after " << off.model_calls
        << " model calls: the case does not show the bound";
    // The weak model cannot win in R + 1 calls, so the first solution with the rival is
    // the rival's, found in exactly the iterations it takes alone.
    EXPECT_EQ(on.search.first_from, FirstSolutionFrom::kRival);
    EXPECT_EQ(on.search.rival_iterations, r);
    EXPECT_GT(on.search.rival_nodes_merged, 0);
  }
}

TEST(UnguidedRival, BoundsTheFirstSolutionOnAnOpenMap) {
  expect_bounded_by_the_rival(test::random_instance(16, 16, 0.0, 24, 7), 1, "open 16x16");
}

TEST(UnguidedRival, BoundsTheFirstSolutionInACorridor) {
  // Two rooms joined by a one-cell corridor; the agents change rooms.
  const auto g = test::grid_of({"....@@@@@@....",  //
                                "....@@@@@@....",  //
                                "..............",  //
                                "....@@@@@@....",  //
                                "....@@@@@@...."});
  Instance ins;
  ins.grid = g;
  ins.starts = test::config_of(*g, {{0, 0}, {1, 1}, {2, 3}, {0, 4}, {13, 0}, {12, 1}, {11, 3}});
  ins.goals = test::config_of(*g, {{13, 4}, {12, 3}, {11, 0}, {13, 1}, {0, 3}, {1, 4}, {2, 0}});
  expect_bounded_by_the_rival(ins, 1, "corridor");
}

TEST(UnguidedRival, BoundsTheFirstSolutionOnDenseWarehouse) {
  gen::Rng rng(3);
  const Instance ins = gen::place_agents(gen::resolve_map("dense-warehouse").grid, 32,
                                         gen::Placement::kDistinct, rng);
  // Vanilla LaCAM (no swap) needs 141,602 iterations here; the rival, with swap, 55.
  expect_bounded_by_the_rival(ins, 1, "dense-warehouse 32");
}

TEST(UnguidedRival, IsOnByDefaultAndOneFlagAway) {
  SolveOptions o;
  EXPECT_TRUE(o.fallback);
  EXPECT_TRUE(search_config_for(o).unguided_rival);
  EXPECT_EQ(o.name(), "lagat");
  o.fallback = false;
  EXPECT_FALSE(search_config_for(o).unguided_rival);
  EXPECT_EQ(o.name(), "lagat-no-fallback");
  // Baselines never race.
  o.kind = SolverKind::kLacamStar;
  EXPECT_FALSE(search_config_for(o).unguided_rival);
}

TEST(UnguidedRival, SolveReportsWhereTheFirstSolutionCameFrom) {
  const Instance ins = test::random_instance(16, 16, 0.0, 24, 7);
  const long long r = rival_iterations(ins, 2);
  test::StayModel model;
  SolveOptions o;
  const SolveRun on = run_solver(ins, o, &model, 2, 400);
  ASSERT_TRUE(on.problem.empty()) << on.problem;
  ASSERT_TRUE(on.search.solved());
  EXPECT_EQ(*on.result.find("fallback"), "1");
  EXPECT_EQ(*on.result.find("first_solution_from"), "unguided");
  EXPECT_EQ(*on.result.find("fallback_iterations"), std::to_string(r));
  EXPECT_GT(std::stoll(*on.result.find("fallback_nodes_merged")), 0);
  EXPECT_LE(std::stoll(*on.result.find("model_calls_initial")), r + 1);

  o.fallback = false;
  const SolveRun off = run_solver(ins, o, &model, 2, 400);
  ASSERT_TRUE(off.problem.empty()) << off.problem;
  EXPECT_EQ(*off.result.find("solver"), "lagat-no-fallback");
  EXPECT_EQ(*off.result.find("fallback"), "0");
  EXPECT_EQ(off.result.find("fallback_iterations"), nullptr);
  const std::string from = *off.result.find("first_solution_from");
  EXPECT_TRUE(from == "guided" || from == "none") << from;
}

}  // namespace
}  // namespace lagat
