#include "lagat/training/dagger.hpp"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <memory>
#include <unordered_map>

#include "lagat/gen/index.hpp"
#include "lagat/guidance/cspibt.hpp"
#include "lagat/mapf/dist_table.hpp"
#include "lagat/mapf/grid_cache.hpp"
#include "lagat/mapf/instance.hpp"
#include "lagat/mapf/solution.hpp"
#include "lagat/search/expert_batch.hpp"
#include "lagat/util/error.hpp"
#include "lagat/util/progress.hpp"

namespace fs = std::filesystem;

namespace lagat {

std::vector<DaggerInstance> dagger_pool(const std::string& index_path,
                                        const TrajectoryData& train) {
  std::unordered_map<std::string, int> makespan;
  for (const Episode& e : train.episodes)
    if (e.source == EpisodeSource::kExpert) makespan.emplace(e.instance_id, e.makespan());
  const fs::path base = fs::path(index_path).parent_path();
  std::vector<DaggerInstance> pool;
  for (const gen::IndexRow& row : gen::read_index(index_path)) {
    auto it = makespan.find(row.id);
    if (it == makespan.end()) continue;  // validation split, or no expert solution
    DaggerInstance d;
    d.id = row.id;
    d.kind = row.kind;
    d.map_path = (base / row.map).lexically_normal().string();
    d.scen_path = (base / row.scen).lexically_normal().string();
    d.agents = row.agents;
    d.seed = row.seed;
    d.expert_makespan = it->second;
    pool.push_back(std::move(d));
  }
  return pool;  // read_index returns rows sorted by id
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

DaggerReport run_dagger_round(const ActionModel& model, const std::vector<DaggerInstance>& pool,
                              const DaggerOptions& o, std::mt19937_64& rng, TrajectoryData* added) {
  const auto t0 = std::chrono::steady_clock::now();
  DaggerReport r;
  std::vector<DaggerInstance> chosen;
  std::sample(pool.begin(), pool.end(), std::back_inserter(chosen),
              std::min<size_t>(static_cast<size_t>(std::max(0, o.instances)), pool.size()), rng);
  r.sampled = static_cast<int>(chosen.size());
  GridCache grids(256);  // pre-training maps: one file per instance
  MapIndex maps(&added->maps);
  ProgressBar bar("DAgger", r.sampled, o.progress);
  for (const DaggerInstance& d : chosen) {
    try {
      const Instance ins = load_instance(grids.get(d.map_path), d.scen_path, d.agents);
      const DistTable dist(ins);
      RolloutOptions ro;
      ro.max_steps = std::max(1, static_cast<int>(std::ceil(o.step_factor * d.expert_makespan)));
      ro.seed = d.seed;
      const RolloutResult rollout = rollout_cspibt(ins, dist, model, ro);
      if (!rollout.reached_goals) {
        ++r.failed;
        Episode e;
        double timeout = 0;
        if (expert_episode(ins, rollout.plan.back(), d, o, &e, &timeout)) {
          e.instance_id = d.id;
          e.kind = d.kind;
          e.source = EpisodeSource::kDagger;
          e.map_id =
              maps.add(StoredMap::from_grid(*ins.grid, fs::path(d.map_path).filename().string()));
          r.added_agent_steps += static_cast<long long>(e.num_agents()) * e.makespan();
          added->episodes.push_back(std::move(e));
          ++r.added;
        } else {
          ++r.expert_unsolved;
          spdlog::debug("DAgger: the expert did not solve {} from the rollout's end within {} s",
                        d.id, o.expert_timeouts_s.empty() ? 0 : o.expert_timeouts_s.back());
        }
      }
    } catch (const std::exception& e) {
      ++r.errors;
      spdlog::warn("DAgger: skipping {}: {}", d.id, e.what());
    }
    bar.set_status("failed " + std::to_string(r.failed) + ", added " + std::to_string(r.added));
    bar.tick();
  }
  bar.finish();
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return r;
}

}  // namespace lagat
