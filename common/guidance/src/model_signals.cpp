#include "lagat/guidance/model_signals.hpp"

#include <algorithm>
#include <cmath>

#include "lagat/guidance/guided_preference.hpp"
#include "lagat/util/error.hpp"
#include "lagat/util/log.hpp"

namespace lagat {

namespace {

// The last timestep at which the agent is not yet at its goal for good.
int final_arrival(const Path& p) {
  int t = static_cast<int>(p.size()) - 1;
  while (t > 0 && p[t - 1] == p.back()) --t;
  return t;
}

}  // namespace

ModelSignals model_signals(const Instance& ins, const DistTable& dist, const Paths& paths,
                           const ActionModel& model, const std::atomic<bool>* stop) {
  const int n = ins.num_agents();
  if (static_cast<int>(paths.size()) != n)
    throw Error("model signals: a plan of " + std::to_string(paths.size()) + " paths for " +
                std::to_string(n) + " agents");
  std::vector<int> arrival(n);
  int horizon = 0;
  for (int i = 0; i < n; ++i) {
    if (paths[i].empty() || paths[i].front() != ins.starts[i])
      throw Error("model signals: agent " + std::to_string(i) +
                  "'s path does not start at its start");
    arrival[i] = final_arrival(paths[i]);
    horizon = std::max(horizon, arrival[i]);
  }
  ConfigScorer scorer(model, ins, dist);
  Guidance g;
  Config q(n);
  std::vector<double> nll(n, 0.0);
  std::vector<int> steps(n, 0), waits(n, 0), wanted(n, 0);
  for (int t = 0; t < horizon; ++t) {
    if (stop != nullptr && stop->load(std::memory_order_relaxed)) break;
    for (int i = 0; i < n; ++i) q[i] = paths[i][std::min<size_t>(t, paths[i].size() - 1)];
    scorer.score(q, &g);
    for (int i = 0; i < n; ++i) {
      if (t >= arrival[i]) continue;
      const Action a = action_between(*ins.grid, paths[i][t], paths[i][t + 1]);
      const float* p = g.scores.data() + static_cast<size_t>(i) * kNumActions;
      nll[i] -= std::log(std::max(p[static_cast<int>(a)], 1e-6f));
      ++steps[i];
      if (a == Action::kStay) {
        ++waits[i];
        wanted[i] += std::max_element(p, p + kNumActions) - p != 0;
      }
    }
  }
  ModelSignals s;
  s.nll.resize(n);
  s.wants_move.resize(n);
  for (int i = 0; i < n; ++i) {
    s.nll[i] = steps[i] > 0 ? static_cast<float>(nll[i] / steps[i]) : 0.0f;
    s.wants_move[i] = waits[i] > 0 ? static_cast<float>(wanted[i]) / waits[i] : 0.0f;
  }
  return s;
}

ModelSignalWorker::ModelSignalWorker(const Instance& ins, std::shared_ptr<const ActionModel> model,
                                     std::string name)
    : ins_(ins), dist_(ins_), model_(std::move(model)), name_(std::move(name)) {
  thread_ = std::thread([this] { run(); });
}

ModelSignalWorker::~ModelSignalWorker() {
  stop_ = true;
  close();
  if (thread_.joinable()) thread_.join();
  spdlog::debug("model signals: {} passes over the refinement's plans", passes_.load());
}

void ModelSignalWorker::run() {
  Paths plan;
  try {
    while (take_plan(&plan)) {
      ModelSignals s = model_signals(ins_, dist_, plan, *model_, &stop_);
      if (stop_) break;
      publish(std::move(s));
      ++passes_;
    }
  } catch (const std::exception& e) {
    // The refinement goes on without model features (NaN: the prior's means).
    spdlog::warn("model signals: {}; the seed prior goes on without them", e.what());
    close();
  }
}

}  // namespace lagat
