#include "lagat/dataset/loader.hpp"

#include <tbb/parallel_for.h>

#include "lagat/mapf/action.hpp"
#include "lagat/util/error.hpp"
#include "lagat/util/seed.hpp"

namespace lagat {

namespace {

// Fisher-Yates with raw mt19937_64 draws (std::shuffle's algorithm is unspecified).
void shuffle(std::vector<int64_t>* v, std::mt19937_64& rng) {
  for (size_t i = v->size(); i > 1; --i) {
    const size_t j = static_cast<size_t>(rng() % i);
    std::swap((*v)[i - 1], (*v)[j]);
  }
}

}  // namespace

Loader::Loader(std::shared_ptr<const TrajectoryData> data, LoaderOptions options)
    : data_(std::move(data)), options_(options) {
  if (!data_) throw Error("Loader: no data");
  if (options_.batch_size <= 0) throw Error("Loader: batch_size must be positive");
  for (const StoredMap& m : data_->maps) {
    grids_.push_back(m.to_grid());
    builders_.push_back(std::make_unique<ObservationBuilder>(grids_.back(), options_.obs));
  }
  for (size_t e = 0; e < data_->episodes.size(); ++e)
    for (int t = 0; t < data_->episodes[e].makespan(); ++t)
      samples_.push_back({static_cast<int32_t>(e), static_cast<int32_t>(t)});
  dist_.resize(data_->episodes.size());
  start_epoch(0);
}

int64_t Loader::batches_per_epoch() const {
  const int64_t b = options_.batch_size, n = num_samples();
  return options_.drop_last ? n / b : (n + b - 1) / b;
}

void Loader::start_epoch(int epoch) {
  order_.resize(samples_.size());
  for (size_t k = 0; k < order_.size(); ++k) order_[k] = static_cast<int64_t>(k);
  if (options_.shuffle) {
    std::mt19937_64 rng(splitmix64(options_.seed ^ splitmix64(static_cast<uint64_t>(epoch))));
    shuffle(&order_, rng);
  }
  cursor_ = 0;
}

bool Loader::next(Batch* b) {
  const int64_t left = num_samples() - cursor_;
  if (left <= 0 || (options_.drop_last && left < options_.batch_size)) return false;
  const int64_t take = std::min<int64_t>(left, options_.batch_size);
  std::vector<int64_t> ids(order_.begin() + cursor_, order_.begin() + cursor_ + take);
  cursor_ += take;
  make_batch(ids, b);
  return true;
}

std::shared_ptr<const DistTable> Loader::dist_table(int episode) {
  auto& slot = dist_[episode];
  if (slot) return slot;
  const Episode& e = data_->episodes[episode];
  slot = std::make_shared<DistTable>(grids_[e.map_id], e.goal_config());
  dist_fifo_.push_back(episode);
  dist_bytes_ +=
      static_cast<double>(e.num_agents()) * grids_[e.map_id]->num_vertices() * sizeof(int);
  while (dist_bytes_ > options_.dist_cache_mb * 1048576.0 && dist_fifo_.size() > 1) {
    const int old = dist_fifo_.front();
    dist_fifo_.pop_front();
    const Episode& o = data_->episodes[old];
    dist_bytes_ -=
        static_cast<double>(o.num_agents()) * grids_[o.map_id]->num_vertices() * sizeof(int);
    dist_[old].reset();  // batches in flight hold their own reference
  }
  return slot;
}

void Loader::make_batch(const std::vector<int64_t>& sample_ids, Batch* b) {
  const int64_t nb = static_cast<int64_t>(sample_ids.size());
  const int floats = options_.obs.floats_per_agent();
  b->num_configs = nb;
  b->samples = sample_ids;
  b->node_offsets.assign(nb + 1, 0);
  std::vector<std::shared_ptr<const DistTable>> dists(nb);
  for (int64_t k = 0; k < nb; ++k) {
    if (sample_ids[k] < 0 || sample_ids[k] >= num_samples())
      throw Error("Loader: sample id out of range");
    const Sample s = samples_[sample_ids[k]];
    b->node_offsets[k + 1] = b->node_offsets[k] + data_->episodes[s.episode].num_agents();
    dists[k] = dist_table(s.episode);
  }
  b->num_nodes = b->node_offsets[nb];
  b->node_features.resize(static_cast<size_t>(b->num_nodes) * floats);
  b->labels.resize(b->num_nodes);
  if (static_cast<int64_t>(graphs_.size()) < nb) graphs_.resize(nb);
  tbb::parallel_for(int64_t{0}, nb, [&](int64_t k) {
    const Sample s = samples_[sample_ids[k]];
    const Episode& e = data_->episodes[s.episode];
    const ObservationBuilder& builder = *builders_[e.map_id];
    const Config now = e.config(s.t), next = e.config(s.t + 1);
    const int64_t first = b->node_offsets[k];
    builder.build(now, *dists[k], b->node_features.data() + first * floats, &workspaces_.local());
    action_labels(builder.grid(), now, next, b->labels.data() + first);
    graphs_[k].clear();
    append_comm_graph(builder.grid(), now, options_.obs.comm_radius, first, &graphs_[k]);
  });
  size_t edges = 0;
  for (int64_t k = 0; k < nb; ++k) edges += graphs_[k].num_edges();
  b->num_edges = static_cast<int64_t>(edges);
  b->edge_src.clear();
  b->edge_dst.clear();
  b->edge_features.clear();
  b->edge_src.reserve(edges);
  b->edge_dst.reserve(edges);
  b->edge_features.reserve(edges * CommGraph::kEdgeFeatures);
  for (int64_t k = 0; k < nb; ++k) {
    const CommGraph& g = graphs_[k];
    b->edge_src.insert(b->edge_src.end(), g.src.begin(), g.src.end());
    b->edge_dst.insert(b->edge_dst.end(), g.dst.begin(), g.dst.end());
    b->edge_features.insert(b->edge_features.end(), g.features.begin(), g.features.end());
  }
}

}  // namespace lagat
