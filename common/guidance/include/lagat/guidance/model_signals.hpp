#pragma once
// MAGAT*'s view of a plan, per agent, for the learned seed prior's model features
// (lagat/refine/seed_signals.hpp): the model is run on the plan's configuration at each
// timestep (one batched call per timestep, through ConfigScorer and its encoder cache),
// and for each agent, over its steps before its final arrival at its goal:
// - nll: the mean of -log p(the action the plan takes);
// - wants_move: among its waits, the share where the model's likeliest action is a move.
// ModelSignalWorker runs this on its own thread for the refinement, which offers it the
// incumbent and never waits for the result.
#include <atomic>
#include <memory>
#include <thread>

#include "lagat/guidance/action_model.hpp"
#include "lagat/mapf/dist_table.hpp"
#include "lagat/mapf/instance.hpp"
#include "lagat/refine/seed_signals.hpp"

namespace lagat {

// `paths` must be a plan of `ins` (one path per agent, each from its start, consecutive
// cells equal or adjacent); lagat::Error otherwise. Stops early, returning what it has
// (agents' means over the timesteps done), once *stop is set.
ModelSignals model_signals(const Instance& ins, const DistTable& dist, const Paths& paths,
                           const ActionModel& model, const std::atomic<bool>* stop = nullptr);

class ModelSignalWorker : public SeedSignalBoard {
 public:
  // Starts the thread. `ins` is copied; the worker keeps its own DistTable. `name`:
  // source()'s answer (the model's file).
  ModelSignalWorker(const Instance& ins, std::shared_ptr<const ActionModel> model,
                    std::string name = "");
  ~ModelSignalWorker() override;  // closes the board and joins the thread
  ModelSignalWorker(const ModelSignalWorker&) = delete;
  ModelSignalWorker& operator=(const ModelSignalWorker&) = delete;
  std::string source() const override { return name_; }

 private:
  void run();
  Instance ins_;
  DistTable dist_;
  std::shared_ptr<const ActionModel> model_;
  std::string name_;
  std::atomic<bool> stop_{false};
  std::atomic<long long> passes_{0};  // plans the model went over (logged at the end)
  std::thread thread_;
};

}  // namespace lagat
