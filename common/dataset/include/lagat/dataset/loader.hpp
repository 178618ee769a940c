#pragma once
// The training data loader: shuffled batches of configurations (Q_t of an
// episode, labelled with the actions to Q_{t+1}) -> node features (the shared
// ObservationBuilder), communication graph and labels. Featurisation runs in
// parallel with TBB (configurations of a batch split over threads); the
// output depends only on the data, the options and the seed, never on threads.
//
// Cost-to-go needs one BFS per agent and episode: DistTables are cached per
// episode (rows computed on first use), within a memory budget.
#include <tbb/enumerable_thread_specific.h>

#include <cstdint>
#include <deque>
#include <memory>
#include <mutex>
#include <random>
#include <vector>

#include "lagat/dataset/batch.hpp"
#include "lagat/dataset/trajectory_data.hpp"
#include "lagat/mapf/dist_table.hpp"
#include "lagat/obs/comm_graph.hpp"
#include "lagat/obs/observation.hpp"

namespace lagat {

struct LoaderOptions {
  int batch_size = 64;  // configurations per batch (the paper's 64)
  uint64_t seed = 0;    // shuffling; epoch e uses a stream derived from (seed, e)
  bool shuffle = true;
  bool drop_last = false;  // drop a final batch smaller than batch_size
  ObsSpec obs;
  double dist_cache_mb = 4096;  // DistTable rows kept across batches (oldest episodes evicted)
};

struct Sample {
  int32_t episode = 0;
  int32_t t = 0;  // configuration t, labelled by the move to t+1
};

class Loader {
 public:
  Loader(std::shared_ptr<const TrajectoryData> data, LoaderOptions options);

  const LoaderOptions& options() const { return options_; }
  int64_t num_samples() const { return static_cast<int64_t>(samples_.size()); }
  int64_t batches_per_epoch() const;
  Sample sample_of(int64_t id) const { return samples_[id]; }

  // Starts epoch `epoch` (reshuffles deterministically from seed and epoch).
  void start_epoch(int epoch);
  // The next batch of the epoch into *b (buffers reused); false when the epoch is over.
  bool next(Batch* b);
  // A batch of the given sample ids (in that order), e.g. for evaluation.
  void make_batch(const std::vector<int64_t>& sample_ids, Batch* b);

  // The builder of a map and the cached DistTable of an episode (for callers that
  // featurise single configurations the same way, e.g. DAgger rollouts).
  const ObservationBuilder& builder(int map_id) const { return *builders_[map_id]; }
  std::shared_ptr<const DistTable> dist_table(int episode);

 private:
  std::shared_ptr<const TrajectoryData> data_;
  LoaderOptions options_;
  std::vector<std::shared_ptr<const Grid>> grids_;
  std::vector<std::unique_ptr<ObservationBuilder>> builders_;
  std::vector<Sample> samples_;
  std::vector<int64_t> order_;
  int64_t cursor_ = 0;
  // DistTable cache (accessed only from the calling thread)
  std::vector<std::shared_ptr<const DistTable>> dist_;
  std::deque<int> dist_fifo_;
  double dist_bytes_ = 0;
  // per-configuration scratch reused across batches
  std::vector<CommGraph> graphs_;
  tbb::enumerable_thread_specific<ObsWorkspace> workspaces_;
};

}  // namespace lagat
