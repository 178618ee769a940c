#pragma once
// Grids loaded once per map file, shared by the instances that use them
// (batch stages and DAgger read many instances of few maps, or one map per
// instance). Thread-safe; a map loads outside the lock.
#include <map>
#include <memory>
#include <mutex>
#include <string>

#include "lagat/mapf/grid.hpp"

namespace lagat {

class GridCache {
 public:
  // `max_grids` > 0: the cache is emptied when it would grow past that many.
  explicit GridCache(size_t max_grids = 0) : max_grids_(max_grids) {}

  // The grid of `path` (lagat::load_grid; its errors propagate).
  std::shared_ptr<const Grid> get(const std::string& path) {
    {
      std::lock_guard<std::mutex> lock(mu_);
      auto it = grids_.find(path);
      if (it != grids_.end()) return it->second;
    }
    auto g = std::make_shared<const Grid>(load_grid(path));
    std::lock_guard<std::mutex> lock(mu_);
    if (max_grids_ > 0 && grids_.size() >= max_grids_) grids_.clear();
    return grids_.emplace(path, g).first->second;
  }

 private:
  size_t max_grids_;
  std::mutex mu_;
  std::map<std::string, std::shared_ptr<const Grid>> grids_;
};

}  // namespace lagat
