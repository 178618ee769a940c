#pragma once
// What a learned policy (MAGAT*) says about the refinement's incumbent, per agent, for
// the learned seed prior's model features (seed_features.hpp): how unlikely the model
// finds the agent's moves, and how often it wanted to move where the agent waits. The
// refinement offers its plan to a SeedSignalBoard; another thread (the guidance
// library's ModelSignalWorker) takes it when idle, runs the model over the plan's
// timesteps and publishes the result. The refinement never waits for it: until the
// first result, and between results, it reads the latest (possibly older) one.
#include <atomic>
#include <condition_variable>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "lagat/refine/paths.hpp"

namespace lagat {

struct ModelSignals {
  // Per agent: mean -log p(the plan's action) over its steps before its final arrival,
  // and the share of its waits off the goal at which the model's likeliest action moves.
  std::vector<float> nll, wants_move;
  long long plan = 0;  // which offered plan they were computed from (1: the first)
};

class SeedSignalBoard {
 public:
  virtual ~SeedSignalBoard() = default;
  // What computes the signals (e.g. the model's file), for result.txt and the labels.
  virtual std::string source() const { return ""; }

  // Refinement side. Copies `paths` when the worker waits for a plan, else returns at
  // once (one atomic load).
  void offer(const Paths& paths);
  // The latest published signals; nullptr before the first.
  std::shared_ptr<const ModelSignals> latest() const;
  // Plans handed over so far (offers made while the worker was busy do not count).
  long long plans_offered() const;

  // Worker side. Blocks until a plan is offered (true, *out = it) or the board is
  // closed (false).
  bool take_plan(Paths* out);
  void publish(ModelSignals signals);
  // No more plans: take_plan returns false from now on.
  void close();
  // Blocks until signals were published at least once or the board is closed (tests,
  // labels that must not start without them). True when there are signals.
  bool wait_for_signals() const;

 private:
  mutable std::mutex mutex_;
  mutable std::condition_variable changed_;
  bool closed_ = false, pending_ = false;
  long long offered_ = 0, taken_ = 0;
  Paths plan_;
  std::shared_ptr<const ModelSignals> latest_;
  // The worker waits for a plan (set by publish, cleared by offer and close); read
  // without the lock by offer's fast path.
  std::atomic<bool> wants_plan_{true};
};

}  // namespace lagat
