#include "lagat/training/dagger.hpp"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <memory>
#include <thread>
#include <unordered_map>

#include "lagat/guidance/cspibt.hpp"
#include "lagat/mapf/dist_table.hpp"
#include "lagat/mapf/grid_cache.hpp"
#include "lagat/mapf/instance.hpp"
#include "lagat/mapf/instance_index.hpp"
#include "lagat/mapf/solution.hpp"
#include "lagat/search/expert_run.hpp"
#include "lagat/util/error.hpp"
#include "lagat/util/job_pool.hpp"
#include "lagat/util/progress.hpp"

namespace fs = std::filesystem;

namespace lagat {

std::vector<DaggerInstance> dagger_pool(const std::string& index_path,
                                        const TrajectoryData& train) {
  std::unordered_map<std::string, int> makespan;
  for (const Episode& e : train.episodes)
    if (e.source == EpisodeSource::kExpert) makespan.emplace(e.instance_id, e.makespan());
  const InstanceIndex index = read_index(index_path);
  std::vector<const IndexRow*> rows;
  for (const IndexRow& row : index.rows) rows.push_back(&row);
  // By id, so the pool (and the rounds' samples) do not depend on the file's row order.
  std::sort(rows.begin(), rows.end(),
            [](const IndexRow* a, const IndexRow* b) { return a->id < b->id; });
  std::vector<DaggerInstance> pool;
  for (const IndexRow* row : rows) {
    auto it = makespan.find(row->id);
    if (it == makespan.end()) continue;  // validation split, or no expert solution
    DaggerInstance d;
    d.id = row->id;
    d.kind = row->kind;
    d.map_path = fs::path(index.map_path(*row)).lexically_normal().string();
    d.scen_path = fs::path(index.scen_path(*row)).lexically_normal().string();
    d.agents = row->agents;
    d.seed = row->seed;
    d.expert_makespan = it->second;
    pool.push_back(std::move(d));
  }
  return pool;
}

namespace {

// The expert's trajectory from `from` (the rollout's last configuration) as a
// DAgger episode; false when no limit sufficed.
bool expert_episode(const Instance& ins, const Config& from, const DaggerInstance& d,
                    const DaggerOptions& o, Episode* out, double* timeout_used) {
  Instance rest = ins;
  rest.starts = from;
  const StagedRun staged =
      run_expert_staged(rest, SearchConfig{}, static_cast<int>(d.seed), o.expert_timeouts_s);
  const Solution& sol = staged.run.search.solution;  // validated by run_expert
  if (sol.empty()) return false;
  *out = Episode::from_solution(sol, rest.goals);
  const Metrics m = compute_metrics(rest, sol);
  out->soc = m.soc;
  out->soc_lb = m.soc_lb;
  out->timeout_s = staged.timeout_s;
  *timeout_used = staged.timeout_s;
  return true;
}

}  // namespace

namespace {

// One sampled instance after its CS-PIBT rollout.
struct Rollout {
  std::shared_ptr<const Instance> ins;
  bool reached_goals = false;
  Config last;        // the rollout's last configuration
  std::string error;  // non-empty: the instance could not be loaded or rolled out
};

Rollout roll_out(const DaggerInstance& d, const ActionModel& model, const DaggerOptions& o,
                 GridCache& grids) {
  Rollout r;
  try {
    r.ins = std::make_shared<const Instance>(
        load_instance(grids.get(d.map_path), d.scen_path, d.agents));
    const DistTable dist(*r.ins);
    RolloutOptions ro;
    ro.max_steps = std::max(1, static_cast<int>(std::ceil(o.step_factor * d.expert_makespan)));
    ro.seed = d.seed;
    const RolloutResult rollout = rollout_cspibt(*r.ins, dist, model, ro);
    r.reached_goals = rollout.reached_goals;
    r.last = rollout.plan.back();
  } catch (const std::exception& e) {
    r.error = e.what();
  }
  return r;
}

}  // namespace

// Two phases: the rollouts (model calls, independent per instance) on o.jobs
// threads, then the expert from each failed rollout's end, one at a time (the
// expert's helper threads use the other cores, and its time limits assume them).
DaggerReport run_dagger_round(const ActionModel& model, const std::vector<DaggerInstance>& pool,
                              const DaggerOptions& o, std::mt19937_64& rng, TrajectoryData* added) {
  const auto t0 = std::chrono::steady_clock::now();
  DaggerReport r;
  std::vector<DaggerInstance> chosen;
  std::sample(pool.begin(), pool.end(), std::back_inserter(chosen),
              std::min<size_t>(static_cast<size_t>(std::max(0, o.instances)), pool.size()), rng);
  r.sampled = static_cast<int>(chosen.size());
  GridCache grids(256);  // pre-training maps: one file per instance
  std::vector<Rollout> rollouts(chosen.size());
  {
    ProgressBar bar("DAgger rollouts", r.sampled, o.progress);
    const int jobs = o.jobs > 0 ? o.jobs : static_cast<int>(std::thread::hardware_concurrency());
    run_job_pool(chosen.size(), jobs, [&] {
      return [&](size_t k) {
        rollouts[k] = roll_out(chosen[k], model, o, grids);
        bar.tick();
      };
    });
    bar.finish();
  }
  r.rollout_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  MapIndex maps(&added->maps);
  long long failed_total = 0;
  for (const Rollout& ro : rollouts) failed_total += ro.error.empty() && !ro.reached_goals;
  ProgressBar bar("DAgger expert", failed_total, o.progress);
  for (size_t k = 0; k < chosen.size(); ++k) {
    const DaggerInstance& d = chosen[k];
    const Rollout& ro = rollouts[k];
    if (!ro.error.empty()) {
      ++r.errors;
      spdlog::warn("DAgger: skipping {}: {}", d.id, ro.error);
      continue;
    }
    if (ro.reached_goals) continue;
    ++r.failed;
    try {
      Episode e;
      double timeout = 0;
      if (expert_episode(*ro.ins, ro.last, d, o, &e, &timeout)) {
        e.instance_id = d.id;
        e.kind = d.kind;
        e.source = EpisodeSource::kDagger;
        e.map_id =
            maps.add(StoredMap::from_grid(*ro.ins->grid, fs::path(d.map_path).filename().string()));
        r.added_agent_steps += static_cast<long long>(e.num_agents()) * e.makespan();
        added->episodes.push_back(std::move(e));
        ++r.added;
      } else {
        ++r.expert_unsolved;
        spdlog::debug("DAgger: the expert did not solve {} from the rollout's end within {} s",
                      d.id, o.expert_timeouts_s.empty() ? 0 : o.expert_timeouts_s.back());
      }
    } catch (const std::exception& e) {
      ++r.errors;
      spdlog::warn("DAgger: skipping {}: {}", d.id, e.what());
    }
    bar.set_status("added " + std::to_string(r.added));
    bar.tick();
  }
  bar.finish();
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return r;
}

}  // namespace lagat
