#include "lagat/guidance/model_signals.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include "guidance_cases.hpp"
#include "lagat/util/error.hpp"

namespace lagat {
namespace {

using test::FixedModel;

struct Corridor {
  Instance ins;
  Paths plan;
};

// A 1 x 5 corridor: agent 0 goes right from (0,0) to (2,0) waiting once at (1,0);
// agent 1 sits on its goal (4,0) throughout.
Corridor corridor() {
  Corridor c;
  c.ins.grid = test::grid_of({"....."});
  const Grid& g = *c.ins.grid;
  c.ins.starts = test::config_of(g, {{0, 0}, {4, 0}});
  c.ins.goals = test::config_of(g, {{2, 0}, {4, 0}});
  const VertexId x0 = g.vertex(Cell{0, 0}), x1 = g.vertex(Cell{1, 0}), x2 = g.vertex(Cell{2, 0}),
                 x4 = g.vertex(Cell{4, 0});
  c.plan = {{x0, x1, x1, x2}, {x4}};
  return c;
}

TEST(ModelSignals, MatchAHandComputedCase) {
  Corridor c = corridor();
  const DistTable dist(c.ins);
  // Stay 0.5, right 0.1: agent 0's moves right, stay, right; its wait is where the
  // model prefers to stay.
  FixedModel stays(ActionScores{0.5f, 0.2f, 0.1f, 0.1f, 0.1f});
  ModelSignals s = model_signals(c.ins, dist, c.plan, stays);
  EXPECT_EQ(stays.calls, 3);  // one call per timestep before the last arrival
  EXPECT_NEAR(s.nll[0], (2 * -std::log(0.1) - std::log(0.5)) / 3, 1e-5);
  EXPECT_FLOAT_EQ(s.wants_move[0], 0.0f);
  EXPECT_FLOAT_EQ(s.nll[1], 0.0f);  // at its goal from the start: no steps
  EXPECT_FLOAT_EQ(s.wants_move[1], 0.0f);
  // A model that would move right: its wait is one it would not have made.
  FixedModel moves(ActionScores{0.2f, 0.05f, 0.05f, 0.05f, 0.65f});
  s = model_signals(c.ins, dist, c.plan, moves);
  EXPECT_NEAR(s.nll[0], (2 * -std::log(0.65) - std::log(0.2)) / 3, 1e-5);
  EXPECT_FLOAT_EQ(s.wants_move[0], 1.0f);
  // A plan that is not the instance's is refused.
  Paths wrong = c.plan;
  wrong[0].front() = wrong[0][1];
  EXPECT_THROW(model_signals(c.ins, dist, wrong, moves), Error);
  EXPECT_THROW(model_signals(c.ins, dist, Paths{c.plan[0]}, moves), Error);
}

// The worker takes an offered plan on its own thread and publishes what model_signals
// computes for it; it stops when destroyed.
TEST(ModelSignalWorker, PublishesTheSignalsOfTheOfferedPlan) {
  Corridor c = corridor();
  auto model = std::make_shared<FixedModel>(ActionScores{0.2f, 0.05f, 0.05f, 0.05f, 0.65f});
  const DistTable dist(c.ins);
  const ModelSignals direct = model_signals(c.ins, dist, c.plan, *model);
  auto worker = std::make_shared<ModelSignalWorker>(c.ins, model);
  EXPECT_EQ(worker->latest(), nullptr);
  worker->offer(c.plan);
  ASSERT_TRUE(worker->wait_for_signals());
  const std::shared_ptr<const ModelSignals> s = worker->latest();
  EXPECT_EQ(s->nll, direct.nll);
  EXPECT_EQ(s->wants_move, direct.wants_move);
  EXPECT_EQ(s->plan, 1);
  worker.reset();  // joins
}

}  // namespace
}  // namespace lagat
